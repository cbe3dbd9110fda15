import { cos, sin } from '../math/trig';
import { defaultCheckpointSpacing, defaultStartGrid } from './defaults';
import { nearestIndex } from './geometry';
import type { Checkpoint, GridSlot, Track, Vec3 } from './model';
import type { IssueCollector } from './race-error';
import { closedTangent, headingOf } from './spline';

/**
 * What a race derives from its track when the file does not give it: the start line, the start
 * heading, the checkpoints and the start grid. Centreline indices stay those of the file: the lap
 * starts at checkpoint 0 (the start line), which need not be centreline point 0.
 */

/** The start line: the centreline point nearest `startPosition`. */
export function startLineIndex(track: Track, startPosition: Vec3): number {
  return nearestIndex(track.centerline, startPosition);
}

/** Heading along the track (direction of travel) at centreline point `index`. */
export function trackHeadingAt(track: Track, index: number): number {
  return headingOf(closedTangent(track.centerline, index));
}

/**
 * One checkpoint every ~`spacing` metres of centreline, the first at the start line: the lap is cut
 * into round(length / spacing) equal stretches and each gate snapped to the nearest centreline point
 * (gates that snap to the same point are merged, so a coarse track gets fewer).
 */
export function defaultCheckpointIndices(
  track: Track,
  startIndex: number,
  spacing = defaultCheckpointSpacing,
): number[] {
  const n = track.centerline.length;
  // Gates snap to centreline points, so there are never more than n of them: the cap also keeps a
  // file with one absurd coordinate (a track 10^12 m long) from asking for 10^10 gates.
  const count = Math.min(n, Math.max(1, Math.round(track.length / spacing)));
  const step = track.length / count;
  // Distances along the lap measured from the start line.
  const along = (i: number) =>
    (track.distances[i] - track.distances[startIndex] + track.length) % track.length;
  const at = (k: number) => (startIndex + k) % n;
  const indices: number[] = [startIndex];
  let k = 0; // the last centreline point (counted from the start line) before the current target
  for (let gate = 1; gate < count; gate++) {
    const target = gate * step;
    while (k + 1 < n && along(at(k + 1)) < target) k++;
    const nearer = k + 1 < n && along(at(k + 1)) - target <= target - along(at(k)) ? k + 1 : k;
    const index = at(nearer);
    if (index !== indices[indices.length - 1] && index !== startIndex) indices.push(index);
  }
  return indices;
}

/**
 * v2 checkpoints: valid centreline indices, distinct, each further along the lap than the one
 * before it counting from the first (the start/finish line).
 */
export function checkCheckpointIndices(
  c: IssueCollector,
  path: string,
  indices: readonly number[],
  n: number,
): boolean {
  const before = c.errors.length;
  if (indices.length === 0) c.error(path, 'empty: give at least the start line, or leave checkpoints out');
  indices.forEach((index, k) => {
    if (index >= n) c.error(`${path}[${k}]`, `${index} is past the last centreline sample (${n - 1})`);
  });
  if (c.errors.length > before) return false;
  const first = indices[0];
  for (let k = 1; k < indices.length; k++) {
    const offset = (indices[k] - first + n) % n;
    const previous = (indices[k - 1] - first + n) % n;
    if (offset <= previous) {
      c.error(
        `${path}[${k}]`,
        `${indices[k]} does not come after ${path}[${k - 1}] (${indices[k - 1]}) along the lap`,
      );
    }
  }
  return c.errors.length === before;
}

/** Checkpoint gates across the track at the given centreline indices. */
export function checkpointsAt(track: Track, indices: readonly number[]): Checkpoint[] {
  return indices.map((index) => ({ index, left: track.leftCurb[index], right: track.rightCurb[index] }));
}

export interface StartGridLayout {
  slots: number;
  rowSpacing: number;
  columnSpacing: number;
}

/**
 * The start grid: rows of two behind `startPosition` along `heading`. The front row is centred on
 * `startPosition`, each next row `rowSpacing` further back; even slots on the left (up × forward,
 * the book car's x axis), odd on the right, `columnSpacing` apart. Every car faces `heading`.
 */
export function startGridSlots(
  startPosition: Vec3,
  heading: number,
  { slots, rowSpacing, columnSpacing }: StartGridLayout = defaultStartGrid,
): GridSlot[] {
  const forward: Vec3 = [sin(heading), 0, cos(heading)];
  const left: Vec3 = [forward[2], 0, -forward[0]];
  const grid: GridSlot[] = [];
  for (let slot = 0; slot < slots; slot++) {
    const back = Math.floor(slot / 2) * rowSpacing;
    const side = ((slot % 2 === 0 ? 1 : -1) * columnSpacing) / 2;
    grid.push({
      position: [
        startPosition[0] - forward[0] * back + left[0] * side,
        startPosition[1],
        startPosition[2] - forward[2] * back + left[2] * side,
      ],
      heading,
    });
  }
  return grid;
}
