import { mat4 } from 'gl-matrix';
import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef, type ViewRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { postTarget } from '../post/post-chain';
import depthOfFieldFragment from '../shaders/depth-of-field.frag.glsl?raw';

/** The largest circle of confusion, pixels (the book's R_max is 7; the shader's constant loop bound). */
export const maxCircleOfConfusion = 8;

interface Resources {
  source: TargetRef;
  scene: TargetRef;
  camera: ViewRef;
}

/**
 * One axis of the photographer's depth of field (book 10.1.2, client 10.0): the book renders depth and
 * colour in two passes of the scene and blurs with a 15×15 box in one; we read the lit scene's own depth
 * (WebGL2 depth textures) and gather separably, x then y, with the depth-aware rule of
 * `post/circle-of-confusion.ts`. The focus distance is the player's car's depth in every camera
 * (`FrameSetup.focusDistance`, `post/car-focus.ts`), or the setting's where the car is not in front.
 */
export class DepthOfFieldPass implements Pass<Resources> {
  readonly name: string;
  /** Every pixel reads 2·MAX_COC + 1 colours and as many depths along its axis. */
  readonly tapsPerPixel = 2 * (2 * maxCircleOfConfusion + 1);
  private readonly axis: 'x' | 'y';
  private readonly inverse = mat4.create();

  constructor(axis: 'x' | 'y') {
    this.axis = axis;
    this.name = `depth-of-field-${axis}`;
  }

  setup(b: PassBuilder): Resources {
    const source = b.read(`${latestImage(b)}.color`);
    const scene = b.read('scene.depth');
    b.create(`post-${this.name}`, postTarget);
    return { source, scene, camera: b.view('camera') };
  }

  execute(frame: Frame, { source, scene, camera }: Resources): void {
    const { settings } = frame;
    const program = useFullScreenProgram(frame, {
      name: 'depth-of-field',
      fragment: depthOfFieldFragment,
      defines: { MAX_COC: maxCircleOfConfusion, AXIS_Y: this.axis === 'y' },
    });
    source.target.colors[0].bind(0);
    program.setInt('uSource', 0);
    const depth = scene.target.depth;
    if (!depth) throw new Error('render: pass "depth-of-field" needs the scene\'s depth texture');
    depth.bind(1);
    program.setInt('uDepth', 1);
    mat4.invert(this.inverse, camera.view.camera.projection);
    program.setMat4('uInverseProjection', this.inverse as Float32Array);
    program.setFloat('uFocusDistance', frame.focusDistance ?? settings.focusDistance);
    program.setFloat('uAperture', settings.aperture);
    frame.fullScreen.draw();
  }
}
