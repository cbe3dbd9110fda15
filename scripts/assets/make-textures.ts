import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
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
  const out = values.out as string;
  let stale = 0;
  mkdirSync(out, { recursive: true });
  for (const asset of textureAssets) {
    const path = join(out, `${asset.name}.png`);
    const bytes = textureFile(asset);
    if (values.check) {
      let committed: Buffer | null = null;
      try {
        committed = readFileSync(path);
      } catch {
        committed = null;
      }
      if (!committed || !Buffer.from(bytes).equals(committed)) {
        console.error(`make-textures: ${path} differs from a fresh build: run npm run assets`);
        stale++;
      }
      continue;
    }
    writeFileSync(path, bytes);
    console.log(`make-textures: wrote ${path} (${bytes.length} bytes)`);
  }
  if (values.check && stale === 0) console.log(`make-textures: ${textureAssets.length} textures up to date`);
  return stale === 0 ? 0 : 1;
}

process.exitCode = main(process.argv.slice(2));
