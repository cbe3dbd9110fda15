import type { Accelerator, AcceleratorKind } from './accelerator';
import { BruteForce } from './brute-force';
import { Bvh, type BvhOptions } from './bvh';
import type { TriangleSet } from './triangle-set';
import { UniformGrid, type UniformGridOptions } from './uniform-grid';

export const acceleratorKinds: readonly AcceleratorKind[] = ['bvh', 'uniform-grid', 'brute-force'];

/** Builds the structure of the given kind over the triangles. */
export function buildAccelerator(
  set: TriangleSet,
  kind: AcceleratorKind = 'bvh',
  options: { bvh?: BvhOptions; grid?: UniformGridOptions } = {},
): Accelerator {
  switch (kind) {
    case 'bvh':
      return new Bvh(set, options.bvh);
    case 'uniform-grid':
      return new UniformGrid(set, options.grid);
    case 'brute-force':
      return new BruteForce(set);
    default:
      throw new Error(`trace: unknown accelerator "${kind}" (expected ${acceleratorKinds.join(', ')})`);
  }
}
