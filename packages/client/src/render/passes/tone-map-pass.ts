import type { Texture } from '../../gl/texture';
import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { toneMappingDefine } from '../lighting/brdf-models';
import toneMapFragment from '../shaders/tone-map.frag.glsl?raw';

/**
 * The lit scene's linear radiance to the screen (not in the book, whose clients light in display
 * space): exposure, the `toneMapping` curve and the sRGB encoding, one full-screen triangle; then the
 * scene's depth is copied to the screen's so the passes after it (the wireframe) test against it.
 */
export class ToneMapPass implements Pass<{ scene: TargetRef; depth: TargetRef; screen: TargetRef }> {
  readonly name = 'tone-map';

  setup(b: PassBuilder) {
    // The lit scene, or the last post-processing step's picture (chapter 10; render/post/post-chain.ts).
    const scene = b.read(`${latestImage(b)}.color`);
    const depth = b.read('scene.depth');
    const screen = b.write('screen.color');
    b.write('screen.depth');
    return { scene, depth, screen };
  }

  execute(
    frame: Frame,
    { scene, depth, screen }: { scene: TargetRef; depth: TargetRef; screen: TargetRef },
  ): void {
    const { state } = frame.context;
    drawToneMapped(frame, scene.target.colors[0]);
    state.blitDepth(
      depth.target.framebuffer().framebuffer,
      screen.target.framebuffer().framebuffer,
      frame.width,
      frame.height,
    );
  }
}

/**
 * A linear picture tone mapped (the settings' exposure times the hour's, their curve, sRGB) into the bound
 * target with one full-screen triangle: the screen's, and the rear mirror's picture (render/mirror/).
 */
export function drawToneMapped(frame: Frame, source: Texture): void {
  const { settings } = frame;
  const program = useFullScreenProgram(frame, {
    name: 'tone-map',
    fragment: toneMapFragment,
    defines: {
      TONE_MAPPING: toneMappingDefine[settings.toneMapping],
      DISPLAY_SPACE: settings.displaySpace,
    },
  });
  source.bind(0);
  program.setInt('uScene', 0);
  // The setting's exposure times the hour's automatic one (night opens the camera up).
  program.setFloat('uExposure', settings.exposure * (frame.lights?.exposure ?? 1));
  frame.fullScreen.draw();
}
