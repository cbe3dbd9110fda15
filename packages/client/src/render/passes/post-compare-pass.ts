import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { imageBefore, postTarget } from '../post/post-chain';
import { type ComparedEffect, comparedEffects } from '../post/post-compare';
import compareFragment from '../shaders/post-compare.frag.glsl?raw';

/**
 * One effect of the post chain off (left) and on (right) in one picture (`postCompare`): the picture
 * before the effect's first step and after its last, side by side, into `post-compare`.
 */
export class PostComparePass implements Pass<{ before: TargetRef; after: TargetRef }> {
  readonly name = 'post-compare';
  readonly tapsPerPixel = 1;

  setup(b: PassBuilder, frame: FrameSetup) {
    const effect = comparedEffects[frame.settings.postCompare as ComparedEffect] as
      | (typeof comparedEffects)[ComparedEffect]
      | undefined;
    if (!effect)
      throw new Error(`render: post-compare has no effect "${frame.settings.postCompare}" to compare`);
    const before = b.read(`${imageBefore(b, effect.first)}.color`);
    const after = b.read(`${effect.last}.color`);
    b.create('post-compare', postTarget);
    return { before, after };
  }

  execute(frame: Frame, { before, after }: { before: TargetRef; after: TargetRef }): void {
    const program = useFullScreenProgram(frame, {
      name: 'post-compare',
      fragment: compareFragment,
    });
    before.target.colors[0].bind(0);
    after.target.colors[0].bind(1);
    program.setInt('uBefore', 0);
    program.setInt('uAfter', 1);
    program.setFloat('uSplit', Math.floor(frame.width / 2));
    frame.fullScreen.draw();
  }
}
