import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { imageBefore, postTarget } from '../post/post-chain';
import unsharpFragment from '../shaders/unsharp.frag.glsl?raw';

/**
 * Unsharp masking (book chapter 10, "Sharpen", Figure 10.14 with λ = 0.6): after the `unsharp-x` and
 * `unsharp-y` blur passes smooth the picture with the Gaussian of σ = `blurSigma`, this pass adds back
 * λ = `unsharp` times the detail the blur removed, I + λ (I − I_smooth), into `post-unsharp`.
 */
export class UnsharpPass implements Pass<{ image: TargetRef; smooth: TargetRef }> {
  readonly name = 'unsharp';
  readonly tapsPerPixel = 2;

  setup(b: PassBuilder) {
    const image = b.read(`${imageBefore(b, 'post-unsharp-x')}.color`);
    const smooth = b.read(`${latestImage(b)}.color`);
    b.create('post-unsharp', postTarget);
    return { image, smooth };
  }

  execute(frame: Frame, { image, smooth }: { image: TargetRef; smooth: TargetRef }): void {
    const program = useFullScreenProgram(frame, {
      name: 'unsharp',
      fragment: unsharpFragment,
    });
    image.target.colors[0].bind(0);
    smooth.target.colors[0].bind(1);
    program.setInt('uImage', 0);
    program.setInt('uSmooth', 1);
    program.setFloat('uAmount', frame.settings.unsharp);
    frame.fullScreen.draw();
  }
}
