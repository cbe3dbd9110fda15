import type { RandomStream } from './random-stream';

/**
 * The book's three ways of choosing a bounce direction over the hemisphere round the normal (z up
 * in the local frame), §11.2.1 "Path tracing", Listings 11.10–11.12, plus `brdf`: sampling the
 * material's own lobe (the GGX half-vector for a rough metal; for a diffuse surface it is `cosine`).
 * Each writes the unit direction into `out` and returns its probability density per solid angle.
 */
export type HemisphereSampler = 'uniform' | 'rejection' | 'cosine' | 'brdf';

export const hemisphereSamplers: readonly HemisphereSampler[] = ['uniform', 'rejection', 'cosine', 'brdf'];

/** Listing 11.10: θ = arccos(ξ₁), φ = 2πξ₂ — cos θ uniform, so directions are uniform; pdf 1/(2π). */
export function sampleUniformHemisphere(random: RandomStream, out: Float64Array | number[]): number {
  const cosTheta = random.float();
  const sinTheta = Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta));
  const phi = 2 * Math.PI * random.float();
  out[0] = sinTheta * Math.cos(phi);
  out[1] = sinTheta * Math.sin(phi);
  out[2] = cosTheta;
  return 1 / (2 * Math.PI);
}

/** Draws before the rejection sampler gives up (2⁻⁶⁴ of the time) and mirrors its last draw instead. */
const maxRejections = 64;

/**
 * Listing 11.11: uniform directions on the whole sphere (θ = arccos(1 − 2ξ₁)), kept when they are on
 * the normal's side. The printed `while (TRUE)` never leaves the loop after accepting; here an
 * accepted sample is returned at once. Half the draws are wasted; pdf 1/(2π) like `uniform`.
 */
export function sampleRejectionHemisphere(random: RandomStream, out: Float64Array | number[]): number {
  for (let attempt = 0; ; attempt++) {
    const cosTheta = 1 - 2 * random.float();
    const sinTheta = Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta));
    const phi = 2 * Math.PI * random.float();
    out[0] = sinTheta * Math.cos(phi);
    out[1] = sinTheta * Math.sin(phi);
    out[2] = cosTheta;
    if (cosTheta > 0) return 1 / (2 * Math.PI);
    if (attempt === maxRejections) {
      out[2] = -cosTheta;
      return 1 / (2 * Math.PI);
    }
  }
}

/**
 * Listing 11.12: θ = arcsin(√ξ₁), φ = 2πξ₂ — directions in proportion to cos θ (Malley: uniform on the
 * disc, lifted to the hemisphere); pdf cos θ/π. With a Lambertian surface the estimator
 * f·cos θ/pdf is the constant albedo: zero variance under a uniform sky.
 */
export function sampleCosineHemisphere(random: RandomStream, out: Float64Array | number[]): number {
  const sinTheta = Math.sqrt(random.float());
  const cosTheta = Math.sqrt(Math.max(0, 1 - sinTheta * sinTheta));
  const phi = 2 * Math.PI * random.float();
  out[0] = sinTheta * Math.cos(phi);
  out[1] = sinTheta * Math.sin(phi);
  out[2] = cosTheta;
  return cosTheta / Math.PI;
}

/** The pdf of the uniform and rejection samplers, and of the cosine one, for a local direction. */
export function hemispherePdf(sampler: 'uniform' | 'rejection' | 'cosine', cosTheta: number): number {
  if (cosTheta <= 0) return 0;
  return sampler === 'cosine' ? cosTheta / Math.PI : 1 / (2 * Math.PI);
}
