import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { mipAtlasLayout } from '@nvmc/scene';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import {
  glassPanelCovers,
  glassPanelPatternSize,
} from '../../scripts/assets/glass-panel/glass-panel-pattern';
import { glassPanelPng } from '../../scripts/assets/make-glass-panel';

// Chapter 8's glass-panel picture (exercise 8.6.2 #2) is made by a script and committed: the committed
// file must be what the script writes, its alpha only 0 or 1, and its holes where the pattern says.
describe('scripts/assets/make-glass-panel.ts', () => {
  it('writes the committed assets/textures/glass-panel.png, with binary alpha following the pattern', () => {
    const bytes = glassPanelPng();
    const path = fileURLToPath(new URL('../../assets/textures/glass-panel.png', import.meta.url));
    expect(Buffer.from(bytes).equals(readFileSync(path)), 'run npm run assets:glass-panel and commit').toBe(
      true,
    );
    const png = PNG.sync.read(Buffer.from(bytes));
    // A packed mip chain (as chapter 7's textures): level 0 at the top left.
    const size = glassPanelPatternSize;
    const layout = mipAtlasLayout(size, size);
    expect([png.width, png.height]).toEqual([layout.width, layout.height]);
    let printed = 0;
    for (let row = 0; row < size; row++)
      for (let column = 0; column < size; column++) {
        const alpha = png.data[(row * png.width + column) * 4 + 3];
        expect([0, 255]).toContain(alpha);
        const covers = glassPanelCovers((column + 0.5) / size, (row + 0.5) / size);
        expect(alpha === 255, `texel ${column} ${row}`).toBe(covers);
        if (covers) printed++;
      }
    // A face with holes: most of the disc printed, the eyes and the mouth not.
    const disc = Math.PI * 0.44 * 0.44 * size * size;
    expect(printed).toBeLessThan(0.9 * disc);
    expect(printed).toBeGreaterThan(0.7 * disc);
    expect(glassPanelCovers(0.34, 0.64), 'an eye').toBe(false);
    expect(glassPanelCovers(0.5, 0.25), 'the mouth').toBe(false);
    expect(glassPanelCovers(0.5, 0.5), 'the nose').toBe(true);
  });
});
