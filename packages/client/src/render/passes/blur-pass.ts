import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { blurWeights, maxBlurRadius } from '../post/blur-kernels';
import { postTarget } from '../post/post-chain';
import blurFragment from '../shaders/blur.frag.glsl?raw';

/** What a blur is for: the `blur` setting's own blur, or the smoothing of unsharp masking. */
export type BlurUse = 'blur' | 'unsharp';

/**
 * One axis of a separable blur (book 10.1.1 Blurring: "a horizontal pass then a vertical pass", 2N + 1
 * taps each instead of (2N + 1)²): reads the picture so far and writes `post-<use>-<axis>`. The `blur`
 * setting picks box or Gaussian with σ = `blurSigma`; unsharp masking always smooths with the Gaussian.
 */
export class BlurPass implements Pass<{ source: TargetRef }> {
  readonly name: string;
  tapsPerPixel = 0;
  private readonly axis: 'x' | 'y';
  private readonly use: BlurUse;
  private weights: Float32Array | null = null;
  private weightsKey = '';

  constructor(use: BlurUse, axis: 'x' | 'y') {
    this.use = use;
    this.axis = axis;
    this.name = `${use}-${axis}`;
  }

  setup(b: PassBuilder) {
    const source = b.read(`${latestImage(b)}.color`);
    b.create(`post-${this.name}`, postTarget);
    return { source };
  }

  execute(frame: Frame, { source }: { source: TargetRef }): void {
    const { settings } = frame;
    const kind = this.use === 'blur' && settings.blur === 'box' ? 'box' : 'gaussian';
    const weights = this.weightsFor(kind, settings.blurSigma);
    const program = useFullScreenProgram(frame, {
      name: 'blur',
      fragment: blurFragment,
      defines: { MAX_RADIUS: maxBlurRadius, AXIS_Y: this.axis === 'y' },
    });
    source.target.colors[0].bind(0);
    program.setInt('uSource', 0);
    program.setInt('uRadius', (weights.length - 1) / 2);
    program.setFloatArray('uWeights', weights);
    this.tapsPerPixel = weights.length;
    frame.fullScreen.draw();
  }

  /** The weights, recomputed only when the filter or σ changes. */
  private weightsFor(kind: 'box' | 'gaussian', sigma: number): Float32Array {
    const key = `${kind}/${sigma}`;
    if (!this.weights || key !== this.weightsKey) {
      this.weights = blurWeights(kind, sigma);
      this.weightsKey = key;
    }
    return this.weights;
  }
}
