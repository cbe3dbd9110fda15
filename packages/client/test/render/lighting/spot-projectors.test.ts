import { describe, expect, it } from 'vitest';
import { headlightIntensity, headlightPattern } from '../../../src/render/lighting/headlight-pattern';
import { spotProjectors } from '../../../src/render/lighting/spot-projectors';

/** Where a view-space point lands in the spot's projected picture (u, v ∈ [0, 1] inside the cone). */
function projectedUv(m: Float32Array, p: readonly number[]): [number, number] {
  const c = [0, 1, 2, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  return [(c[0] / c[3]) * 0.5 + 0.5, (c[1] / c[3]) * 0.5 + 0.5];
}

describe("chapter 7's projective headlights (7.7.5)", () => {
  // A spot at (1, 0.5, −2) in view space looking along −z, cut-off 30°, range 20 m.
  const cutoff = Math.PI / 6;
  const positions = new Float32Array([1, 0.5, -2, 20]);
  const axes = new Float32Array([0, 0, -1, Math.cos(cutoff)]);
  const m = spotProjectors(positions, axes, 1, [0, 1, 0], new Float32Array(16));

  it("puts the spot's axis at the picture's centre and its cone's rim at the picture's edge", () => {
    const [u, v] = projectedUv(m, [1, 0.5, -7]);
    expect(u).toBeCloseTo(0.5, 6);
    expect(v).toBeCloseTo(0.5, 6);
    const d = 5;
    const rimRight = projectedUv(m, [1 + d * Math.tan(cutoff), 0.5, -2 - d]);
    expect(rimRight[0]).toBeCloseTo(1, 5);
    const rimUp = projectedUv(m, [1, 0.5 + d * Math.tan(cutoff), -2 - d]);
    expect(rimUp[1]).toBeCloseTo(1, 5);
  });

  it('names a too small output', () => {
    expect(() => spotProjectors(positions, axes, 1, [0, 1, 0], new Float32Array(8))).toThrow(/16 floats/);
  });

  it("draws a dipped beam: bright below the cut-off, dim above it, nothing outside the cone's disc", () => {
    expect(headlightIntensity(0.5, 0.45)).toBeGreaterThan(0.8);
    expect(headlightIntensity(0.4, 0.6)).toBeLessThan(0.15);
    expect(headlightIntensity(0.02, 0.02)).toBe(0);
    expect(headlightPattern(16)).toEqual(headlightPattern(16));
  });
});
