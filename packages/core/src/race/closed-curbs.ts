import { distance } from './geometry';
import type { Vec3 } from './model';
import type { IssueCollector } from './race-error';

/**
 * Curbs that close their loop explicitly. The book's published races repeat the first point of each
 * curb at the end (75 triples, the 75th equal to the 1st), while our model closes every track by
 * itself (the last point joins the first). Such a curb is accepted: the repeated point is dropped,
 * with a warning, so a file that closes explicitly and one that does not give the same track.
 */

/** How close (metres) the last point must come to the first to count as the same point: 1 mm. */
export const closingPointTolerance = 0.001;

/** Whether a curb ends with a copy of its first point (exactly or within `closingPointTolerance`). */
export function closesExplicitly(points: readonly Vec3[]): boolean {
  if (points.length < 2) return false;
  return distance(points[0], points[points.length - 1]) <= closingPointTolerance;
}

/**
 * The curb without its closing copy of the first point, warning at `path` when there was one.
 * Only the last point is dropped, so every other point keeps its index in the file for later messages.
 */
export function dropClosingPoint(c: IssueCollector, path: string, points: Vec3[]): Vec3[] {
  if (!closesExplicitly(points)) return points;
  const gap = distance(points[0], points[points.length - 1]);
  const within = gap === 0 ? '' : ` (within ${+(gap * 1000).toFixed(3)} mm)`;
  c.warn(path, `the last point repeats the first${within}; the loop is closed once`);
  return points.slice(0, -1);
}

/** A curb as the book writes it: the first point repeated at the end, closing the loop explicitly. */
export function withClosingPoint(points: readonly Vec3[]): Vec3[] {
  return points.length > 0 ? [...points, points[0]] : [...points];
}
