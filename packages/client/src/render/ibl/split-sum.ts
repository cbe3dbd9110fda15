/**
 * The split-sum approximation of specular image-based lighting (chapter 7, environment mapping, beyond
 * the book: Karis, "Real Shading in Unreal Engine 4", 2013). The integral of the environment's radiance
 * times a micro-facet BRDF is split into (1) the radiance pre-filtered with the distribution of normals
 * for each roughness (ibl/prefilter.frag.glsl, one mip level per roughness) and (2) the BRDF's integral
 * against a white environment, which depends only on n·v and the roughness and, with Schlick's Fresnel,
 * is F0·A + B: this file's table, computed once on the CPU (it is small) and shared with the tests.
 *
 * The micro-facets are GGX's (Trowbridge–Reitz, α = roughness²) with Smith's masking (k = α/2), the
 * usual pair for pre-filtered maps; chapter 6's Cook–Torrance uses Beckmann's, whose lobe is close to it
 * at the roughnesses of the race's materials.
 */

/** Texels per side of the table: n·v along s, roughness along t. */
export const brdfTableSize = 32;

/** Samples per texel (importance-sampled half vectors: few are needed). */
export const brdfTableSamples = 128;

/** The i-th of n points of the Hammersley set on the unit square (the radical inverse in base 2). */
export function hammersley(i: number, n: number): [number, number] {
  let bits = i >>> 0;
  bits = ((bits << 16) | (bits >>> 16)) >>> 0;
  bits = (((bits & 0x55555555) << 1) | ((bits & 0xaaaaaaaa) >>> 1)) >>> 0;
  bits = (((bits & 0x33333333) << 2) | ((bits & 0xcccccccc) >>> 2)) >>> 0;
  bits = (((bits & 0x0f0f0f0f) << 4) | ((bits & 0xf0f0f0f0) >>> 4)) >>> 0;
  bits = (((bits & 0x00ff00ff) << 8) | ((bits & 0xff00ff00) >>> 8)) >>> 0;
  return [i / n, bits / 4294967296];
}

/** Smith's masking-shadowing for GGX with the image-based k = α/2. */
function smithG(nDotV: number, nDotL: number, alpha: number): number {
  const k = alpha / 2;
  return (nDotV / (nDotV * (1 - k) + k)) * (nDotL / (nDotL * (1 - k) + k));
}

/**
 * The BRDF's integral over the hemisphere against white light, as (A, B): the surface reflects
 * F0·A + B of it, for a view at `nDotV` from the normal and `roughness` (0 smooth … 1).
 */
export function integrateBrdf(
  nDotV: number,
  roughness: number,
  samples = brdfTableSamples,
): [number, number] {
  const alpha = roughness * roughness;
  const cv = Math.min(1, Math.max(nDotV, 1e-4));
  // The view in the normal's frame (normal +z).
  const v = [Math.sqrt(1 - cv * cv), 0, cv];
  let a = 0;
  let b = 0;
  for (let i = 0; i < samples; i++) {
    const [u1, u2] = hammersley(i, samples);
    // A half vector from GGX's distribution of normals (D(h) cos θ_h as the density).
    const phi = 2 * Math.PI * u1;
    const cosH = Math.sqrt((1 - u2) / (1 + (alpha * alpha - 1) * u2));
    const sinH = Math.sqrt(1 - cosH * cosH);
    const h = [sinH * Math.cos(phi), sinH * Math.sin(phi), cosH];
    const vDotH = v[0] * h[0] + v[1] * h[1] + v[2] * h[2];
    const lz = 2 * vDotH * h[2] - v[2];
    if (lz <= 0) continue;
    const nDotH = Math.max(h[2], 0);
    const clampedVdotH = Math.max(vDotH, 0);
    // Weight of the sample: G · (v·h) / ((n·h)(n·v)), the density's terms cancelled against the BRDF's.
    const weight = (smithG(cv, lz, alpha) * clampedVdotH) / Math.max(nDotH * cv, 1e-8);
    const fresnel = (1 - clampedVdotH) ** 5;
    a += (1 - fresnel) * weight;
    b += fresnel * weight;
  }
  return [a / samples, b / samples];
}

/** The whole table, (A, B) per texel, row by row from roughness 0 (texel centres: (i + ½) / size). */
export function brdfTable(size = brdfTableSize, samples = brdfTableSamples): Float32Array {
  const table = new Float32Array(size * size * 2);
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const [a, b] = integrateBrdf((i + 0.5) / size, (j + 0.5) / size, samples);
      table[(j * size + i) * 2] = a;
      table[(j * size + i) * 2 + 1] = b;
    }
  return table;
}
