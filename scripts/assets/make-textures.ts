import { parseArgs } from 'node:util';
import { writeOrCheckAssets } from './asset-files';
import { textureAssets, textureFile } from './textures/texture-assets';

// `npm run assets`: writes chapter 7's textures to assets/textures/ (textures/texture-assets.ts lists
// them), each a PNG holding its whole pre-filtered mip chain. Everything is drawn from a fixed seed with
// integer hashing and no clock, so the same sources always write the same bytes; `--check` compares fresh
// files with the committed ones instead of writing.

export const texturesDirectory = 'assets/textures';

function main(argv: string[]): number {
  const { values } = parseArgs({
    args: argv,
    options: {
      out: { type: 'string', default: texturesDirectory },
      check: { type: 'boolean', default: false },
    },
  });
  const files = textureAssets.map((asset) => [`${asset.name}.png`, textureFile(asset)] as const);
  return writeOrCheckAssets(files, {
    script: 'make-textures',
    out: values.out as string,
    check: values.check as boolean,
    command: 'npm run assets',
    noun: 'textures',
  });
}

process.exitCode = main(process.argv.slice(2));
