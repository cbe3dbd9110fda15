import type { Ray } from './ray';

/**
 * Both roots of the ray–sphere equation (book §11.1, 11.7–11.10): (o + t·d − c)·(o + t·d − c) = r²
 * gives a·t² + b·t + c′ = 0 with a = d·d, b = 2·d·(o − c), c′ = (o − c)·(o − c) − r². Solved with the
 * numerically stable forms — the discriminant from the centre's distance to the line, the roots as
 * q/a and c′/q with q = −(b + sign(b)·√Δ)/2 — so a far sphere or a grazing ray does not lose the
 * small root to cancellation. Returns [t0, t1] with t0 ≤ t1, or null when the
 * ray's line misses the sphere. A tangent ray gives the double root t0 = t1.
 */
export function sphereRoots(
  ray: Ray,
  cx: number,
  cy: number,
  cz: number,
  radius: number,
): [number, number] | null {
  const d = ray.direction;
  const ox = ray.origin[0] - cx;
  const oy = ray.origin[1] - cy;
  const oz = ray.origin[2] - cz;
  const a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const b = 2 * (d[0] * ox + d[1] * oy + d[2] * oz);
  const c = ox * ox + oy * oy + oz * oz - radius * radius;
  // b² − 4ac computed as 4a(r² − |f − (f·d/a)·d|²), f = o − c: the squared distance from the centre
  // to the line, which keeps its digits when o is far away (Haines et al., Ray Tracing Gems, ch. 7).
  const s = (d[0] * ox + d[1] * oy + d[2] * oz) / a;
  const lx = ox - s * d[0];
  const ly = oy - s * d[1];
  const lz = oz - s * d[2];
  const discriminant = 4 * a * (radius * radius - (lx * lx + ly * ly + lz * lz));
  if (discriminant < 0) return null;
  if (discriminant === 0) {
    const t = -b / (2 * a);
    return [t, t];
  }
  const q = -0.5 * (b + (b >= 0 ? 1 : -1) * Math.sqrt(discriminant));
  const t0 = q / a;
  const t1 = q === 0 ? t0 : c / q;
  return t0 <= t1 ? [t0, t1] : [t1, t0];
}

/**
 * The nearest hit of the ray with the sphere in (tMin, tMax): the smaller root, or the larger one when
 * the origin is inside the sphere (the smaller is behind it). NaN for no hit.
 */
export function intersectSphere(ray: Ray, cx: number, cy: number, cz: number, radius: number): number {
  const roots = sphereRoots(ray, cx, cy, cz, radius);
  if (!roots) return Number.NaN;
  for (const t of roots) if (t > ray.tMin && t < ray.tMax) return t;
  return Number.NaN;
}
