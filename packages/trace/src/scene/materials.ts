/** Linear RGB, each channel ≥ 0 (radiance, reflectance or irradiance by context). */
export type Rgb = [number, number, number];

/**
 * The materials the tracer knows, as plain data (book ch. 6 for the models, §11.2.1 for how the
 * tracers use them):
 * - diffuse: Lambertian, f = albedo/π (the 1/π the book's hemicube formula drops is kept here);
 * - conductor: a rough metal, GGX microfacets with Schlick's Fresnel from the reflectance at normal
 *   incidence `f0`; roughness 0 is a perfect mirror;
 * - dielectric: smooth glass, exact Fresnel reflection and Snell refraction with index `ior`.
 * Any material may emit (`emission`, radiance leaving its front side).
 */
export type Material =
  | { kind: 'diffuse'; albedo: Rgb; emission?: Rgb }
  | { kind: 'conductor'; f0: Rgb; roughness: number; emission?: Rgb }
  | { kind: 'dielectric'; ior: number; tint?: Rgb; emission?: Rgb };

/** True when the material scatters only into single directions (mirror, glass): no light sampling there. */
export function isSpecular(m: Material): boolean {
  return m.kind === 'dielectric' || (m.kind === 'conductor' && m.roughness < 1e-3);
}

export function isEmissive(m: Material): boolean {
  return m.emission !== undefined && (m.emission[0] > 0 || m.emission[1] > 0 || m.emission[2] > 0);
}
