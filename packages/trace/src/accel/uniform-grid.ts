import { intersectAabb } from '../geometry/aabb';
import { Hit, type Ray } from '../geometry/ray';
import { intersectTriangle } from '../geometry/triangle';
import type { Accelerator, AcceleratorStats } from './accelerator';
import { type TriangleSet, triangleBounds } from './triangle-set';

export interface UniformGridOptions {
  /** Cells per axis; when absent, chosen so there are about `density` cells per triangle. */
  resolution?: [number, number, number];
  /** Target cells per triangle for the automatic resolution (book: "an average triangle density per voxel"). */
  density?: number;
  /** Most cells along one axis. */
  maxResolution?: number;
}

/**
 * Uniform spatial subdivision (book §11.1, "Uniform spatial subdivision and its traversal"): the scene
 * box cut into nx × ny × nz equal cells, each listing the triangles whose bounding box overlaps it
 * (Listing 11.2, conservative), walked cell by cell along the ray with the incremental 3D-DDA of
 * Listing 11.4 (Amanatides and Woo's set-up, which the book leaves out).
 *
 * Two departures from the printed listings, both deliberate:
 * - the cell index of a point is ⌊N · (p − min)/(max − min)⌋ clamped to [0, N − 1]; Listing 11.2 as
 *   printed lacks the factor N and would put every triangle in cells 0 and 1;
 * - the resolution may differ per axis (the book's grid is N³): a race is 200 m wide and 30 m high,
 *   so cubic cells need fewer cells across its height.
 * Cells are stored flat (CSR): the triangles of cell c are `items[starts[c] .. starts[c + 1])`.
 */
export class UniformGrid implements Accelerator {
  readonly stats: AcceleratorStats;
  readonly resolution: [number, number, number];
  /** The grid's box, slightly padded so a flat scene still has a volume. */
  readonly box: Float64Array;
  readonly cellSize: Float64Array;
  private readonly starts: Int32Array;
  private readonly items: Int32Array;
  private readonly scratch = new Hit();
  private readonly span = new Float64Array(2);

  constructor(
    private readonly set: TriangleSet,
    { resolution, density = 2, maxResolution = 256 }: UniformGridOptions = {},
  ) {
    const started = performance.now();
    const { boxes, total } = triangleBounds(set);
    const box = Float64Array.from(set.count > 0 ? total : [0, 0, 0, 1, 1, 1]);
    const extent = [0, 0, 0];
    for (let a = 0; a < 3; a++) {
      const pad = 1e-6 * (1 + Math.abs(box[a]) + Math.abs(box[3 + a])) + 1e-4 * (box[3 + a] - box[a]);
      box[a] -= pad;
      box[3 + a] += pad;
      extent[a] = box[3 + a] - box[a];
    }
    this.box = box;
    if (resolution) {
      for (const n of resolution) {
        if (!Number.isInteger(n) || n < 1)
          throw new Error(`trace: uniform grid: resolution must be positive integers, got ${resolution}`);
      }
      this.resolution = [...resolution];
    } else {
      // Cubic cells: (cells per metre)³ · volume = density · triangles.
      const volume = extent[0] * extent[1] * extent[2];
      const perMetre = Math.cbrt((density * Math.max(1, set.count)) / volume);
      this.resolution = extent.map((e) => Math.max(1, Math.min(maxResolution, Math.round(e * perMetre)))) as [
        number,
        number,
        number,
      ];
    }
    const [nx, ny, nz] = this.resolution;
    this.cellSize = Float64Array.from([extent[0] / nx, extent[1] / ny, extent[2] / nz]);
    const cellCount = nx * ny * nz;
    // Listing 11.2 with the factor N: the cell range each triangle's bounding box covers.
    const range = new Int32Array(set.count * 6);
    const counts = new Int32Array(cellCount + 1);
    for (let t = 0; t < set.count; t++) {
      for (let a = 0; a < 3; a++) {
        range[t * 6 + a] = this.cellOf(boxes[t * 6 + a], a);
        range[t * 6 + 3 + a] = this.cellOf(boxes[t * 6 + 3 + a], a);
      }
      this.forCells(range, t, (c) => counts[c]++);
    }
    const starts = new Int32Array(cellCount + 1);
    for (let c = 0; c < cellCount; c++) starts[c + 1] = starts[c] + counts[c];
    const items = new Int32Array(starts[cellCount]);
    const fill = starts.slice(0, cellCount);
    for (let t = 0; t < set.count; t++) this.forCells(range, t, (c) => (items[fill[c]++] = t));
    this.starts = starts;
    this.items = items;
    let filled = 0;
    for (let c = 0; c < cellCount; c++) if (counts[c] > 0) filled++;
    this.stats = {
      kind: 'uniform-grid',
      triangles: set.count,
      buildMs: performance.now() - started,
      resolution: [...this.resolution],
      cells: cellCount,
      filledCells: filled,
      references: items.length,
    };
  }

  /** ⌊N · (x − min)/(max − min)⌋ on axis a, clamped to the grid. */
  private cellOf(x: number, a: number): number {
    const n = this.resolution[a];
    const i = Math.floor((n * (x - this.box[a])) / (this.box[3 + a] - this.box[a]));
    return i < 0 ? 0 : i >= n ? n - 1 : i;
  }

  private forCells(range: Int32Array, t: number, visit: (cell: number) => void): void {
    const [nx, ny] = this.resolution;
    const r = t * 6;
    for (let k = range[r + 2]; k <= range[r + 5]; k++)
      for (let j = range[r + 1]; j <= range[r + 4]; j++)
        for (let i = range[r]; i <= range[r + 3]; i++) visit(i + nx * (j + ny * k));
  }

  intersect(ray: Ray, hit: Hit): boolean {
    return this.walk(ray, hit, false);
  }

  occluded(ray: Ray, tMax: number): boolean {
    return this.walk(ray, this.scratch.reset(tMax), true);
  }

  /**
   * The 3D-DDA (book Listing 11.4): from the entry cell, step to whichever neighbour the ray reaches
   * first (the smallest next crossing t_x, t_y, t_z), testing each cell's triangles. A hit counts only
   * once it lies inside the current cell (t ≤ the cell's exit), because a triangle spanning several
   * cells may be hit beyond this one, behind a nearer triangle of a later cell.
   */
  private walk(ray: Ray, hit: Hit, anyHit: boolean): boolean {
    const span = this.span;
    if (!intersectAabb(ray, this.box, 0, hit.t, span)) return false;
    const o = ray.origin;
    const d = ray.direction;
    const [nx, ny, nz] = this.resolution;
    const tEnter = span[0];
    const tLeave = span[1];
    // Entry cell (the origin's own cell when it is inside the grid: tEnter = tMin).
    let i = this.cellOf(o[0] + tEnter * d[0], 0);
    let j = this.cellOf(o[1] + tEnter * d[1], 1);
    let k = this.cellOf(o[2] + tEnter * d[2], 2);
    const s = this.cellSize;
    const b = this.box;
    const stepX = d[0] > 0 ? 1 : -1;
    const stepY = d[1] > 0 ? 1 : -1;
    const stepZ = d[2] > 0 ? 1 : -1;
    const deltaX = Math.abs(s[0] / d[0]);
    const deltaY = Math.abs(s[1] / d[1]);
    const deltaZ = Math.abs(s[2] / d[2]);
    let nextX = d[0] === 0 ? Infinity : (b[0] + (i + (d[0] > 0 ? 1 : 0)) * s[0] - o[0]) / d[0];
    let nextY = d[1] === 0 ? Infinity : (b[1] + (j + (d[1] > 0 ? 1 : 0)) * s[1] - o[1]) / d[1];
    let nextZ = d[2] === 0 ? Infinity : (b[2] + (k + (d[2] > 0 ? 1 : 0)) * s[2] - o[2]) / d[2];
    const limitX = d[0] > 0 ? nx : -1;
    const limitY = d[1] > 0 ? ny : -1;
    const limitZ = d[2] > 0 ? nz : -1;
    const positions = this.set.positions;
    const items = this.items;
    const starts = this.starts;
    let found = false;
    while (true) {
      const cell = i + nx * (j + ny * k);
      for (let n = starts[cell]; n < starts[cell + 1]; n++) {
        const t = items[n];
        if (intersectTriangle(ray, positions, t * 9, t, hit)) {
          found = true;
          if (anyHit) return true;
        }
      }
      const exit = Math.min(nextX, nextY, nextZ);
      if (found && hit.t <= exit) return true;
      if (exit > tLeave) return found;
      if (nextX < nextY && nextX < nextZ) {
        i += stepX;
        if (i === limitX) return found;
        nextX += deltaX;
      } else if (nextY < nextZ) {
        j += stepY;
        if (j === limitY) return found;
        nextY += deltaY;
      } else {
        k += stepZ;
        if (k === limitZ) return found;
        nextZ += deltaZ;
      }
    }
  }
}
