import { mat4 } from 'gl-matrix';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import ssaoBlurFragment from '../shaders/ssao-blur.frag.glsl?raw';
import { ssaoTarget } from './ssao-pass';

/** Taps each side of a pixel, and the Gaussian's σ in pixels (the 4×4 noise pattern is 4 wide). */
export const ssaoBlurRadius = 4;
const sigma = 2.5;
/** How fast a sample's weight falls with its relative depth difference (0.05 → e^(−1)). */
const depthSharpness = 20;

interface Resources {
  ambient: TargetRef;
  scene: TargetRef;
  camera: ViewRef;
}

/**
 * One axis of the AO buffer's bilateral blur (book chapter 10, screen-space AO: the depth-aware blur
 * keeps edges sharp; `post/horizon-occlusion.ts`, `bilateralWeight`): `ssao` → `ssao-blur-x` →
 * `ssao-blur`, what `ssao-apply` and the inspector read.
 */
export class SsaoBlurPass implements Pass<Resources> {
  readonly name: string;
  readonly tapsPerPixel = 2 * (2 * ssaoBlurRadius + 1);
  private readonly axis: 'x' | 'y';
  private readonly inverse = mat4.create();

  constructor(axis: 'x' | 'y') {
    this.axis = axis;
    this.name = `ssao-blur-${axis}`;
  }

  setup(b: PassBuilder): Resources {
    const ambient = b.read(this.axis === 'x' ? 'ssao.color' : 'ssao-blur-x.color');
    const scene = b.read('scene.depth');
    // No clear: the blur writes every pixel.
    b.create(this.axis === 'x' ? 'ssao-blur-x' : 'ssao-blur', ssaoTarget);
    return { ambient, scene, camera: b.view('camera') };
  }

  execute(frame: Frame, { ambient, scene, camera }: Resources): void {
    const program = useFullScreenProgram(frame, {
      name: 'ssao-blur',
      fragment: ssaoBlurFragment,
      defines: { RADIUS: ssaoBlurRadius, AXIS_Y: this.axis === 'y' },
    });
    ambient.target.colors[0].bind(0);
    program.setInt('uAmbient', 0);
    const depth = scene.target.depth;
    if (!depth) throw new Error(`render: pass "${this.name}" needs the scene's depth texture`);
    depth.bind(1);
    program.setInt('uDepth', 1);
    mat4.invert(this.inverse, camera.view.camera.projection);
    program.setMat4('uInverseProjection', this.inverse as Float32Array);
    program.setFloat('uSigma', sigma);
    program.setFloat('uDepthSharpness', depthSharpness);
    frame.fullScreen.draw();
  }
}
