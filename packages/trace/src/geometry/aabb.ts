import type { Ray } from './ray';

/**
 * The slab test (book §11.1, Listing 11.1): per axis the ray enters the slab between the two planes
 * min.a and max.a at (min.a − o.a)/d.a and leaves at (max.a − o.a)/d.a (swapped when d.a < 0); the
 * ray is inside the box on the overlap of the three intervals. Writes [tNear, tFar] clipped to
 * [ray.tMin, tMax] into `out` and returns true when that overlap is not empty.
 *
 * Beyond the listing: the overlap is clipped to the ray's own interval (a box behind the origin does
 * not count; with the origin inside, tNear is ray.tMin); an axis with d.a = 0 is handled through the
 * IEEE infinities of 1/d.a, and the 0·∞ = NaN of an origin lying exactly on a slab plane is ignored
 * by the comparisons (`t > near` is false for NaN), so such a ray counts as inside that slab:
 * deterministic, and conservative for the acceleration structures.
 */
export function intersectAabb(
  ray: Ray,
  box: ArrayLike<number>,
  offset: number,
  tMax: number,
  out: Float64Array | number[],
): boolean {
  const o = ray.origin;
  const inv = ray.inverse;
  let near = ray.tMin;
  let far = tMax;
  for (let a = 0; a < 3; a++) {
    let t0 = (box[offset + a] - o[a]) * inv[a];
    let t1 = (box[offset + 3 + a] - o[a]) * inv[a];
    if (t0 > t1) {
      const swap = t0;
      t0 = t1;
      t1 = swap;
    }
    if (t0 > near) near = t0;
    if (t1 < far) far = t1;
    if (near > far) return false;
  }
  out[0] = near;
  out[1] = far;
  return true;
}
