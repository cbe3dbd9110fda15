import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  cornersInShadingFrame,
  type RectangleLight,
  rectangleLightRadiance,
} from '../src/area-light/ltc-evaluate';
import { beckmannM } from '../src/area-light/ltc-fit';
import { decodeLtcTable, encodeLtcTable, ltcLookup } from '../src/area-light/ltc-table';
import { type P3, polygonCosineIntegral } from '../src/area-light/polygon-cosine';
import { beckmann, geometricTerm } from '../src/brdf';

// Book chapter 6, area lights (eqs. 6.45–6.49): the rectangle light of the `ltc` mode against answers
// known without it — the analytic form factor of a parallel rectangle, the far field of a point light, a
// brute-force quadrature of the Cook–Torrance lobe over the rectangle.

/**
 * The form factor from a differential area to a parallel rectangle a × b at height c with one corner
 * straight above it (the standard closed form, e.g. Howell's catalogue of configuration factors).
 */
function cornerFormFactor(a: number, b: number, c: number): number {
  const A = a / c;
  const B = b / c;
  const sa = Math.sqrt(1 + A * A);
  const sb = Math.sqrt(1 + B * B);
  return ((A / sa) * Math.atan(B / sa)) / (2 * Math.PI) + ((B / sb) * Math.atan(A / sb)) / (2 * Math.PI);
}

/** The parallel rectangle [x0, x1] × [y0, y1] at height c over the origin, by four corner rectangles. */
function parallelFormFactor(x0: number, x1: number, y0: number, y1: number, c: number): number {
  const part = (x: number, y: number) =>
    Math.sign(x) * Math.sign(y) * cornerFormFactor(Math.abs(x), Math.abs(y), c);
  return part(x1, y1) - part(x0, y1) - part(x1, y0) + part(x0, y0);
}

const rectangle = (x0: number, x1: number, y0: number, y1: number, z: number): P3[] => [
  [x0, y0, z],
  [x1, y0, z],
  [x1, y1, z],
  [x0, y1, z],
];

/** A light facing down (−z) over the plane z = 0. */
const overhead = (x0: number, x1: number, y0: number, y1: number, z: number): RectangleLight => ({
  corners: rectangle(x0, x1, y0, y1, z) as unknown as RectangleLight['corners'],
  normal: [0, 0, -1],
});

const grey = { albedo: 0.6, roughness: 0.5, metalness: 0, specular: 0.5 };
const table = decodeLtcTable(
  new Uint8Array(readFileSync('assets/ltc/cook-torrance.ltc')),
  'assets/ltc/cook-torrance.ltc',
);

describe('the polygon cosine integral (Lambert’s form factor, the diffuse half of LTC)', () => {
  it('matches the closed form for parallel rectangles over, beside and round the point', () => {
    for (const [x0, x1, y0, y1, c] of [
      [0, 1, 0, 1, 1],
      [-0.5, 0.5, -1, 1, 2],
      [0.3, 2, -0.4, 0.7, 0.5],
      [-3, -1, 1, 4, 1.5],
    ] as const) {
      const expected = parallelFormFactor(x0, x1, y0, y1, c);
      expect(polygonCosineIntegral(rectangle(x0, x1, y0, y1, c)), `${[x0, x1, y0, y1, c]}`).toBeCloseTo(
        expected,
        10,
      );
    }
    // The known value of the unit square at height 1 over its corner.
    expect(cornerFormFactor(1, 1, 1)).toBeCloseTo(0.1385, 4);
  });

  it('is 1 for a rectangle covering the hemisphere and 0 for one below the horizon', () => {
    expect(polygonCosineIntegral(rectangle(-1e4, 1e4, -1e4, 1e4, 1))).toBeCloseTo(1, 3);
    expect(polygonCosineIntegral(rectangle(-1, 1, -1, 1, -0.5))).toBe(0);
  });

  it('clips a rectangle crossing the horizon: only its upper part counts', () => {
    // A vertical rectangle x ∈ [−1, 1], z ∈ [−1, 1] in the plane y = 1, against its upper half alone.
    const crossing: P3[] = [
      [-1, 1, -1],
      [1, 1, -1],
      [1, 1, 1],
      [-1, 1, 1],
    ];
    const upper: P3[] = [
      [-1, 1, 0],
      [1, 1, 0],
      [1, 1, 1],
      [-1, 1, 1],
    ];
    expect(polygonCosineIntegral(crossing)).toBeGreaterThan(0);
    expect(polygonCosineIntegral(crossing)).toBeCloseTo(polygonCosineIntegral(upper), 12);
  });
});

describe('a rectangle light on a Lambertian surface (eq. 6.49: L_r = ρ · L_e · F)', () => {
  const P: P3 = [0, 0, 0];
  const N: P3 = [0, 0, 1];
  const V: P3 = [0.3, 0, 0.95];

  it('reflects ρ L_e F with F the closed-form factor, and nothing behind the emitter', () => {
    const light = overhead(-0.8, 1.2, -0.5, 0.5, 1.5);
    const L = 7;
    const expected = grey.albedo * L * parallelFormFactor(-0.8, 1.2, -0.5, 0.5, 1.5);
    expect(rectangleLightRadiance(light, L, P, N, V, 'lambert', grey, table)).toBeCloseTo(expected, 10);
    // The same light turned to shine up: the point is behind it.
    expect(rectangleLightRadiance({ ...light, normal: [0, 0, 1] }, L, P, N, V, 'lambert', grey, table)).toBe(
      0,
    );
  });

  it('far away it is a point light of intensity L_e · A cos θ_p (error → 0 with distance / size)', () => {
    const errors = [2, 8, 32].map((d) => {
      const light = overhead(-0.25, 0.25, -0.25, 0.25, d);
      // A point light of intensity L_e A straight overhead: E = L_e A / d², reflected ρ/π · E.
      const point = (grey.albedo / Math.PI) * ((1 * 0.25) / (d * d));
      const area = rectangleLightRadiance(light, 1, P, N, V, 'lambert', grey, table);
      return Math.abs(area - point) / point;
    });
    expect(errors[1]).toBeLessThan(errors[0]);
    expect(errors[2]).toBeLessThan(errors[1]);
    expect(errors[2]).toBeLessThan(1e-3);
  });
});

/** ∫ over the rectangle of the Cook–Torrance lobe (Fresnel 1) · cos θ_p / r² dA, by a 300 × 300 midpoint grid. */
function lobeQuadrature(light: RectangleLight, P: P3, N: P3, V: P3, roughness: number): number {
  const [c0, c1, , c3] = light.corners;
  const u = [c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]];
  const v = [c3[0] - c0[0], c3[1] - c0[1], c3[2] - c0[2]];
  const area = Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
  const steps = 300;
  const m = beckmannM(roughness);
  const nv = N[0] * V[0] + N[1] * V[1] + N[2] * V[2];
  let sum = 0;
  for (let i = 0; i < steps; i++)
    for (let j = 0; j < steps; j++) {
      const s = (i + 0.5) / steps;
      const t = (j + 0.5) / steps;
      const q = [0, 1, 2].map((k) => c0[k] + s * u[k] + t * v[k] - P[k]);
      const r = Math.hypot(q[0], q[1], q[2]);
      const L = q.map((x) => x / r);
      const nl = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
      const cosP = -(light.normal[0] * L[0] + light.normal[1] * L[1] + light.normal[2] * L[2]);
      if (nl <= 0 || cosP <= 0) continue;
      const h = [L[0] + V[0], L[1] + V[1], L[2] + V[2]];
      const hl = Math.hypot(h[0], h[1], h[2]);
      const nh = (N[0] * h[0] + N[1] * h[1] + N[2] * h[2]) / hl;
      const vh = (V[0] * h[0] + V[1] * h[1] + V[2] * h[2]) / hl;
      const f = (beckmann(nh, m) * geometricTerm(nh, nv, nl, vh)) / (4 * nv);
      sum += (f * cosP) / (r * r);
    }
  return (sum * area) / (steps * steps);
}

describe('the fitted table (assets/ltc/cook-torrance.ltc, npm run assets:ltc)', () => {
  it('reads back what it wrote and names a broken file', () => {
    expect(encodeLtcTable(table)).toEqual(new Uint8Array(readFileSync('assets/ltc/cook-torrance.ltc')));
    const bytes = encodeLtcTable(table);
    expect(() => decodeLtcTable(bytes.subarray(0, 100), 'x.ltc')).toThrow(/x\.ltc: a 32² table should be/);
    const wrong = bytes.slice();
    wrong[0] = 0x41;
    expect(() => decodeLtcTable(wrong, 'x.ltc')).toThrow(/x\.ltc: starts with "ALTC", not "NLTC"/);
  });

  it('gives the Cook–Torrance lobe over a rectangle within 15 % of a brute-force quadrature', () => {
    // Measured: 0.1 %, 13 %, 0.4 % and 7 % low (an LTC is a fit: the paper's lobes are not exact either;
    // the light over the 30° mirror direction cuts the lobe where its shape is fitted worst).
    const P: P3 = [0, 0, 0];
    const N: P3 = [0, 0, 1];
    // Lights over the mirror direction of views of 0°, 30° and 60°, and one off to the side.
    const cases = [
      { view: 0, light: overhead(-0.5, 0.5, -0.5, 0.5, 2), roughness: 0.5 },
      { view: 30, light: overhead(-2, -0.5, -0.6, 0.6, 2), roughness: 0.4 },
      { view: 60, light: overhead(-5, -2, -1, 1, 2), roughness: 0.6 },
      { view: 45, light: overhead(-1.5, 0.5, 0.5, 2, 2), roughness: 0.8 },
    ];
    for (const { view, light, roughness } of cases) {
      const t = (view * Math.PI) / 180;
      const V: P3 = [Math.sin(t), 0, Math.cos(t)];
      const expected = lobeQuadrature(light, P, N, V, roughness);
      const cell = ltcLookup(table, roughness, Math.cos(t));
      const local = cornersInShadingFrame(light, P, N, V);
      const [a, b, c, d] = cell;
      const ltc =
        cell[4] * polygonCosineIntegral(local.map(([x, y, z]) => [a * x + b * z, y, c * x + d * z] as P3));
      expect(
        Math.abs(ltc - expected) / expected,
        `view ${view}°, roughness ${roughness}: ${ltc} vs ${expected}`,
      ).toBeLessThan(0.15);
    }
  });
});
