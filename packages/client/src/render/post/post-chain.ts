import type { PassBuilder } from '../frame';
import type { TargetDescription } from '../frame-resources';

/**
 * The chain of post-processing passes between the lit scene and tone mapping (book chapter 10: render
 * the scene into a texture, then draw a fullscreen quad whose fragment shader processes the image). Each
 * step creates its own target named `post-…` and reads the picture the step before it made: the last
 * `post-` target created so far this frame, or the lit `scene` when no step ran yet. Tone mapping reads
 * the last one (`latestImage`, in frame-graph.ts so tone mapping's chunk does not load this file), so
 * switching a step off leaves the others chained as they were.
 */
export const postPrefix = 'post-';

/** A step's picture: linear radiance in half floats like the scene (lamps brighter than white). */
export const postTarget: TargetDescription = { colors: ['rgba16f'], filter: 'nearest' };

/** The picture just before the step that created `step` (what unsharp masking subtracts its blur from). */
export function imageBefore(b: PassBuilder, step: string): string {
  let before = 'scene';
  for (const name of b.targets().keys()) {
    if (name === step) return before;
    if (name.startsWith(postPrefix)) before = name;
  }
  throw new Error(`render: post step "${step}" was not created this frame`);
}
