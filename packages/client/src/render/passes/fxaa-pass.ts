import type { Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import fxaaFragment from '../shaders/fxaa.frag.glsl?raw';

interface Resources {
  screen: TargetRef;
  copy: TargetRef;
}

/**
 * FXAA as the last pass on the screen (`antialiasing=fxaa`; beyond the book, shaders/fxaa.frag.glsl): the
 * finished picture is copied into `fxaa-source` (a pass cannot read what it draws into) and drawn back
 * onto the screen antialiased. It comes after the tone-mapped scene, the wireframe, the flares and the
 * cockpit, before the speedometer (a HUD needs none).
 */
export class FxaaPass implements Pass<Resources> {
  readonly name = 'fxaa';
  /** The centre, four neighbours, four corners, and up to 2 × 12 along the edge: 9 on flat ground. */
  readonly tapsPerPixel = 9;

  setup(b: PassBuilder): Resources {
    const screen = b.write('screen.color');
    const copy = b.create('fxaa-source', { colors: ['rgba8'], filter: 'linear' });
    return { screen, copy };
  }

  execute(frame: Frame, { screen, copy }: Resources): void {
    const { state } = frame.context;
    state.blitColor(
      screen.target.framebuffer().framebuffer,
      copy.target.framebuffer().framebuffer,
      frame.width,
      frame.height,
    );
    screen.target.bind();
    const program = useFullScreenProgram(frame, {
      name: 'fxaa',
      fragment: fxaaFragment,
    });
    copy.target.colors[0].bind(0);
    program.setInt('uSource', 0);
    // postCompare=fxaa: the left half as it was, the right half antialiased.
    program.setFloat('uSplit', frame.settings.postCompare === 'fxaa' ? Math.floor(frame.width / 2) : -1);
    frame.fullScreen.draw();
  }
}
