/**
 * The reflection models of book chapter 6 as plain functions, the same formulas as the renderer's
 * `render/shaders/brdf.glsl` (kept side by side: a change to one is made to the other), so they can be
 * checked numerically — the normalised Beckmann distribution integrates to 1, Fresnel is 4 % at normal
 * incidence for η = 1.5 — and used wherever the CPU needs them.
 *
 * Vectors are unit [x, y, z]; every model returns f_r(ω_i, ω_r) · cos θ_i for one colour channel.
 */
type V3 = readonly [number, number, number];

const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (a: V3): V3 => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
};

export type BrdfName = 'lambert' | 'phong' | 'blinn-phong' | 'cook-torrance' | 'oren-nayar' | 'minnaert';

/** One channel of a surface: its base colour, roughness, metalness and specular level (`Material`). */
export interface SurfaceChannel {
  albedo: number;
  roughness: number;
  metalness: number;
  specular: number;
}

export const diffuseOf = (s: SurfaceChannel) => s.albedo * (1 - s.metalness);
/** Reflectance at normal incidence: 0.08 · specular for a dielectric (0.5 → 0.04, η = 1.5), the base colour for a metal. */
export const specularOf = (s: SurfaceChannel) =>
  0.08 * s.specular + (s.albedo - 0.08 * s.specular) * s.metalness;

/** Phong's exponent from the roughness: Beckmann's m = roughness², n_s = 2/m² − 2. */
export function shininess(roughness: number): number {
  const m = Math.max(roughness * roughness, 0.03);
  return 2 / (m * m) - 2;
}

/** Beckmann's distribution (eq. 6.61) normalised so that ∫ D(h) (N·h) dω = 1 over the hemisphere. */
export function beckmann(cosNH: number, m: number): number {
  const c2 = cosNH * cosNH;
  const m2 = m * m;
  return Math.exp((c2 - 1) / (c2 * m2)) / (Math.PI * m2 * c2 * c2);
}

/** The full Fresnel reflectance of a dielectric of index η (eq. 6.65), c = V·H. */
export function fresnel(c: number, eta: number): number {
  const g = Math.sqrt(c * c + eta * eta - 1);
  const a = (g - c) / (g + c);
  const b = (c * (g + c) - 1) / (c * (g - c) + 1);
  return 0.5 * a * a * (1 + b * b);
}

/** Schlick's approximation (eq. 6.66 with its lost "+"): ρ + (1 − ρ)(1 − cos)⁵. */
export function schlick(rho: number, cosine: number): number {
  return rho + (1 - rho) * (1 - cosine) ** 5;
}

/** The geometric term G = min(1, G1, G2) (eqs. 6.62–6.64), both with the factor 2. */
export function geometricTerm(nh: number, nv: number, nl: number, vh: number): number {
  return Math.min(1, (2 * nh * nv) / vh, (2 * nh * nl) / vh);
}

/** f_r · cos θ_i of the named model for light from L seen from V over normal N. */
export function reflectedTimesCosine(model: BrdfName, N: V3, V: V3, L: V3, s: SurfaceChannel): number {
  const nl = dot(N, L);
  if (nl <= 0) return 0;
  const nv = Math.max(dot(N, V), 1e-4);
  const kd = diffuseOf(s);
  const ks = specularOf(s);
  switch (model) {
    case 'lambert':
      return (kd / Math.PI) * nl;
    case 'phong': {
      const R: V3 = [2 * nl * N[0] - L[0], 2 * nl * N[1] - L[1], 2 * nl * N[2] - L[2]];
      const n = shininess(s.roughness);
      return (
        ((kd * (1 - ks)) / Math.PI + ((ks * (n + 2)) / (2 * Math.PI)) * Math.max(dot(R, V), 0) ** n) * nl
      );
    }
    case 'blinn-phong': {
      const H = normalize([L[0] + V[0], L[1] + V[1], L[2] + V[2]]);
      const n = shininess(s.roughness);
      return (
        ((kd * (1 - ks)) / Math.PI + ((ks * (n + 8)) / (8 * Math.PI)) * Math.max(dot(N, H), 0) ** n) * nl
      );
    }
    case 'cook-torrance': {
      const H = normalize([L[0] + V[0], L[1] + V[1], L[2] + V[2]]);
      const nh = Math.max(dot(N, H), 1e-4);
      const vh = Math.max(dot(V, H), 1e-4);
      const m = Math.max(s.roughness * s.roughness, 0.03);
      const F = schlick(ks, vh);
      const specular = (beckmann(nh, m) * geometricTerm(nh, nv, nl, vh) * F) / (4 * nl * nv);
      return (((1 - F) * kd) / Math.PI + specular) * nl;
    }
    case 'oren-nayar': {
      const sigma2 = s.roughness * s.roughness;
      const A = 1 - (0.5 * sigma2) / (sigma2 + 0.33);
      const B = (0.45 * sigma2) / (sigma2 + 0.09);
      const Lt: V3 = [L[0] - N[0] * nl, L[1] - N[1] * nl, L[2] - N[2] * nl];
      const Vt: V3 = [V[0] - N[0] * nv, V[1] - N[1] * nv, V[2] - N[2] * nv];
      const lengths = Math.hypot(...Lt) * Math.hypot(...Vt);
      const cosPhi = lengths > 1e-6 ? Math.max(0, dot(Lt, Vt) / lengths) : 0;
      const thetaI = Math.acos(Math.min(1, nl));
      const thetaR = Math.acos(Math.min(1, nv));
      const factor = A + B * cosPhi * Math.sin(Math.max(thetaI, thetaR)) * Math.tan(Math.min(thetaI, thetaR));
      return (kd / Math.PI) * factor * nl;
    }
    case 'minnaert': {
      const K = 1 - 0.5 * s.roughness;
      return (kd / Math.PI) * nl ** K * nv ** (K - 1);
    }
  }
}
