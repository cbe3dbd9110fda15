import { Hit, type Ray } from '../geometry/ray';
import { intersectTriangle } from '../geometry/triangle';
import type { Accelerator, AcceleratorStats } from './accelerator';
import { type TriangleSet, triangleBounds } from './triangle-set';

export interface BvhOptions {
  /** Centroid bins per axis for the surface area heuristic. */
  bins?: number;
  /** A node with at most this many triangles always becomes a leaf. */
  leafSize?: number;
  /** A node with more triangles than this is always split (when its centroids can be). */
  maxLeafSize?: number;
  /** Cost of visiting a node relative to one ray–triangle test. */
  traversalCost?: number;
}

/** Deepest a traversal stack can get; the build stops splitting well before (it halves ranges). */
const STACK_SIZE = 128;

/**
 * Bounding volume hierarchy (book §11.1, "Bounding volume hierarchy"): a binary tree of boxes whose
 * leaves list triangles. Built top down; each node is split where the surface area heuristic (SAH)
 * says a ray will do the least work: the triangles' centroids are dropped into `bins` equal bins
 * along each axis and every bin boundary is costed as traversal + Σ (area(child)/area(node)) ·
 * triangles(child) (the book's listings 11.5–11.6 split at the median; the SAH is our improvement).
 *
 * Flattened into typed arrays in depth-first order — the book's *partition sorting*: a node's left
 * child is the next node, a leaf points at a contiguous run of the reordered triangles. Traversal is
 * ordered: the child on the ray's side of the split plane first, and the nearest hit so far prunes
 * every box behind it; it goes on until the stack is empty, as the book says, since a hit in the
 * near child does not rule out a nearer one in the far child when the boxes overlap.
 */
export class Bvh implements Accelerator {
  readonly stats: AcceleratorStats;
  /** 6 per node: min x, y, z, max x, y, z. */
  readonly nodeBounds: Float64Array;
  /** 3 per node: leaf → first triangle, count > 0, −1; inner → right child, 0, split axis. */
  readonly nodeData: Int32Array;
  readonly nodeCount: number;
  /** Triangle positions in leaf order, and the scene id of each. */
  private readonly positions: Float64Array;
  private readonly ids: Int32Array;
  private readonly stack = new Int32Array(STACK_SIZE);
  private readonly scratch = new Hit();

  constructor(set: TriangleSet, options: BvhOptions = {}) {
    const started = performance.now();
    const builder = new BvhBuilder(set, options);
    this.nodeBounds = builder.bounds.slice(0, builder.nodes * 6);
    this.nodeData = builder.data.slice(0, builder.nodes * 3);
    this.nodeCount = builder.nodes;
    this.ids = builder.order;
    this.positions = new Float64Array(set.count * 9);
    for (let n = 0; n < set.count; n++) {
      this.positions.set(set.positions.subarray(this.ids[n] * 9, this.ids[n] * 9 + 9), n * 9);
    }
    this.stats = {
      kind: 'bvh',
      triangles: set.count,
      buildMs: performance.now() - started,
      nodes: builder.nodes,
      leaves: builder.leaves,
      maxDepth: builder.maxDepth,
      maxLeafTriangles: builder.maxLeafTriangles,
    };
  }

  intersect(ray: Ray, hit: Hit): boolean {
    return this.traverse(ray, hit, false);
  }

  occluded(ray: Ray, tMax: number): boolean {
    return this.traverse(ray, this.scratch.reset(tMax), true);
  }

  private traverse(ray: Ray, hit: Hit, anyHit: boolean): boolean {
    if (this.nodeCount === 0) return false;
    const bounds = this.nodeBounds;
    const data = this.nodeData;
    const positions = this.positions;
    const ids = this.ids;
    const stack = this.stack;
    const o = ray.origin;
    const inv = ray.inverse;
    const ox = o[0];
    const oy = o[1];
    const oz = o[2];
    const ix = inv[0];
    const iy = inv[1];
    const iz = inv[2];
    const tMin = ray.tMin;
    let found = false;
    let top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const node = stack[--top];
      // Slab test inlined (geometry/aabb.ts explains the NaN and infinity cases), pruned by the hit.
      const b = node * 6;
      let near = tMin;
      let far = hit.t;
      let t0 = (bounds[b] - ox) * ix;
      let t1 = (bounds[b + 3] - ox) * ix;
      if (t0 > t1) {
        const s = t0;
        t0 = t1;
        t1 = s;
      }
      if (t0 > near) near = t0;
      if (t1 < far) far = t1;
      if (near > far) continue;
      t0 = (bounds[b + 1] - oy) * iy;
      t1 = (bounds[b + 4] - oy) * iy;
      if (t0 > t1) {
        const s = t0;
        t0 = t1;
        t1 = s;
      }
      if (t0 > near) near = t0;
      if (t1 < far) far = t1;
      if (near > far) continue;
      t0 = (bounds[b + 2] - oz) * iz;
      t1 = (bounds[b + 5] - oz) * iz;
      if (t0 > t1) {
        const s = t0;
        t0 = t1;
        t1 = s;
      }
      if (t0 > near) near = t0;
      if (t1 < far) far = t1;
      if (near > far) continue;
      const d = node * 3;
      const count = data[d + 1];
      if (count > 0) {
        const first = data[d];
        for (let n = first; n < first + count; n++) {
          if (intersectTriangle(ray, positions, n * 9, ids[n], hit)) {
            if (anyHit) return true;
            found = true;
          }
        }
      } else if ((data[d + 2] === 0 ? ix : data[d + 2] === 1 ? iy : iz) < 0) {
        // Ray going towards −axis: the right (upper) child is nearer; push it last so it pops first.
        stack[top++] = node + 1;
        stack[top++] = data[d];
      } else {
        stack[top++] = data[d];
        stack[top++] = node + 1;
      }
    }
    return found;
  }
}

/** The top-down binned-SAH build, writing the flattened nodes. */
class BvhBuilder {
  bounds: Float64Array;
  data: Int32Array;
  nodes = 0;
  leaves = 0;
  maxDepth = 0;
  maxLeafTriangles = 0;
  /** Scene ids of the triangles, permuted into leaf order as the build partitions them. */
  readonly order: Int32Array;
  private readonly boxes: Float64Array;
  private readonly centroids: Float64Array;
  private readonly bins: number;
  private readonly leafSize: number;
  private readonly maxLeafSize: number;
  private readonly traversalCost: number;
  private readonly binBoxes: Float64Array;
  private readonly binCounts: Int32Array;
  private readonly rightAreas: Float64Array;
  private readonly rightCounts: Int32Array;

  constructor(
    set: TriangleSet,
    { bins = 16, leafSize = 2, maxLeafSize = 16, traversalCost = 1 }: BvhOptions,
  ) {
    this.bins = bins;
    this.leafSize = leafSize;
    this.maxLeafSize = maxLeafSize;
    this.traversalCost = traversalCost;
    this.binBoxes = new Float64Array(bins * 6);
    this.binCounts = new Int32Array(bins);
    this.rightAreas = new Float64Array(bins);
    this.rightCounts = new Int32Array(bins);
    const { boxes } = triangleBounds(set);
    this.boxes = boxes;
    this.centroids = new Float64Array(set.count * 3);
    for (let t = 0; t < set.count; t++) {
      for (let a = 0; a < 3; a++) this.centroids[t * 3 + a] = 0.5 * (boxes[t * 6 + a] + boxes[t * 6 + 3 + a]);
    }
    this.order = new Int32Array(set.count);
    for (let t = 0; t < set.count; t++) this.order[t] = t;
    const capacity = Math.max(1, 2 * set.count);
    this.bounds = new Float64Array(capacity * 6);
    this.data = new Int32Array(capacity * 3);
    if (set.count > 0) this.build(0, set.count, 0);
  }

  /** Builds the node for triangles order[start..end) and returns its index. */
  private build(start: number, end: number, depth: number): number {
    const node = this.nodes++;
    const count = end - start;
    const b = node * 6;
    const box = this.bounds;
    box.fill(Infinity, b, b + 3);
    box.fill(-Infinity, b + 3, b + 6);
    const centroidBox = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    for (let n = start; n < end; n++) {
      const t = this.order[n];
      for (let a = 0; a < 3; a++) {
        if (this.boxes[t * 6 + a] < box[b + a]) box[b + a] = this.boxes[t * 6 + a];
        if (this.boxes[t * 6 + 3 + a] > box[b + 3 + a]) box[b + 3 + a] = this.boxes[t * 6 + 3 + a];
        const c = this.centroids[t * 3 + a];
        if (c < centroidBox[a]) centroidBox[a] = c;
        if (c > centroidBox[3 + a]) centroidBox[3 + a] = c;
      }
    }
    if (depth > this.maxDepth) this.maxDepth = depth;
    // A flat node (all its triangles in one plane, as the ground) has area 0: any split then costs
    // just the traversal, which still beats a leaf of many triangles.
    const nodeArea = Math.max(area(box, b), Number.MIN_VALUE);
    const split = count <= this.leafSize ? null : this.bestSplit(start, end, centroidBox, nodeArea);
    if (split === null || depth >= STACK_SIZE / 2 - 2) return this.leaf(node, start, count);
    const { axis, bin, cost } = split;
    if (cost >= count && count <= this.maxLeafSize) return this.leaf(node, start, count);
    // Partition order[start..end) so the triangles of bins ≤ bin come first.
    const lo = centroidBox[axis];
    const scale = this.bins / (centroidBox[3 + axis] - lo);
    let i = start;
    let j = end - 1;
    while (i <= j) {
      const t = this.order[i];
      if (this.binOf(this.centroids[t * 3 + axis], lo, scale) <= bin) i++;
      else {
        this.order[i] = this.order[j];
        this.order[j--] = t;
      }
    }
    let middle = i;
    // Every centroid in one bin (can only happen through rounding): halve the range instead.
    if (middle === start || middle === end) middle = (start + end) >> 1;
    this.build(start, middle, depth + 1);
    const right = this.build(middle, end, depth + 1);
    const d = node * 3;
    this.data[d] = right;
    this.data[d + 1] = 0;
    this.data[d + 2] = axis;
    return node;
  }

  private leaf(node: number, start: number, count: number): number {
    const d = node * 3;
    this.data[d] = start;
    this.data[d + 1] = count;
    this.data[d + 2] = -1;
    this.leaves++;
    if (count > this.maxLeafTriangles) this.maxLeafTriangles = count;
    return node;
  }

  private binOf(c: number, lo: number, scale: number): number {
    const k = Math.floor((c - lo) * scale);
    return k < 0 ? 0 : k >= this.bins ? this.bins - 1 : k;
  }

  /** The cheapest bin boundary over the three axes, with its SAH cost in triangle tests. */
  private bestSplit(
    start: number,
    end: number,
    centroidBox: number[],
    nodeArea: number,
  ): { axis: number; bin: number; cost: number } | null {
    let best: { axis: number; bin: number; cost: number } | null = null;
    const bins = this.bins;
    const binBoxes = this.binBoxes;
    const counts = this.binCounts;
    for (let axis = 0; axis < 3; axis++) {
      const lo = centroidBox[axis];
      const extent = centroidBox[3 + axis] - lo;
      if (!(extent > 0)) continue;
      const scale = bins / extent;
      counts.fill(0);
      for (let k = 0; k < bins; k++) {
        binBoxes.fill(Infinity, k * 6, k * 6 + 3);
        binBoxes.fill(-Infinity, k * 6 + 3, k * 6 + 6);
      }
      for (let n = start; n < end; n++) {
        const t = this.order[n];
        const k = this.binOf(this.centroids[t * 3 + axis], lo, scale);
        counts[k]++;
        for (let a = 0; a < 6; a++) {
          const v = this.boxes[t * 6 + a];
          if (a < 3 ? v < binBoxes[k * 6 + a] : v > binBoxes[k * 6 + a]) binBoxes[k * 6 + a] = v;
        }
      }
      // Sweep from the right: area and count of bins k+1.. for each boundary k.
      const grow = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
      let right = 0;
      for (let k = bins - 1; k > 0; k--) {
        right += counts[k];
        include(grow, binBoxes, k * 6);
        this.rightAreas[k - 1] = right > 0 ? area(grow, 0) : 0;
        this.rightCounts[k - 1] = right;
      }
      grow.fill(Infinity, 0, 3);
      grow.fill(-Infinity, 3, 6);
      let left = 0;
      for (let k = 0; k < bins - 1; k++) {
        left += counts[k];
        include(grow, binBoxes, k * 6);
        if (left === 0 || this.rightCounts[k] === 0) continue;
        const cost =
          this.traversalCost + (area(grow, 0) * left + this.rightAreas[k] * this.rightCounts[k]) / nodeArea;
        if (best === null || cost < best.cost) best = { axis, bin: k, cost };
      }
    }
    return best;
  }
}

function include(box: number[], from: Float64Array, offset: number): void {
  for (let a = 0; a < 3; a++) {
    if (from[offset + a] < box[a]) box[a] = from[offset + a];
    if (from[offset + 3 + a] > box[3 + a]) box[3 + a] = from[offset + 3 + a];
  }
}

/** Surface area of a box (half of it: only ratios are used). */
function area(box: ArrayLike<number>, b: number): number {
  const x = box[b + 3] - box[b];
  const y = box[b + 4] - box[b + 1];
  const z = box[b + 5] - box[b + 2];
  if (!(x >= 0)) return 0;
  return x * y + y * z + z * x;
}
