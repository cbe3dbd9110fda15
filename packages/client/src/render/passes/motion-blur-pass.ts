import { mat4 } from 'gl-matrix';
import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef, type ViewRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import type { MotionHistory } from '../post/motion-history';
import { postTarget } from '../post/post-chain';
import { unwrittenVelocity } from '../post/scene-buffers';
import motionBlurFragment from '../shaders/motion-blur.frag.glsl?raw';

/** Samples along each pixel's velocity (the book's client takes 40; a frame's motion is rarely more). */
export const motionBlurSteps = 16;

interface Resources {
  image: TargetRef;
  scene: TargetRef;
  camera: ViewRef;
}

/**
 * Motion blur (book chapter 10, "Motion blur", client 10.2): the picture so far averaged along each
 * pixel's velocity, read from `scene.color2` (written with the colour by the lit pass) or, where no
 * surface wrote one, from the camera's own motion. Writes `post-motion-blur`. The panning camera
 * (the photographer locked on the car) keeps the car sharp and blurs the world behind it.
 */
export class MotionBlurPass implements Pass<Resources> {
  readonly name = 'motion-blur';
  readonly tapsPerPixel = 2 * (motionBlurSteps + 1);
  /** The lit pass's matrices of the last frame (handed over by the frame plan); null: no camera motion. */
  history: MotionHistory | null = null;
  private readonly inverse = mat4.create();
  private readonly reprojection = mat4.create();

  setup(b: PassBuilder): Resources {
    const image = b.read(`${latestImage(b)}.color`);
    b.read('scene.depth');
    const scene = b.read('scene.color2');
    b.create('post-motion-blur', postTarget);
    return { image, scene, camera: b.view('camera') };
  }

  execute(frame: Frame, { image, scene, camera }: Resources): void {
    const program = useFullScreenProgram(frame, {
      name: 'motion-blur',
      fragment: motionBlurFragment,
      defines: { STEPS: motionBlurSteps, UNWRITTEN: unwrittenVelocity },
    });
    image.target.colors[0].bind(0);
    scene.target.colors[2].bind(1);
    const depth = scene.target.depth;
    if (!depth) throw new Error('render: pass "motion-blur" needs the scene\'s depth texture');
    depth.bind(2);
    program.setInt('uImage', 0);
    program.setInt('uVelocity', 1);
    program.setInt('uDepth', 2);
    const now = camera.view.camera.viewProjection;
    mat4.invert(this.inverse, now);
    mat4.multiply(this.reprojection, (this.history?.cameraBefore ?? now) as mat4, this.inverse);
    program.setMat4('uReprojection', this.reprojection as Float32Array);
    program.setFloat('uShutter', frame.settings.shutter);
    frame.fullScreen.draw();
  }
}
