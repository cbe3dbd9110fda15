import type { Frustum } from './frustum';

/**
 * A hierarchy of bounding volumes over the scene's objects (§5.5 "Culling" with bounding
 * volume hierarchies): boxes nested in boxes, so one test against the frustum can cull or accept a
 * whole group (a row of trees, a block of buildings) instead of testing each object. Built once per
 * static scene by median split on the longest axis: each node's objects are sorted by the centre of
 * their box along the axis where those centres spread most, and cut in two halves.
 *
 * Ownership: the BVH keeps references to the objects it was built from and never changes them.
 */

/** Axis-aligned box, [minx, miny, minz, maxx, maxy, maxz] (as the race's `bbox`). */
export type Box = [number, number, number, number, number, number];

export interface Bounded {
  /** World-space bounding box. */
  bounds: ArrayLike<number>;
}

export interface BvhNode<T extends Bounded> {
  bounds: Box;
  /** The two halves, absent in a leaf. */
  children?: [BvhNode<T>, BvhNode<T>];
  /** The objects of a leaf (empty in an inner node). */
  objects: T[];
  /** How many objects lie under this node. */
  count: number;
}

export interface BvhOptions {
  /** Largest number of objects a leaf holds. */
  maxLeafSize?: number;
}

export interface CullStats {
  /** Objects handed to `visit` (to be drawn). */
  drawn: number;
  /** Objects skipped because their box, or a box around them, is outside the frustum. */
  culled: number;
  /** Box-frustum tests made: the work culling costs. */
  tests: number;
}

export class Bvh<T extends Bounded> {
  /** null for an empty scene. */
  readonly root: BvhNode<T> | null;
  readonly size: number;

  constructor(objects: readonly T[], { maxLeafSize = 4 }: BvhOptions = {}) {
    if (!(Number.isInteger(maxLeafSize) && maxLeafSize >= 1))
      throw new Error(`render: bvh: maxLeafSize ${maxLeafSize} is not an integer ≥ 1`);
    objects.forEach(({ bounds }, i) => {
      for (let axis = 0; axis < 3; axis++) {
        if (!(bounds[axis] <= bounds[axis + 3]))
          throw new Error(
            `render: bvh: object ${i}: bounds [${Array.from(bounds).join(', ')}] are not min then max`,
          );
      }
    });
    this.size = objects.length;
    this.root = objects.length === 0 ? null : build([...objects], maxLeafSize);
  }

  /**
   * Calls `visit` for every object whose box may be in the frustum and counts the rest. A node
   * wholly inside is accepted without testing what lies under it; wholly outside, culled at once.
   * The objects visited are exactly those a test of every object's own box would keep.
   */
  cull(frustum: Frustum, visit: (object: T) => void): CullStats {
    const stats: CullStats = { drawn: 0, culled: 0, tests: 0 };
    if (this.root) cullNode(this.root, frustum, visit, stats, false);
    return stats;
  }
}

function cullNode<T extends Bounded>(
  node: BvhNode<T>,
  frustum: Frustum,
  visit: (object: T) => void,
  stats: CullStats,
  knownInside: boolean,
): void {
  let inside = knownInside;
  if (!inside) {
    stats.tests++;
    const containment = frustum.testBox(node.bounds);
    if (containment === 'outside') {
      stats.culled += node.count;
      return;
    }
    inside = containment === 'inside';
  }
  if (node.children) {
    cullNode(node.children[0], frustum, visit, stats, inside);
    cullNode(node.children[1], frustum, visit, stats, inside);
    return;
  }
  for (const object of node.objects) {
    // A leaf's box was only 'intersect': each object gets its own test (unless the leaf was inside).
    if (!inside && node.objects.length > 1) {
      stats.tests++;
      if (frustum.testBox(object.bounds) === 'outside') {
        stats.culled++;
        continue;
      }
    }
    stats.drawn++;
    visit(object);
  }
}

function build<T extends Bounded>(objects: T[], maxLeafSize: number): BvhNode<T> {
  const bounds = unionOf(objects);
  if (objects.length <= maxLeafSize) return { bounds, objects, count: objects.length };
  const axis = longestCentreAxis(objects);
  objects.sort((a, b) => centre(a.bounds, axis) - centre(b.bounds, axis));
  const half = objects.length >> 1;
  return {
    bounds,
    objects: [],
    count: objects.length,
    children: [build(objects.slice(0, half), maxLeafSize), build(objects.slice(half), maxLeafSize)],
  };
}

function centre(box: ArrayLike<number>, axis: number): number {
  return (box[axis] + box[axis + 3]) / 2;
}

/** The axis (0 x, 1 y, 2 z) along which the objects' box centres spread most. */
function longestCentreAxis(objects: readonly Bounded[]): number {
  let best = 0;
  let bestSpread = -1;
  for (let axis = 0; axis < 3; axis++) {
    let min = Number.POSITIVE_INFINITY;
    let max = Number.NEGATIVE_INFINITY;
    for (const object of objects) {
      const c = centre(object.bounds, axis);
      min = Math.min(min, c);
      max = Math.max(max, c);
    }
    if (max - min > bestSpread) {
      bestSpread = max - min;
      best = axis;
    }
  }
  return best;
}

/** The smallest box around all the objects' boxes. */
export function unionOf(objects: readonly Bounded[]): Box {
  const box: Box = [
    Number.POSITIVE_INFINITY,
    Number.POSITIVE_INFINITY,
    Number.POSITIVE_INFINITY,
    Number.NEGATIVE_INFINITY,
    Number.NEGATIVE_INFINITY,
    Number.NEGATIVE_INFINITY,
  ];
  for (const { bounds } of objects) {
    for (let i = 0; i < 3; i++) {
      box[i] = Math.min(box[i], bounds[i]);
      box[i + 3] = Math.max(box[i + 3], bounds[i + 3]);
    }
  }
  return box;
}
