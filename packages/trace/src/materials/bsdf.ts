import {
  type HemisphereSampler,
  hemispherePdf,
  sampleCosineHemisphere,
  sampleRejectionHemisphere,
  sampleUniformHemisphere,
} from '../sampling/hemisphere';
import type { RandomStream } from '../sampling/random-stream';
import type { Material, Rgb } from '../scene/materials';
import { isSpecular } from '../scene/materials';
import { fresnelDielectric, fresnelSchlick } from './fresnel';
import { ggxD, ggxG1, sampleGgxHalfVector } from './ggx';

/**
 * Scattering at a surface, in the local shading frame (z = the normal, turned to the side the light
 * leaves towards, so wo.z > 0). `f` is the BSDF value; the path tracer's `factor` of book Listings
 * 11.10–11.12 is f · cos θ / pdf, which `sampleBsdf` returns as `weight`.
 */

/** Smallest GGX α: below it a conductor is treated as a perfect mirror. */
const minAlpha = 1e-3;

export function alphaOf(roughness: number): number {
  return Math.max(minAlpha, roughness * roughness);
}

/** f(wo, wi) into out (0 for the delta lobes of mirrors and glass, and below the surface). */
export function evaluateBsdf(m: Material, wo: ArrayLike<number>, wi: ArrayLike<number>, out: Rgb): Rgb {
  out[0] = out[1] = out[2] = 0;
  if (wi[2] <= 0 || wo[2] <= 0 || isSpecular(m)) return out;
  if (m.kind === 'diffuse') {
    for (let c = 0; c < 3; c++) out[c] = m.albedo[c] / Math.PI;
    return out;
  }
  if (m.kind === 'conductor') {
    const alpha = alphaOf(m.roughness);
    let hx = wo[0] + wi[0];
    let hy = wo[1] + wi[1];
    let hz = wo[2] + wi[2];
    const length = Math.hypot(hx, hy, hz);
    hx /= length;
    hy /= length;
    hz /= length;
    const cosOH = wo[0] * hx + wo[1] * hy + wo[2] * hz;
    const common = (ggxD(hz, alpha) * ggxG1(wo[2], alpha) * ggxG1(wi[2], alpha)) / (4 * wo[2] * wi[2]);
    for (let c = 0; c < 3; c++) out[c] = common * fresnelSchlick(cosOH, m.f0[c]);
  }
  return out;
}

/** Density per solid angle with which `sampleBsdf` picks wi (0 for delta lobes). */
export function bsdfPdf(
  m: Material,
  wo: ArrayLike<number>,
  wi: ArrayLike<number>,
  sampler: HemisphereSampler,
): number {
  if (wi[2] <= 0 || isSpecular(m)) return 0;
  if (sampler !== 'brdf') return hemispherePdf(sampler, wi[2]);
  if (m.kind === 'diffuse') return wi[2] / Math.PI;
  const alpha = alphaOf((m as { roughness: number }).roughness);
  let hx = wo[0] + wi[0];
  let hy = wo[1] + wi[1];
  let hz = wo[2] + wi[2];
  const length = Math.hypot(hx, hy, hz);
  hx /= length;
  hy /= length;
  hz /= length;
  const cosOH = wo[0] * hx + wo[1] * hy + wo[2] * hz;
  if (cosOH <= 0) return 0;
  return (ggxD(hz, alpha) * hz) / (4 * cosOH);
}

/** A sampled direction: wi (local), weight = f·cos/pdf, the pdf, and whether it came from a delta lobe. */
export class BsdfSample {
  readonly wi = new Float64Array(3);
  readonly weight: Rgb = [0, 0, 0];
  pdf = 0;
  delta = false;
  /** Refraction: the ray crosses to the other side of the surface. */
  transmitted = false;
}

/**
 * Draws wi for wo (wo.z > 0). `entering`: for glass, whether wo is outside (on the front of the
 * geometric normal). Returns false when the sample carries no light (below the surface, zero f).
 */
export function sampleBsdf(
  m: Material,
  wo: ArrayLike<number>,
  entering: boolean,
  sampler: HemisphereSampler,
  random: RandomStream,
  s: BsdfSample,
): boolean {
  const wi = s.wi;
  s.transmitted = false;
  if (m.kind === 'dielectric') return sampleGlass(m.ior, m.tint, wo, entering, random, s);
  if (m.kind === 'conductor' && m.roughness * m.roughness < minAlpha) {
    // Perfect mirror: wi = reflect(wo), weight = Fresnel.
    wi[0] = -wo[0];
    wi[1] = -wo[1];
    wi[2] = wo[2];
    for (let c = 0; c < 3; c++) s.weight[c] = fresnelSchlick(wo[2], m.f0[c]);
    s.pdf = 1;
    s.delta = true;
    return true;
  }
  s.delta = false;
  if (sampler === 'uniform') sampleUniformHemisphere(random, wi);
  else if (sampler === 'rejection') sampleRejectionHemisphere(random, wi);
  else if (sampler === 'cosine' || m.kind === 'diffuse') sampleCosineHemisphere(random, wi);
  else {
    // GGX: a half vector in proportion to D cos θ_h, reflected.
    const alpha = alphaOf(m.roughness);
    const h = [0, 0, 0];
    sampleGgxHalfVector(alpha, random.float(), random.float(), h);
    const cosOH = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
    for (let a = 0; a < 3; a++) wi[a] = 2 * cosOH * h[a] - wo[a];
  }
  if (wi[2] <= 0) return false;
  s.pdf = bsdfPdf(m, wo, wi, sampler);
  if (!(s.pdf > 0)) return false;
  if (m.kind === 'diffuse' && (sampler === 'cosine' || sampler === 'brdf')) {
    // f·cos/pdf = (ρ/π)·cos θ/(cos θ/π) = ρ, written as ρ so a Lambertian's factor is exactly ρ.
    for (let c = 0; c < 3; c++) s.weight[c] = m.albedo[c];
    return true;
  }
  evaluateBsdf(m, wo, wi, s.weight);
  const scale = wi[2] / s.pdf;
  for (let c = 0; c < 3; c++) s.weight[c] *= scale;
  return true;
}

/** Smooth glass: reflect with probability F, else refract (Snell), weights tint and 1/η² (radiance). */
function sampleGlass(
  ior: number,
  tint: Rgb | undefined,
  wo: ArrayLike<number>,
  entering: boolean,
  random: RandomStream,
  s: BsdfSample,
): boolean {
  const eta = entering ? ior : 1 / ior;
  const cosI = wo[2];
  const reflectance = fresnelDielectric(cosI, eta);
  s.delta = true;
  s.pdf = 1;
  if (random.float() < reflectance) {
    s.wi[0] = -wo[0];
    s.wi[1] = -wo[1];
    s.wi[2] = wo[2];
    s.weight[0] = s.weight[1] = s.weight[2] = 1;
    return true;
  }
  const cosT = Math.sqrt(Math.max(0, 1 - (1 - cosI * cosI) / (eta * eta)));
  s.wi[0] = -wo[0] / eta;
  s.wi[1] = -wo[1] / eta;
  s.wi[2] = -cosT;
  s.transmitted = true;
  const scale = 1 / (eta * eta);
  for (let c = 0; c < 3; c++) s.weight[c] = (tint ? tint[c] : 1) * scale;
  return true;
}
