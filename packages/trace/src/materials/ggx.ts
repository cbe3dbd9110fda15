/**
 * The GGX (Trowbridge–Reitz) microfacet distribution and Smith's shadowing for a rough conductor
 * (Walter et al., "Microfacet Models for Refraction through Rough Surfaces", 2007; the Cook–Torrance
 * model of book chapter 6 with this D). Local frame: z is the normal; α = roughness².
 */

/** Normal distribution D(h): α² / (π (cos²θ_h (α² − 1) + 1)²); ∫ D(h) cos θ_h dω = 1. */
export function ggxD(cosH: number, alpha: number): number {
  if (cosH <= 0) return 0;
  const a2 = alpha * alpha;
  const d = cosH * cosH * (a2 - 1) + 1;
  return a2 / (Math.PI * d * d);
}

/** Smith's masking for one direction: 2 cos θ / (cos θ + √(α² + (1 − α²) cos² θ)). */
export function ggxG1(cosV: number, alpha: number): number {
  if (cosV <= 0) return 0;
  const a2 = alpha * alpha;
  return (2 * cosV) / (cosV + Math.sqrt(a2 + (1 - a2) * cosV * cosV));
}

/** A half vector drawn in proportion to D(h) cos θ_h (pdf D cos θ_h), into out; returns cos θ_h. */
export function sampleGgxHalfVector(
  alpha: number,
  u1: number,
  u2: number,
  out: Float64Array | number[],
): number {
  const a2 = alpha * alpha;
  const cosH = Math.sqrt((1 - u1) / (1 + (a2 - 1) * u1));
  const sinH = Math.sqrt(Math.max(0, 1 - cosH * cosH));
  const phi = 2 * Math.PI * u2;
  out[0] = sinH * Math.cos(phi);
  out[1] = sinH * Math.sin(phi);
  out[2] = cosH;
  return cosH;
}
