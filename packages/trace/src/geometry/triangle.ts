import type { Hit, Ray } from './ray';

/**
 * Watertight ray–triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
 * Intersection", JCGT 2013) — the parametric-surface case of book §11.1 (11.11–11.12) for the
 * triangles the race is made of. The vertices are translated to the ray origin, permuted so the
 * direction's largest axis is z, and sheared so the ray becomes the +z axis; the three 2-D edge
 * functions U, V, W are then evaluated the same way for both triangles that share an edge, so a ray
 * through the edge hits at least one of them (no cracks) — which Möller–Trumbore does not promise.
 *
 * `positions` holds 9 numbers per triangle (v0, v1, v2) from `base`. When the triangle is hit in
 * (ray.tMin, hit.t) the hit is updated (t, id, barycentrics of v1 and v2) and true returned.
 */
export function intersectTriangle(
  ray: Ray,
  positions: Float64Array,
  base: number,
  id: number,
  hit: Hit,
): boolean {
  const o = ray.origin;
  const kx = ray.kx;
  const ky = ray.ky;
  const kz = ray.kz;
  const sx = ray.sx;
  const sy = ray.sy;
  // Vertices relative to the origin, in the permuted axes.
  const az = positions[base + kz] - o[kz];
  const bz = positions[base + 3 + kz] - o[kz];
  const cz = positions[base + 6 + kz] - o[kz];
  const ax = positions[base + kx] - o[kx] - sx * az;
  const ay = positions[base + ky] - o[ky] - sy * az;
  const bx = positions[base + 3 + kx] - o[kx] - sx * bz;
  const by = positions[base + 3 + ky] - o[ky] - sy * bz;
  const cx = positions[base + 6 + kx] - o[kx] - sx * cz;
  const cy = positions[base + 6 + ky] - o[ky] - sy * cz;
  // Scaled barycentrics: the edge functions of the projected triangle at the ray (the 2-D origin).
  const u = cx * by - cy * bx;
  const v = ax * cy - ay * cx;
  const w = bx * ay - by * ax;
  // Inside when all three share a sign (either winding: the race's triangles are two-sided for rays).
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
  const det = u + v + w;
  if (det === 0) return false;
  const sz = ray.sz;
  const t = (u * sz * az + v * sz * bz + w * sz * cz) / det;
  if (!(t > ray.tMin && t < hit.t)) return false;
  hit.t = t;
  hit.triangle = id;
  hit.b1 = v / det;
  hit.b2 = w / det;
  return true;
}
