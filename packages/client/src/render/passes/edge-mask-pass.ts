import { mat4 } from 'gl-matrix';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { useFullScreenProgram } from '../full-screen-triangle';
import edgeMaskFragment from '../shaders/edge-mask.frag.glsl?raw';

/** The edge mask: 1 on an edge, 0 elsewhere (the inspector shows it as `edge-mask.color`). */
export const edgeMaskTarget: TargetDescription = { colors: ['r8'], filter: 'nearest' };

interface Resources {
  scene: TargetRef;
  camera: ViewRef;
}

/**
 * Where the picture gets its black outlines (book chapter 10, "Edge detection", client 10.1): the Sobel
 * or Prewitt masks (the `edges` setting) over the scene's depth and its normal buffer, `scene.color1`,
 * which the lit pass writes through MRT when edges are on. Writes `edge-mask`; the `edges` pass draws it.
 */
export class EdgeMaskPass implements Pass<Resources> {
  readonly name = 'edge-mask';
  /** A 3×3 neighbourhood of depths and normals. */
  readonly tapsPerPixel = 18;
  private readonly inverse = mat4.create();

  setup(b: PassBuilder): Resources {
    b.read('scene.depth');
    const scene = b.read('scene.color1');
    b.create('edge-mask', edgeMaskTarget, { color: [0, 0, 0, 1] });
    return { scene, camera: b.view('camera') };
  }

  execute(frame: Frame, { scene, camera }: Resources): void {
    const program = useFullScreenProgram(frame, {
      name: 'edge-mask',
      fragment: edgeMaskFragment,
      defines: { PREWITT: frame.settings.edges === 'prewitt' },
    });
    const depth = scene.target.depth;
    if (!depth) throw new Error('render: pass "edge-mask" needs the scene\'s depth texture');
    depth.bind(0);
    program.setInt('uDepth', 0);
    scene.target.colors[1].bind(1);
    program.setInt('uNormals', 1);
    const projection = camera.view.camera.projection;
    mat4.invert(this.inverse, projection);
    program.setMat4('uInverseProjection', this.inverse as Float32Array);
    // A pixel's angle on the view axis: the screen's height spans 2 / P[5] at unit distance.
    program.setFloat('uPixelAngle', 2 / (projection[5] * frame.height));
    frame.fullScreen.draw();
  }
}
