/**
 * The cosine-weighted solid angle of a polygon seen from a point (Lambert's formula for the form factor of
 * a polygon, the closed form of book chapter 6's area-light integral, eq. 6.49, for a constant-radiance
 * Lambertian emitter): with the point at the origin and its normal along +z, the polygon clipped to the
 * upper half space and each vertex projected onto the unit sphere,
 *
 *   ∫_A cos θ / π dω = (1/2π) Σ_edges θ_e · (n_e)_z,
 *
 * θ_e the angle the edge subtends and n_e the unit normal of the plane through the edge and the point.
 * The result is the fraction of a cosine lobe the polygon covers: 0 … 1 (1: the whole hemisphere).
 * Linearly transformed cosines (Heitz et al. 2016) reduce a glossy lobe to this same integral
 * (ltc-evaluate.ts); the shader's copy is `render/shaders/area-lights.glsl` (kept side by side).
 */

export type P3 = readonly [number, number, number];

/**
 * One edge's term θ · n_z · sin θ / sin θ, with θ from atan2(|a × b|, a · b) (accurate at every angle
 * in single precision too, where acos of a dot product near 1 is not).
 */
function edgeTerm(a: P3, b: P3): number {
  const cx = a[1] * b[2] - a[2] * b[1];
  const cy = a[2] * b[0] - a[0] * b[2];
  const cz = a[0] * b[1] - a[1] * b[0];
  const s = Math.hypot(cx, cy, cz);
  const c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  if (s < 1e-12) return 0;
  return (Math.atan2(s, c) / s) * cz;
}

/**
 * The polygon (vertices relative to the point, in the frame where the normal is +z) cut to z ≥ 0
 * (Sutherland–Hodgman against one plane): a rectangle gives at most five vertices.
 */
export function clipToUpperHalfSpace(polygon: readonly P3[]): P3[] {
  const out: P3[] = [];
  for (let i = 0; i < polygon.length; i++) {
    const a = polygon[i];
    const b = polygon[(i + 1) % polygon.length];
    if (a[2] >= 0) out.push(a);
    if (a[2] >= 0 !== b[2] >= 0) {
      const t = a[2] / (a[2] - b[2]);
      out.push([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, 0]);
    }
  }
  return out;
}

const toSphere = (p: P3): P3 => {
  const l = Math.hypot(p[0], p[1], p[2]);
  return [p[0] / l, p[1] / l, p[2] / l];
};

/**
 * ∫ over the polygon of cos θ / π dω for a point at the origin facing +z; either winding (the caller
 * decides which side of the polygon emits).
 */
export function polygonCosineIntegral(polygon: readonly P3[]): number {
  const clipped = clipToUpperHalfSpace(polygon);
  if (clipped.length < 3) return 0;
  const unit = clipped.map(toSphere);
  let sum = 0;
  for (let i = 0; i < unit.length; i++) sum += edgeTerm(unit[i], unit[(i + 1) % unit.length]);
  return Math.abs(sum) / (2 * Math.PI);
}
