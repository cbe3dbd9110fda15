// @nvmc/trace: the CPU ray tracer of book chapter 11 (Global Illumination). Pure TypeScript: no DOM,
// no Node APIs, so it runs in Node and in Web Workers.

export * from './accel/accelerator';
export * from './accel/brute-force';
export * from './accel/build-accelerator';
export * from './accel/bvh';
export * from './accel/triangle-set';
export * from './accel/uniform-grid';
export * from './geometry/aabb';
export * from './geometry/plane';
export * from './geometry/ray';
export * from './geometry/sphere';
export * from './geometry/triangle';
export * from './sampling/random-stream';
