import { checkNoZeroLengthSegments, checkStrip, checkTrackDoesNotCrossItself } from './checks';
import { dropClosingPoint } from './closed-curbs';
import { defaultSamplesPerSegment } from './defaults';
import { distance } from './geometry';
import type { SurfaceMaterialName, Track, Tunnel, Vec3 } from './model';
import type { IssueCollector } from './race-error';
import { curbsFromCenterline, sampleClosedCatmullRom, sampleClosedLinear } from './spline';

/**
 * The track of a race from either description: two curbs (the book's, and v2 book imports) or a
 * closed Catmull-Rom centreline with widths (v2, book chapter 3). Both end as the same `Track`:
 * curbs, one centreline point per curb pair, widths, cumulative distances and length.
 */

/** Cumulative distances along a closed polyline and its total length (closing segment included). */
export function closedDistances(points: readonly Vec3[]): { distances: number[]; length: number } {
  const distances: number[] = [];
  let length = 0;
  for (let i = 0; i < points.length; i++) {
    distances.push(length);
    length += distance(points[i], points[(i + 1) % points.length]);
  }
  return { distances, length };
}

/**
 * A track from its curbs, in the file's order (the order of the points is the direction of travel,
 * whichever winding that is): centreline = curb midpoints, width = distance between facing points.
 * A curb that repeats its first point at the end (as the book's files do) loses the copy first
 * (closed-curbs.ts); either curb may, or both: what matters is that point i of one still faces
 * point i of the other.
 */
export function trackFromCurbs(
  c: IssueCollector,
  path: string,
  leftCurbAsWritten: Vec3[],
  rightCurbAsWritten: Vec3[],
  surface: SurfaceMaterialName,
): Track | undefined {
  const leftCurb = dropClosingPoint(c, `${path}.leftCurb`, leftCurbAsWritten);
  const rightCurb = dropClosingPoint(c, `${path}.rightCurb`, rightCurbAsWritten);
  const leftClosed = leftCurb.length !== leftCurbAsWritten.length;
  const rightClosed = rightCurb.length !== rightCurbAsWritten.length;
  if (leftCurb.length !== rightCurb.length && (leftClosed || rightClosed)) {
    const count = (n: number, closed: boolean) => `${n} points${closed ? ' besides its closing point' : ''}`;
    c.error(
      `${path}.rightCurb`,
      `${count(rightCurb.length, rightClosed)} but ${path}.leftCurb has ${count(leftCurb.length, leftClosed)} (the curbs must face point by point)`,
    );
    return undefined;
  }
  if (!checkStrip(c, path, leftCurb, rightCurb, { closed: true })) return undefined;
  const centerline: Vec3[] = leftCurb.map((l, i) => {
    const r = rightCurb[i];
    return [(l[0] + r[0]) / 2, (l[1] + r[1]) / 2, (l[2] + r[2]) / 2];
  });
  const before = c.errors.length;
  checkNoZeroLengthSegments(c, `${path}.centerline`, centerline, true);
  if (c.errors.length > before) return undefined;
  checkTrackDoesNotCrossItself(c, path, centerline);
  const widths = leftCurb.map((l, i) => distance(l, rightCurb[i]));
  return { leftCurb, rightCurb, centerline, widths, ...closedDistances(centerline), surface };
}

/** A track from a closed Catmull-Rom centreline: sampled, widths interpolated, curbs offset sideways. */
export function trackFromSpline(
  c: IssueCollector,
  path: string,
  spline: { controlPoints: Vec3[]; widths: number[] | number; samplesPerSegment?: number },
  surface: SurfaceMaterialName,
): Track | undefined {
  const { controlPoints } = spline;
  const samplesPerSegment = spline.samplesPerSegment ?? defaultSamplesPerSegment;
  const before = c.errors.length;
  if (controlPoints.length < 3) {
    c.error(`${path}.controlPoints`, `${controlPoints.length} points, a closed centreline needs at least 3`);
    return undefined;
  }
  const widths =
    typeof spline.widths === 'number' ? controlPoints.map(() => spline.widths as number) : spline.widths;
  if (widths.length !== controlPoints.length) {
    c.error(`${path}.widths`, `${widths.length} widths for ${controlPoints.length} control points`);
  }
  checkNoZeroLengthSegments(c, `${path}.controlPoints`, controlPoints, true);
  if (c.errors.length > before) return undefined;
  const centerline = sampleClosedCatmullRom(controlPoints, samplesPerSegment);
  checkNoZeroLengthSegments(c, `${path} (sampled)`, centerline, true);
  if (c.errors.length > before) return undefined;
  checkTrackDoesNotCrossItself(c, path, centerline);
  const sampledWidths = sampleClosedLinear(widths, samplesPerSegment);
  const { leftCurb, rightCurb } = curbsFromCenterline(centerline, sampledWidths);
  return {
    leftCurb,
    rightCurb,
    centerline,
    widths: sampledWidths,
    ...closedDistances(centerline),
    spline: { controlPoints, widths, samplesPerSegment },
    surface,
  };
}

/** A tunnel over centreline samples from..to (inclusive; wraps past the last sample to the first). */
export function tunnelOverRange(
  c: IssueCollector,
  path: string,
  track: Track,
  { from, to, height }: { from: number; to: number; height: number },
): Tunnel | undefined {
  const n = track.centerline.length;
  let ok = true;
  for (const [key, value] of [
    ['from', from],
    ['to', to],
  ] as const) {
    if (value >= n) {
      c.error(`${path}.${key}`, `${value} is past the last centreline sample (${n - 1})`);
      ok = false;
    }
  }
  if (!ok) return undefined;
  if (from === to) {
    c.error(path, 'from and to are the same centreline sample: a tunnel needs at least 2');
    return undefined;
  }
  const count = ((to - from + n) % n) + 1;
  const indices = Array.from({ length: count }, (_, k) => (from + k) % n);
  return {
    height,
    leftCurb: indices.map((i) => track.leftCurb[i]),
    rightCurb: indices.map((i) => track.rightCurb[i]),
    range: [from, to],
  };
}
