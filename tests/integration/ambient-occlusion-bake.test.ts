import { describe, expect, it } from 'vitest';
import { heightField, horizonOcclusion } from '../../scripts/assets/textures/ambient-occlusion';
import { textureAssets } from '../../scripts/assets/textures/texture-assets';

// Chapter 10's exercise: the ambient-occlusion map baked from the street's height (the texture script's
// horizon-based bake), checked on a synthetic groove whose horizons are known.
describe('scripts/assets/textures/ambient-occlusion.ts', () => {
  const size = 32;
  /** A groove along y, `width` texels wide and `depth` deep, in flat ground (heights in texels). */
  const groove = (width: number, depth: number) =>
    heightField(size, size, (u) => (Math.abs(u * size - size / 2) < width / 2 ? -depth : 0));

  it('leaves flat ground open, and at the groove floor hides sin h of the two slices facing its walls', () => {
    // Four rays along the axes: those along the groove see no horizon, those across it the ground's
    // edge at elevation h, tan h = depth / steps. The floor is texels 14–17 (their centres within 2 of
    // the middle, 16): from texel 15 the ground is 3 steps to the right (18) and 2 to the left (13).
    const width = 4;
    const depth = 3;
    const ao = horizonOcclusion(groove(width, depth), size, size, { directions: 4, radius: 6 });
    const row = 10;
    expect(ao[row * size + 2]).toBe(1);
    const right = depth / 3;
    const left = depth / 2;
    const sin = (t: number) => t / Math.hypot(1, t);
    expect(ao[row * size + 15]).toBeCloseTo(1 - (sin(right) + sin(left)) / 4, 6);
    // Symmetric across the groove, and the same along it.
    expect(ao[row * size + 16]).toBeCloseTo(ao[row * size + 15], 6);
    expect(ao[3 * size + 15]).toBeCloseTo(ao[row * size + 15], 6);
  });

  it('darkens a deeper groove more, the floor more than its rim, and bakes the same twice', () => {
    const shallow = horizonOcclusion(groove(4, 1), size, size);
    const deep = horizonOcclusion(groove(4, 4), size, size);
    const floor = 5 * size + 15;
    expect(deep[floor]).toBeLessThan(shallow[floor]);
    expect(deep[floor]).toBeLessThan(1);
    // The ground at the groove's edge sees nothing above it (the groove is below).
    expect(deep[5 * size + 18]).toBe(1);
    expect(Array.from(horizonOcclusion(groove(4, 4), size, size))).toEqual(Array.from(deep));
  });

  it('names what is wrong with its input', () => {
    expect(() => horizonOcclusion(new Float32Array(3), 2, 2)).toThrow(/3 heights for a 2×2 field/);
    expect(() => horizonOcclusion(new Float32Array(4), 2, 2, { directions: 0 })).toThrow(/directions/);
    expect(() => horizonOcclusion(new Float32Array(4), 2, 2, { radius: 1.5 })).toThrow(/radius/);
  });

  it("is the asphalt normal map's alpha: open on most of the road, darker in its stones' hollows", () => {
    const asset = textureAssets.find((a) => a.name === 'asphalt.normal')!;
    const image = asset.make();
    const alphas = Array.from({ length: image.width * image.height }, (_, i) => image.data[i * 4 + 3] / 255);
    const mean = alphas.reduce((s, a) => s + a, 0) / alphas.length;
    expect(Math.min(...alphas)).toBeLessThan(0.8);
    expect(mean).toBeGreaterThan(0.85);
    expect(mean).toBeLessThan(1);
  });
});
