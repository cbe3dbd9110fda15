import { mat4 } from 'gl-matrix';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef, type ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { useFullScreenProgram } from '../full-screen-triangle';
import type { MotionHistory } from '../post/motion-history';
import { postTarget } from '../post/post-chain';
import { unwrittenVelocity } from '../post/scene-buffers';
import taaFragment from '../shaders/taa.frag.glsl?raw';

/** The frames so far, averaged: kept from one frame to the next (created without a clear), read bilinearly. */
const historyTarget: TargetDescription = { colors: ['rgba16f'], filter: 'linear' };

/** This frame's share of the average once there is a history (an exponential window of about 10 frames). */
export const taaCurrentWeight = 0.1;

interface Resources {
  image: TargetRef;
  scene: TargetRef;
  output: TargetRef;
  history: TargetRef;
  camera: ViewRef;
}

/**
 * Temporal antialiasing (`antialiasing=taa`; beyond the book — the off-screen scene has no MSAA, chapter
 * 5's aliasing): the app jitters the camera's projection by a Halton offset each frame
 * (post/taa-jitter.ts); this pass blends the frame into `taa-history`, the average of the frames before,
 * read where the pixel's surface was last frame through the velocity buffer (`scene.color2`), clamped to
 * the pixel's neighbourhood against ghosts, into `post-taa`, then copies the result into the history.
 */
export class TaaPass implements Pass<Resources> {
  readonly name = 'taa';
  /** Nine neighbours, the history, the velocity (and the depth where the sky wrote none). */
  readonly tapsPerPixel = 12;
  /** The camera the velocities were measured from (the lit pass's), handed over by the frame plan. */
  history: MotionHistory | null = null;
  private lastJitter: readonly [number, number] | null = null;
  private lastWidth = 0;
  private lastHeight = 0;
  private readonly inverse = mat4.create();
  private readonly reprojection = mat4.create();

  setup(b: PassBuilder, _frame: FrameSetup): Resources {
    const image = b.read(`${latestImage(b)}.color`);
    b.read('scene.depth');
    const scene = b.read('scene.color2');
    const output = b.create('post-taa', postTarget);
    const history = b.create('taa-history', historyTarget);
    return { image, scene, output, history, camera: b.view('camera') };
  }

  execute(frame: Frame, { image, scene, output, history, camera }: Resources): void {
    const { state } = frame.context;
    const jitter = frame.jitter ?? ([0, 0] as const);
    // The first frame, or a new size: no history to blend with yet.
    const fresh =
      this.lastJitter === null || frame.width !== this.lastWidth || frame.height !== this.lastHeight;
    const last = this.lastJitter ?? jitter;
    output.target.bind();
    const program = useFullScreenProgram(frame, {
      name: 'taa',
      fragment: taaFragment,
      defines: { UNWRITTEN: unwrittenVelocity },
    });
    image.target.colors[0].bind(0);
    program.setInt('uImage', 0);
    history.target.colors[0].bind(1);
    program.setInt('uHistory', 1);
    scene.target.colors[2].bind(2);
    program.setInt('uVelocity', 2);
    const depth = scene.target.depth;
    if (!depth) throw new Error('render: pass "taa" needs the scene\'s depth texture');
    depth.bind(3);
    program.setInt('uDepth', 3);
    const now = camera.view.camera.viewProjection;
    mat4.invert(this.inverse, now);
    mat4.multiply(this.reprojection, (this.history?.cameraBefore ?? now) as mat4, this.inverse);
    program.setMat4('uReprojection', this.reprojection as Float32Array);
    // Velocities are in texture units (half the NDC difference); a jitter of j pixels is j / size of them.
    program.setVec2('uJitterDelta', [
      (jitter[0] - last[0]) / frame.width,
      (jitter[1] - last[1]) / frame.height,
    ]);
    program.setFloat('uCurrentWeight', fresh ? 1 : taaCurrentWeight);
    frame.fullScreen.draw();
    state.blitColor(
      output.target.framebuffer().framebuffer,
      history.target.framebuffer().framebuffer,
      frame.width,
      frame.height,
    );
    this.lastJitter = jitter;
    this.lastWidth = frame.width;
    this.lastHeight = frame.height;
  }
}
