import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { carAssetPath, carGlb, carPack, carPackPath } from '../../scripts/assets/car/car-glb';

// The built-in car is made by a script (npm run assets:car) with @gltf-transform/core and committed:
// the same sources must write the same bytes, and the committed file must be what they write.
describe('scripts/assets/make-car.ts', () => {
  it('writes the same bytes twice, and the committed assets/cars/nvmc-car.glb is up to date', async () => {
    const first = await carGlb();
    const second = await carGlb();
    expect(Buffer.from(first).equals(Buffer.from(second))).toBe(true);
    const committed = readFileSync(fileURLToPath(new URL(`../../${carAssetPath}`, import.meta.url)));
    expect(Buffer.from(first).equals(committed), 'run npm run assets:car and commit the file').toBe(true);
    // Small enough to commit and to download with the page.
    expect(first.length).toBeLessThan(256 * 1024);
  });

  it('writes the pack the client reads (nvmc-car.carpack) the same twice, and the committed one is up to date', async () => {
    const glb = await carGlb();
    const first = await carPack(glb);
    expect(Buffer.from(await carPack(glb)).equals(Buffer.from(first))).toBe(true);
    const committed = readFileSync(fileURLToPath(new URL(`../../${carPackPath}`, import.meta.url)));
    expect(Buffer.from(first).equals(committed), 'run npm run assets:car and commit the files').toBe(true);
    expect(first.length).toBeLessThan(256 * 1024);
  });
});
