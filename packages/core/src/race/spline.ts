import { atan2 } from '../math/arctangent';
import type { Vec3 } from './model';

/**
 * Closed Catmull-Rom splines on the ground, for the track centreline (book chapter 3: curves
 * interpolating their control points, C1 continuous). Uniform parametrisation: the curve through
 * P1..P2 of each window P0..P3 is
 *   C(t) = ½ [ 2P1 + (−P0 + P2) t + (2P0 − 5P1 + 4P2 − P3) t² + (−P0 + 3P1 − 3P2 + P3) t³ ].
 */

function catmullRom(p0: number, p1: number, p2: number, p3: number, t: number): number {
  const t2 = t * t;
  const t3 = t2 * t;
  return (
    0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (-p0 + 3 * p1 - 3 * p2 + p3) * t3)
  );
}

/**
 * Samples the closed spline through `controlPoints`, `samplesPerSegment` points per segment, the first
 * sample being the first control point. Returns n · samplesPerSegment points; the loop closes implicitly.
 */
export function sampleClosedCatmullRom(controlPoints: readonly Vec3[], samplesPerSegment: number): Vec3[] {
  const n = controlPoints.length;
  const out: Vec3[] = [];
  for (let i = 0; i < n; i++) {
    const p0 = controlPoints[(i - 1 + n) % n];
    const p1 = controlPoints[i];
    const p2 = controlPoints[(i + 1) % n];
    const p3 = controlPoints[(i + 2) % n];
    for (let s = 0; s < samplesPerSegment; s++) {
      const t = s / samplesPerSegment;
      out.push([
        catmullRom(p0[0], p1[0], p2[0], p3[0], t),
        catmullRom(p0[1], p1[1], p2[1], p3[1], t),
        catmullRom(p0[2], p1[2], p2[2], p3[2], t),
      ]);
    }
  }
  return out;
}

/** Per-sample values linearly interpolated between per-control-point values (e.g. road widths). */
export function sampleClosedLinear(values: readonly number[], samplesPerSegment: number): number[] {
  const n = values.length;
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    const a = values[i];
    const b = values[(i + 1) % n];
    for (let s = 0; s < samplesPerSegment; s++) out.push(a + (b - a) * (s / samplesPerSegment));
  }
  return out;
}

/** Unit tangent on the ground at point i of a closed polyline (central difference). */
export function closedTangent(points: readonly Vec3[], i: number): Vec3 {
  const n = points.length;
  const a = points[(i - 1 + n) % n];
  const b = points[(i + 1) % n];
  const dx = b[0] - a[0];
  const dz = b[2] - a[2];
  const len = Math.hypot(dx, dz) || 1;
  return [dx / len, 0, dz / len];
}

/**
 * The two curbs of a road of the given widths along a closed centreline. Left is up × forward,
 * the same side as the book car frame's x axis ([0, 1, 0] × z).
 */
export function curbsFromCenterline(
  centerline: readonly Vec3[],
  widths: readonly number[],
): { leftCurb: Vec3[]; rightCurb: Vec3[] } {
  const leftCurb: Vec3[] = [];
  const rightCurb: Vec3[] = [];
  for (let i = 0; i < centerline.length; i++) {
    const [fx, , fz] = closedTangent(centerline, i);
    const lx = fz;
    const lz = -fx;
    const half = widths[i] / 2;
    const c = centerline[i];
    leftCurb.push([c[0] + lx * half, c[1], c[2] + lz * half]);
    rightCurb.push([c[0] - lx * half, c[1], c[2] - lz * half]);
  }
  return { leftCurb, rightCurb };
}

/** Yaw θ (book convention: forward = [sin θ, 0, cos θ]) of a ground direction. */
export function headingOf(direction: Vec3): number {
  return atan2(direction[0], direction[2]);
}
