import type { Ray } from './ray';

/**
 * Ray–plane intersection (book §11.1, equations 11.3–11.5): the plane a·x + b·y + c·z + d = 0 meets
 * the ray at t = −(a·o_x + b·o_y + c·o_z + d) / (a·d_x + b·d_y + c·d_z). A ray parallel to the plane
 * (denominator 0) misses, and only tMin < t < tMax counts. Returns t, or NaN for no hit.
 */
export function intersectPlane(ray: Ray, a: number, b: number, c: number, d: number): number {
  const o = ray.origin;
  const dir = ray.direction;
  const denominator = a * dir[0] + b * dir[1] + c * dir[2];
  if (denominator === 0) return Number.NaN;
  const t = -(a * o[0] + b * o[1] + c * o[2] + d) / denominator;
  return t > ray.tMin && t < ray.tMax ? t : Number.NaN;
}
