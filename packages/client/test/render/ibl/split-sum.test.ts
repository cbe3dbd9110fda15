import { describe, expect, it } from 'vitest';
import { brdfTable, hammersley, integrateBrdf } from '../../../src/render/ibl/split-sum';

describe('the split-sum BRDF table', () => {
  it('reflects all of F0 and nothing more head-on off a mirror (n·v = 1, roughness 0): (A, B) = (1, 0)', () => {
    const [a, b] = integrateBrdf(1, 0);
    expect(a).toBeCloseTo(1, 6);
    expect(b).toBeCloseTo(0, 6);
  });

  it('keeps energy (A + B ≤ 1) and loses some of it to masking on rough surfaces at grazing angles', () => {
    const table = brdfTable(8, 64);
    for (let k = 0; k < table.length; k += 2) expect(table[k] + table[k + 1]).toBeLessThanOrEqual(1 + 1e-6);
    const [a, b] = integrateBrdf(0.1, 1);
    expect(a + b).toBeLessThan(0.7);
    // A mirror seen at a grazing angle takes Schlick's Fresnel: B is (1 − n·v)⁵ of it.
    const [a0, b0] = integrateBrdf(0.2, 0);
    expect(b0 / (a0 + b0)).toBeCloseTo(0.8 ** 5, 4);
  });

  it('matches a brute-force integral of GGX with Smith masking over the hemisphere', () => {
    // f_r cos θ_l = D G F / (4 n·v), integrated on a θ, φ grid, F = 1 (A + B) and F = Schlick's with F0 = 0 (B).
    const nDotV = 0.5;
    const roughness = 0.5;
    const alpha = roughness ** 4;
    const k = roughness ** 2 / 2;
    const g1 = (c: number) => c / (c * (1 - k) + k);
    const v = [Math.sqrt(1 - nDotV ** 2), 0, nDotV];
    let sumAB = 0;
    let sumB = 0;
    const steps = 600;
    for (let i = 0; i < steps; i++) {
      const theta = ((i + 0.5) / steps) * (Math.PI / 2);
      for (let j = 0; j < steps; j++) {
        const phi = ((j + 0.5) / steps) * 2 * Math.PI;
        const l = [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
        const h = [v[0] + l[0], v[1] + l[1], v[2] + l[2]];
        const hl = Math.hypot(h[0], h[1], h[2]);
        const nDotH = h[2] / hl;
        const vDotH = (v[0] * h[0] + v[1] * h[1] + v[2] * h[2]) / hl;
        const d = alpha / (Math.PI * (nDotH ** 2 * (alpha - 1) + 1) ** 2);
        const f = (d * g1(nDotV) * g1(l[2])) / (4 * nDotV);
        const dOmega = Math.sin(theta) * (Math.PI / 2 / steps) * ((2 * Math.PI) / steps);
        sumAB += f * dOmega;
        sumB += f * (1 - vDotH) ** 5 * dOmega;
      }
    }
    const [a, b] = integrateBrdf(nDotV, roughness, 1024);
    expect(a + b).toBeCloseTo(sumAB, 2);
    expect(b).toBeCloseTo(sumB, 2);
  });

  it('draws the Hammersley points of the unit square (the radical inverse in base 2)', () => {
    expect(hammersley(1, 4)).toEqual([0.25, 0.5]);
    expect(hammersley(3, 4)).toEqual([0.75, 0.75]);
  });
});
