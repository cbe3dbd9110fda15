import type { Hit, Ray } from '../geometry/ray';

/** Numbers that describe a built structure (printed by `nvmc render` and the benchmark). */
export interface AcceleratorStats {
  kind: 'brute-force' | 'uniform-grid' | 'bvh';
  triangles: number;
  /** Milliseconds the build took (performance.now; informative, never asserted). */
  buildMs: number;
  /** BVH: nodes, leaves, deepest leaf, most triangles in a leaf. Grid: cells per axis, filled cells, references. */
  [detail: string]: number | string | number[];
}

/**
 * The one interface every ray–scene query goes through (book §11.1: the ray–scene intersection is the
 * main cost of ray tracing, so the structures that speed it up are interchangeable behind it).
 */
export interface Accelerator {
  /** Nearest hit in (ray.tMin, hit.t); updates `hit` and returns true when one was found. */
  intersect(ray: Ray, hit: Hit): boolean;
  /** Any hit in (ray.tMin, tMax): for shadow rays, which need no nearest hit (book §11.2.1, `inShadow`). */
  occluded(ray: Ray, tMax: number): boolean;
  readonly stats: AcceleratorStats;
}

export type AcceleratorKind = AcceleratorStats['kind'];
