import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { postTarget } from '../post/post-chain';
import edgesFragment from '../shaders/edges.frag.glsl?raw';

/** The widest outline the `edgeWidth` setting asks for, less one: the expansion's radius. */
export const maxEdgeRadius = 3;

/**
 * The picture with its edges in black (book chapter 10, toon shading, client 10.1), bold when
 * `edgeWidth` > 1: the mask expanded by `edgeWidth` − 1 pixels on every side (exercise 10.5.2 #5).
 * Reads the picture so far and `edge-mask`; writes `post-edges`.
 */
export class EdgesPass implements Pass<{ image: TargetRef; mask: TargetRef }> {
  readonly name = 'edges';
  tapsPerPixel = 0;

  setup(b: PassBuilder) {
    const image = b.read(`${latestImage(b)}.color`);
    const mask = b.read('edge-mask.color');
    b.create('post-edges', postTarget);
    return { image, mask };
  }

  execute(frame: Frame, { image, mask }: { image: TargetRef; mask: TargetRef }): void {
    const radius = Math.min(maxEdgeRadius, Math.max(0, Math.round(frame.settings.edgeWidth) - 1));
    const program = useFullScreenProgram(frame, {
      name: 'edges',
      fragment: edgesFragment,
      defines: { MAX_RADIUS: maxEdgeRadius },
    });
    image.target.colors[0].bind(0);
    mask.target.colors[0].bind(1);
    program.setInt('uImage', 0);
    program.setInt('uMask', 1);
    program.setInt('uRadius', radius);
    this.tapsPerPixel = 1 + (2 * radius + 1) ** 2;
    frame.fullScreen.draw();
  }
}
