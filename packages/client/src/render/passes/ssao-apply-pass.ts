import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { postTarget } from '../post/post-chain';
import { ambientLocation, sceneBuffers } from '../post/scene-buffers';
import ssaoApplyFragment from '../shaders/ssao-apply.frag.glsl?raw';

interface Resources {
  image: TargetRef;
  share: TargetRef;
  factor: TargetRef;
}

/**
 * The blurred AO buffer applied to the ambient term alone (book chapter 10, screen-space AO, on chapter
 * 6's hemisphere light): the picture less (1 − factor) × the ambient share the lit pass wrote beside the
 * colour (`scene.color2`, or `.color3` after the velocity), into `post-ssao`.
 */
export class SsaoApplyPass implements Pass<Resources> {
  readonly name = 'ssao-apply';
  readonly tapsPerPixel = 3;

  setup(b: PassBuilder, frame: FrameSetup): Resources {
    const image = b.read(`${latestImage(b)}.color`);
    const share = b.read(`scene.color${ambientLocation(sceneBuffers(frame.settings))}`);
    const factor = b.read('ssao-blur.color');
    b.create('post-ssao', postTarget);
    return { image, share, factor };
  }

  execute(frame: Frame, { image, share, factor }: Resources): void {
    const program = useFullScreenProgram(frame, {
      name: 'ssao-apply',
      fragment: ssaoApplyFragment,
    });
    image.target.colors[0].bind(0);
    program.setInt('uImage', 0);
    share.target.colors[ambientLocation(sceneBuffers(frame.settings))].bind(1);
    program.setInt('uAmbientShare', 1);
    factor.target.colors[0].bind(2);
    program.setInt('uFactor', 2);
    frame.fullScreen.draw();
  }
}
