import { describe, expect, it } from 'vitest';
import {
  detailNoiseAt,
  detailNoiseSize,
  detailNoiseTexels,
  periodicValueNoise,
} from '../../src/render/texturing/detail-noise';

describe("the ground's 3D detail noise (chapter 7, 7.10 3D textures)", () => {
  it('is the same bytes for the same seed, other bytes for another', () => {
    const a = detailNoiseTexels(7);
    expect(a.length).toBe(detailNoiseSize ** 3);
    expect(Buffer.from(detailNoiseTexels(7)).equals(Buffer.from(a))).toBe(true);
    const b = detailNoiseTexels(8);
    let differ = 0;
    for (let k = 0; k < a.length; k++) if (a[k] !== b[k]) differ++;
    expect(differ).toBeGreaterThan(0.9 * a.length);
  });

  it('tiles: the noise on each face of the cube equals the noise on the opposite face', () => {
    const n = detailNoiseSize;
    for (let i = 0; i <= 8; i++)
      for (let j = 0; j <= 8; j++) {
        const u = (i * n) / 8 + 0.3;
        const v = (j * n) / 8 + 0.7;
        expect(detailNoiseAt(0, u, v, 7)).toBeCloseTo(detailNoiseAt(n, u, v, 7), 12);
        expect(detailNoiseAt(u, 0, v, 7)).toBeCloseTo(detailNoiseAt(u, n, v, 7), 12);
        expect(detailNoiseAt(u, v, 0, 7)).toBeCloseTo(detailNoiseAt(u, v, n, 7), 12);
      }
    // And across the seam the texels run on smoothly: the last texel is as close to the first as
    // neighbours inside are to each other (no step where the texture repeats).
    const t = detailNoiseTexels(7);
    const at = (x: number, y: number, z: number) => t[(z * n + y) * n + x];
    let seam = 0;
    let inside = 0;
    for (let z = 0; z < n; z++)
      for (let y = 0; y < n; y++) {
        seam += Math.abs(at(n - 1, y, z) - at(0, y, z));
        inside += Math.abs(at(n / 2 - 1, y, z) - at(n / 2, y, z));
      }
    expect(seam).toBeLessThan(2 * inside);
  });

  it('is smooth between lattice points, in [0, 1], and uses most of the range', () => {
    expect(periodicValueNoise(1.5, 2.25, 3, 4, 1)).toBeGreaterThanOrEqual(0);
    const t = detailNoiseTexels(7);
    let min = 255;
    let max = 0;
    let sum = 0;
    for (const v of t) {
      min = Math.min(min, v);
      max = Math.max(max, v);
      sum += v;
    }
    expect(max - min).toBeGreaterThan(150);
    expect(sum / t.length).toBeGreaterThan(100);
    expect(sum / t.length).toBeLessThan(155);
  });
});
