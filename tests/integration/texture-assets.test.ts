import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { mipAtlasLayout, mipBaseSize } from '@nvmc/scene';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { textureAssets, textureFile } from '../../scripts/assets/textures/texture-assets';

// Chapter 7's textures are made by a script (npm run assets) and committed: the same sources must write
// the same bytes, the committed files must be what they write, and each is its whole mip chain packed.
describe('scripts/assets/make-textures.ts', () => {
  it('writes every texture the same twice, and the committed assets/textures/ files are up to date', () => {
    let total = 0;
    for (const asset of textureAssets) {
      const first = textureFile(asset);
      const second = textureFile(asset);
      expect(Buffer.from(first).equals(Buffer.from(second)), asset.name).toBe(true);
      const path = fileURLToPath(new URL(`../../assets/textures/${asset.name}.png`, import.meta.url));
      expect(
        Buffer.from(first).equals(readFileSync(path)),
        `${asset.name}: run npm run assets and commit`,
      ).toBe(true);
      total += first.length;
    }
    // Small enough to commit and to download with chapter 7.
    expect(total).toBeLessThan(1024 * 1024);
  });

  it('packs each texture as a mip chain the client can unpack (1.5 w × h, every level inside it)', () => {
    for (const asset of textureAssets) {
      const png = PNG.sync.read(Buffer.from(textureFile(asset)));
      const base = mipBaseSize(png.width, png.height);
      const layout = mipAtlasLayout(base.width, base.height);
      expect([layout.width, layout.height], asset.name).toEqual([png.width, png.height]);
      const last = layout.rects[layout.rects.length - 1];
      expect([last.width, last.height], asset.name).toEqual([1, 1]);
    }
  });
});
