import { type BrdfName, diffuseOf, type SurfaceChannel, schlick, specularOf } from '../brdf';
import { type LtcTable, ltcLookup } from './ltc-table';
import { type P3, polygonCosineIntegral } from './polygon-cosine';

/**
 * A rectangular area light's reflected radiance with linearly transformed cosines (Heitz et al. 2016),
 * the CPU form of `render/shaders/area-lights.glsl` (kept side by side), one colour channel: book chapter
 * 6's integral over the emitter (eq. 6.48) for a one-sided Lambertian emitter of constant radiance L_e.
 * The diffuse part is exact — Lambert's f_r = ρ/π turns eq. 6.49 into ρ · L_e · (the polygon's cosine
 * integral, polygon-cosine.ts) — and the glossy lobe of Phong, Blinn-Phong and Cook–Torrance is the
 * fitted Cook–Torrance LTC of the table; Oren–Nayar and Minnaert are lit as Lambert by an area light.
 */

const sub = (a: P3, b: P3): [number, number, number] => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: P3, b: P3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (a: P3): [number, number, number] => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
};
const cross = (a: P3, b: P3): [number, number, number] => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

/** A rectangle light: its four corners in order round it and the side it shines towards. */
export interface RectangleLight {
  corners: readonly [P3, P3, P3, P3];
  /** Unit normal of the emitting side. */
  normal: P3;
  /** Beyond this distance from its centre it lights nothing (faded as a point light's range, 6.37). */
  range?: number;
}

/** The range's fade at the distance d from the light's centre: (1 − (d/range)⁴)² (the point lights'). */
function rangeFade(light: RectangleLight, P: P3): number {
  if (light.range === undefined) return 1;
  const c = [0, 1, 2].map((k) => light.corners.reduce((sum, corner) => sum + corner[k] / 4, 0));
  const x = Math.hypot(c[0] - P[0], c[1] - P[1], c[2] - P[2]) / light.range;
  return x >= 1 ? 0 : Math.max(0, 1 - x ** 4) ** 2;
}

/**
 * The rectangle's corners relative to P in the frame where N is +z and V lies in the xz plane (x towards
 * it): the frame the table's transforms are fitted in (ltc-fit.ts).
 */
export function cornersInShadingFrame(light: RectangleLight, P: P3, N: P3, V: P3): P3[] {
  let t = sub(V, [N[0] * dot(N, V), N[1] * dot(N, V), N[2] * dot(N, V)]);
  if (Math.hypot(...t) < 1e-6) t = Math.abs(N[0]) < 0.9 ? cross(N, [1, 0, 0]) : cross(N, [0, 1, 0]);
  const x = normalize(t);
  const y = cross(N, x);
  return light.corners.map((c) => {
    const d = sub(c, P);
    return [dot(d, x), dot(d, y), dot(d, N)] as P3;
  });
}

/** M⁻¹ = [[a, 0, b], [0, 1, 0], [c, 0, d]] applied to each corner. */
function transformed(corners: readonly P3[], [a, b, c, d]: ArrayLike<number> & Iterable<number>): P3[] {
  return corners.map(([x, y, z]) => [a * x + b * z, y, c * x + d * z] as P3);
}

/** True for the models whose area-light lobe is the table's (a glossy lobe over a diffuse base). */
export function hasGlossyLobe(model: BrdfName): boolean {
  return model === 'phong' || model === 'blinn-phong' || model === 'cook-torrance';
}

/**
 * The radiance reflected towards V from P (normal N) by a rectangle light of radiance `radiance`, for
 * one channel of a surface; zero behind the emitter. `table` null: the diffuse part alone.
 */
export function rectangleLightRadiance(
  light: RectangleLight,
  radiance: number,
  P: P3,
  N: P3,
  V: P3,
  model: BrdfName,
  surface: SurfaceChannel,
  table: LtcTable | null,
): number {
  // One-sided: the light shines only on what is in front of its emitting side.
  if (dot(sub(P, light.corners[0]), light.normal) <= 0) return 0;
  const fade = rangeFade(light, P);
  if (fade === 0) return 0;
  const local = cornersInShadingFrame(light, P, N, V);
  const diffuse = diffuseOf(surface) * polygonCosineIntegral(local);
  if (!hasGlossyLobe(model) || table === null) return radiance * fade * diffuse;
  const cosTheta = Math.max(dot(N, V), 1e-4);
  const cell = ltcLookup(table, surface.roughness, cosTheta);
  const F0 = specularOf(surface);
  const lobe = F0 * (cell[4] - cell[5]) + cell[5];
  const glossy = lobe * polygonCosineIntegral(transformed(local, cell));
  // What Fresnel reflects at the eye's angle does not enter the diffuse base.
  const base = 1 - schlick(F0, cosTheta);
  return radiance * fade * (base * diffuse + glossy);
}
