// @nvmc/trace: the CPU ray tracer of book chapter 11 (Global Illumination). Pure TypeScript: no DOM,
// no Node APIs, so it runs in Node and in Web Workers.

export * from './accel/accelerator';
export * from './accel/brute-force';
export * from './accel/build-accelerator';
export * from './accel/bvh';
export * from './accel/triangle-set';
export * from './accel/uniform-grid';
export * from './camera/pinhole-camera';
export * from './geometry/aabb';
export * from './geometry/plane';
export * from './geometry/ray';
export * from './geometry/sphere';
export * from './geometry/triangle';
export * from './image/encode';
export * from './integrators/integrator';
export * from './integrators/path-tracer';
export * from './integrators/render';
export * from './integrators/surface';
export * from './integrators/whitted';
export * from './materials/bsdf';
export * from './materials/fresnel';
export * from './materials/ggx';
export * from './parallel/tiles';
export * from './sampling/frame';
export * from './sampling/hemisphere';
export * from './sampling/random-stream';
export * from './scene/cornell-box';
export * from './scene/lights';
export * from './scene/materials';
export * from './scene/race-geometry';
export * from './scene/race-scene';
export * from './scene/trace-scene';
