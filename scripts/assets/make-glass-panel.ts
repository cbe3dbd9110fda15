import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { mipChain, packMipChain } from '@nvmc/scene';
import { PNG } from 'pngjs';
import { glassPanelPattern } from './glass-panel/glass-panel-pattern';

// `npm run assets:glass-panel`: writes chapter 8's glass-panel picture (exercise 8.6.2 #2) to
// assets/textures/glass-panel.png, its whole pre-filtered mip chain packed as chapter 7's textures are
// (`packMipChain`: level 0 on the left; the client samples it as they are, through the lit pass's
// samplers, and a one-level texture under a mipmap filter would read black). Drawn from circles (glass-panel/glass-panel-pattern.ts), so the same source always writes the same bytes;
// `--check` compares a fresh file with the committed one instead of writing.

export const glassPanelFile = 'assets/textures/glass-panel.png';

/** The picture's mip chain as PNG bytes (RGBA, row 0 first: v = 0, as the client uploads it). */
export function glassPanelPng(): Uint8Array {
  const image = packMipChain(mipChain(glassPanelPattern(), 'srgb'));
  const png = new PNG({ width: image.width, height: image.height, colorType: 6, inputHasAlpha: true });
  png.data = Buffer.from(image.data);
  return new Uint8Array(PNG.sync.write(png, { colorType: 6, deflateLevel: 9 }));
}

function main(argv: string[]): number {
  const { values } = parseArgs({ args: argv, options: { check: { type: 'boolean', default: false } } });
  const bytes = glassPanelPng();
  if (values.check) {
    let committed: Buffer | null = null;
    try {
      committed = readFileSync(glassPanelFile);
    } catch {
      committed = null;
    }
    const same = committed !== null && Buffer.from(bytes).equals(committed);
    console.log(
      same
        ? `make-glass-panel: ${glassPanelFile} up to date`
        : `make-glass-panel: ${glassPanelFile} differs from a fresh build: run npm run assets:glass-panel`,
    );
    return same ? 0 : 1;
  }
  writeFileSync(glassPanelFile, bytes);
  console.log(`make-glass-panel: wrote ${glassPanelFile} (${bytes.length} bytes)`);
  return 0;
}

if (process.argv[1]?.endsWith('make-glass-panel.ts')) process.exitCode = main(process.argv.slice(2));
