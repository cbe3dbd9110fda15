import { describe, expect, it } from 'vitest';
import {
  beckmann,
  fresnel,
  geometricTerm,
  reflectedTimesCosine,
  type SurfaceChannel,
  schlick,
} from '../src/brdf';

const up = [0, 1, 0] as const;
const dir = (thetaDeg: number, phiDeg = 0) => {
  const t = (thetaDeg * Math.PI) / 180;
  const p = (phiDeg * Math.PI) / 180;
  return [Math.sin(t) * Math.cos(p), Math.cos(t), Math.sin(t) * Math.sin(p)] as const;
};

/** ∫ f(θ, φ) dω over the upper hemisphere, midpoint rule in θ and φ. */
function hemisphere(f: (w: readonly [number, number, number]) => number, steps = 800): number {
  let sum = 0;
  const dt = Math.PI / 2 / steps;
  const dp = (2 * Math.PI) / (steps / 4);
  for (let i = 0; i < steps; i++) {
    const t = (i + 0.5) * dt;
    for (let j = 0; j < steps / 4; j++) {
      const p = (j + 0.5) * dp;
      sum += f([Math.sin(t) * Math.cos(p), Math.cos(t), Math.sin(t) * Math.sin(p)]) * Math.sin(t) * dt * dp;
    }
  }
  return sum;
}

describe('the reflection models of chapter 6 (packages/scene/src/brdf.ts, mirrored by brdf.glsl)', () => {
  it('the normalised Beckmann distribution integrates to 1 over the hemisphere: ∫ D (N·H) dω', () => {
    for (const m of [0.2, 0.5]) expect(hemisphere((h) => beckmann(h[1], m) * h[1])).toBeCloseTo(1, 4);
  });

  it("Fresnel (6.65) is ((η − 1)/(η + 1))² at normal incidence and 1 at grazing; Schlick's ends are ρ and 1", () => {
    expect(fresnel(1, 1.5)).toBeCloseTo(0.04, 10);
    expect(fresnel(1, 1.33)).toBeCloseTo(0.02006, 5);
    expect(fresnel(1e-9, 1.5)).toBeCloseTo(1, 6);
    expect(schlick(0.04, 1)).toBe(0.04);
    expect(schlick(0.04, 0)).toBe(1);
  });

  it('G = min(1, G1, G2) is 1 when N = H = V = L, and the factor 2 is there', () => {
    expect(geometricTerm(1, 1, 1, 1)).toBe(1);
    // Grazing: G2 = 2 (N·H)(N·L)/(V·H) = 2 · 0.9 · 0.1 / 0.9 = 0.2 (0.1 without the factor 2).
    expect(geometricTerm(0.9, 1, 0.1, 0.9)).toBeCloseTo(0.2, 12);
  });

  const rough: SurfaceChannel = { albedo: 0.8, roughness: 0.5, metalness: 0, specular: 0.5 };
  it('Lambert reflects ρ/π · cos θ; Oren–Nayar with σ = 0 and Minnaert with K = 1 are Lambert', () => {
    const L = dir(60);
    const V = dir(30, 90);
    const lambert = reflectedTimesCosine('lambert', up, V, L, rough);
    expect(lambert).toBeCloseTo((0.8 / Math.PI) * 0.5, 12);
    expect(reflectedTimesCosine('oren-nayar', up, V, L, { ...rough, roughness: 0 })).toBeCloseTo(lambert, 12);
    expect(reflectedTimesCosine('minnaert', up, V, L, { ...rough, roughness: 0 })).toBeCloseTo(lambert, 12);
  });

  it('Oren–Nayar at θi = θr = 60°, same azimuth, σ = 0.5 brightens Lambert by A + 1.5 B = 1.2808', () => {
    const L = dir(60);
    const V = dir(60);
    const ratio =
      reflectedTimesCosine('oren-nayar', up, V, L, rough) / reflectedTimesCosine('lambert', up, V, L, rough);
    expect(ratio).toBeCloseTo(1.2808, 4);
  });

  it('Phong peaks at the mirror direction, Blinn-Phong where H = N, both above their diffuse part', () => {
    const s: SurfaceChannel = { albedo: 0.5, roughness: 0.3, metalness: 0, specular: 0.5 };
    const L = dir(45);
    const mirror = dir(45, 180);
    const phong = (V: ReturnType<typeof dir>) => reflectedTimesCosine('phong', up, V, L, s);
    expect(phong(mirror)).toBeGreaterThan(phong(dir(40, 180)));
    expect(phong(mirror)).toBeGreaterThan(phong(dir(50, 180)));
    expect(phong(mirror)).toBeGreaterThan(reflectedTimesCosine('lambert', up, mirror, L, s) * 2);
    const blinn = (V: ReturnType<typeof dir>) => reflectedTimesCosine('blinn-phong', up, V, L, s);
    expect(blinn(mirror)).toBeGreaterThan(blinn(dir(40, 180)));
  });

  it('no model reflects more than it receives: ∫ f_r cos θ dω ≤ 1 (for Cook–Torrance, its specular lobe)', () => {
    const white: SurfaceChannel = { albedo: 1, roughness: 0.4, metalness: 0, specular: 0.5 };
    // A black dielectric keeps Cook–Torrance's specular lobe alone: the (1 − F) diffuse beside it is an
    // approximation that overshoots at grazing light (1.14 at 75°), as docs/chapters.md says.
    const lobeOnly: SurfaceChannel = { albedo: 0, roughness: 0.4, metalness: 0, specular: 1 };
    const cases = [
      ...(['lambert', 'phong', 'blinn-phong', 'oren-nayar'] as const).map((m) => [m, white] as const),
      ['cook-torrance', lobeOnly] as const,
    ];
    for (const [model, surface] of cases)
      for (const theta of [0, 45, 75]) {
        const L = dir(theta);
        // Reciprocity lets us integrate over the view directions: ∫ f_r(L, V) cos θ_V dω_V.
        const total = hemisphere(
          (V) => (reflectedTimesCosine(model, up, V, L, surface) / Math.max(L[1], 1e-9)) * V[1],
          400,
        );
        expect(total, `${model} at ${theta}°`).toBeLessThanOrEqual(1.005);
      }
  });
});
