import { mat4 } from 'gl-matrix';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { useFullScreenProgram } from '../full-screen-triangle';
import ssaoFragment from '../shaders/ssao.frag.glsl?raw';

/** The AO buffers: the ambient factor (1 open, 0 closed) in one channel (the inspector shows `ssao.color`). */
export const ssaoTarget: TargetDescription = { colors: ['r8'], filter: 'nearest' };

/** N_d directions and samples along each (book chapter 10, screen-space AO, 10.25). */
export const ssaoDirections = 8;
export const ssaoSteps = 6;

interface Resources {
  scene: TargetRef;
  camera: ViewRef;
}

/**
 * Screen-space ambient occlusion (book chapter 10, "Ambient occlusion and screen-space AO", the HBAO of
 * 10.22–10.25; text only in the book): the horizon marched in the scene's depth round every pixel, with
 * the normal buffer the lit pass writes through MRT, into `ssao` — the ambient factor, noisy until the
 * `ssao-blur-x`/`-y` passes smooth it across surfaces and not across their edges; `ssao-apply` then takes
 * the occluded part of the ambient light off the picture. The CPU reference is
 * `post/horizon-occlusion.ts`.
 */
export class SsaoPass implements Pass<Resources> {
  readonly name = 'ssao';
  /** DIRECTIONS × STEPS depths, plus the pixel's own depth and normal. */
  readonly tapsPerPixel = ssaoDirections * ssaoSteps + 2;
  private readonly inverse = mat4.create();

  setup(b: PassBuilder): Resources {
    b.read('scene.depth');
    const scene = b.read('scene.color1');
    // No clear: the full-screen pass writes every pixel (1 where nothing was drawn).
    b.create('ssao', ssaoTarget);
    return { scene, camera: b.view('camera') };
  }

  execute(frame: Frame, { scene, camera }: Resources): void {
    const program = useFullScreenProgram(frame, {
      name: 'ssao',
      fragment: ssaoFragment,
      defines: { DIRECTIONS: ssaoDirections, STEPS: ssaoSteps },
    });
    const depth = scene.target.depth;
    if (!depth) throw new Error('render: pass "ssao" needs the scene\'s depth texture');
    depth.bind(0);
    program.setInt('uDepth', 0);
    scene.target.colors[1].bind(1);
    program.setInt('uNormals', 1);
    const projection = camera.view.camera.projection;
    mat4.invert(this.inverse, projection);
    program.setMat4('uInverseProjection', this.inverse as Float32Array);
    program.setFloat('uPixelsPerMetre', (projection[5] * frame.height) / 2);
    program.setFloat('uRadius', frame.settings.ssaoRadius);
    program.setFloat('uIntensity', frame.settings.ssaoIntensity);
    // A near wall would otherwise send the samples across the whole screen (and miss the corner).
    program.setFloat('uMaxRadiusPixels', 0.15 * frame.height);
    frame.fullScreen.draw();
  }
}
