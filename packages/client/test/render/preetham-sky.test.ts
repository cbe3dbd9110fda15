import { describe, expect, it } from 'vitest';
import {
  cubeFaces,
  cubeTexelDirection,
  perez,
  perezCoefficients,
  preethamSky,
  zenith,
} from '../../src/render/sky/preetham';

const normalise = (v: number[]) => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return v.map((c) => c / l);
};
const luminance = (c: readonly number[]) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

describe("Preetham's clear sky (chapter 7's skybox)", () => {
  it('has the zenith luminance and chromaticity of the paper for T = 2, sun at 60° from the zenith', () => {
    const z = zenith(2, Math.PI / 3);
    // (4/9 − 2/120)(π − 2π/3) = 0.44793; Y = (4.0453·2 − 4.971) tan χ − 0.431 + 2.4192.
    const chi = (4 / 9 - 2 / 120) * (Math.PI / 3);
    expect(z.Y).toBeCloseTo(3.1196 * Math.tan(chi) + 1.9882, 4);
    // A clear sky's zenith is bluish white: x, y near 0.25–0.3.
    expect(z.x).toBeGreaterThan(0.22);
    expect(z.x).toBeLessThan(0.32);
    expect(z.y).toBeGreaterThan(0.22);
    expect(z.y).toBeLessThan(0.33);
  });

  it("Perez's F is the paper's product form (F(0, 0) with A…E by hand)", () => {
    const p = perezCoefficients(3).Y;
    expect(perez(p, 1, 0)).toBeCloseTo((1 + p.a * Math.exp(p.b)) * (1 + p.c + p.e), 10);
  });

  it('gives the zenith luminance 1, is brightest towards the sun and brighter round it than opposite', () => {
    const sun = normalise([1, 0.5, 0]);
    const sky = preethamSky(sun as [number, number, number]);
    expect(luminance(sky([0, 1, 0]))).toBeCloseTo(1, 2);
    const nearSun = luminance(sky(normalise([1, 0.55, 0.05]) as [number, number, number]));
    const opposite = luminance(sky(normalise([-1, 0.5, 0]) as [number, number, number]));
    expect(nearSun).toBeGreaterThan(3 * opposite);
    // Blue above: the zenith's blue exceeds its red.
    const top = sky([0, 1, 0]);
    expect(top[2]).toBeGreaterThan(top[0]);
    // Every direction finite and non-negative, the ground's too.
    for (const d of [
      [0, -1, 0],
      [0.3, 0.001, 0.9],
      [-1, 0, 0],
    ] as const)
      for (const c of sky(d)) {
        expect(Number.isFinite(c)).toBe(true);
        expect(c).toBeGreaterThanOrEqual(0);
      }
  });

  it('rejects a turbidity outside the paper range', () => {
    expect(() => preethamSky([0, 1, 0], 20)).toThrow(/turbidity/);
  });

  it('maps each axis to the centre of the right cube face (GL order +x −x +y −y +z −z)', () => {
    const axes = [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0, 0, 1],
      [0, 0, -1],
    ];
    const size = 2;
    axes.forEach((axis, face) => {
      // The four centre texels of a 2×2 face average to the axis.
      const sum = [0, 0, 0];
      for (const [i, j] of [
        [0, 0],
        [1, 0],
        [0, 1],
        [1, 1],
      ]) {
        const d = cubeTexelDirection(face, i, j, size);
        for (let k = 0; k < 3; k++) sum[k] += d[k] / 4;
      }
      expect(sum).toEqual(axis);
    });
    // GL's table for +x: s grows towards −z, t towards −y.
    expect(cubeTexelDirection(0, 0, 0, 2)).toEqual([1, 0.5, 0.5]);
    expect(cubeTexelDirection(4, 0, 0, 2)).toEqual([-0.5, 0.5, 1]);
    const faces = cubeFaces(2, (d) => [d[0], d[1], d[2]]);
    expect(faces).toHaveLength(6);
    expect(Array.from(faces[2].subarray(0, 4))).toEqual([-0.5, 1, -0.5, 1]);
  });
});
