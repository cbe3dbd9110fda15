import { Hit, type Ray } from '../geometry/ray';
import { intersectTriangle } from '../geometry/triangle';
import type { Accelerator, AcceleratorStats } from './accelerator';
import type { TriangleSet } from './triangle-set';

/** Every triangle tested for every ray: the reference the grid and the BVH are checked against. */
export class BruteForce implements Accelerator {
  readonly stats: AcceleratorStats;
  private readonly scratch = new Hit();

  constructor(private readonly set: TriangleSet) {
    this.stats = { kind: 'brute-force', triangles: set.count, buildMs: 0 };
  }

  intersect(ray: Ray, hit: Hit): boolean {
    let found = false;
    for (let t = 0; t < this.set.count; t++) {
      if (intersectTriangle(ray, this.set.positions, t * 9, t, hit)) found = true;
    }
    return found;
  }

  occluded(ray: Ray, tMax: number): boolean {
    const hit = this.scratch;
    for (let t = 0; t < this.set.count; t++) {
      hit.reset(tMax);
      if (intersectTriangle(ray, this.set.positions, t * 9, t, hit)) return true;
    }
    return false;
  }
}
