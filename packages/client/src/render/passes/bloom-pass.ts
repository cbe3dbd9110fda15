import type { Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { FullScreenTriangle } from '../full-screen-triangle';
import { postTarget } from '../post/post-chain';
import bloomFragment from '../shaders/bloom.frag.glsl?raw';

/** Levels of the glow's chain: ½, ¼, ⅛ and 1/16 of the canvas. */
export const bloomLevels = 4;

const level = (i: number): TargetDescription => ({
  size: { canvasFraction: 1 / 2 ** (i + 1) },
  colors: ['rgba16f'],
  filter: 'linear',
});

interface Resources {
  source: TargetRef;
  output: TargetRef;
  down: TargetRef[];
  up: TargetRef[];
}

/**
 * Bloom, the glow of what is brighter than white (beyond the book, from the half-float scene before tone
 * mapping; shaders/bloom.frag.glsl): the light above `bloomThreshold` at half size, halved down a chain
 * of `bloomLevels` targets, added back up it with a tent filter, then `bloomIntensity` of it added to
 * the picture into `post-bloom`. It binds each of its targets itself as it draws into it.
 */
export class BloomPass implements Pass<Resources> {
  readonly name = 'bloom';
  /** 4 taps to go down a level, 10 to come up (9 + itself), per pixel of each level, and 10 to combine:
   * about 4·(1/4 + 1/16 …) + 10·(1/4 …) + 10 per screen pixel, rounded up. */
  readonly tapsPerPixel = 16;

  setup(b: PassBuilder): Resources {
    const source = b.read(`${latestImage(b)}.color`);
    const down: TargetRef[] = [];
    const up: TargetRef[] = [];
    for (let i = 0; i < bloomLevels; i++) down.push(b.create(`bloom-down-${i}`, level(i)));
    for (let i = 0; i < bloomLevels - 1; i++) up.push(b.create(`bloom-up-${i}`, level(i)));
    const output = b.create('post-bloom', postTarget);
    return { source, output, down, up };
  }

  execute(frame: Frame, { source, output, down, up }: Resources): void {
    const { settings } = frame;
    frame.context.state.applyPipeline({
      depthTest: false,
      depthWrite: false,
      cullFace: 'none',
      stencil: null,
    });
    const program = (step: number) => {
      const p = frame.programs.get({
        name: 'bloom',
        vertex: FullScreenTriangle.vertexShader,
        fragment: bloomFragment,
        defines: { STEP: step },
      });
      p.use();
      return p;
    };
    const exposure = settings.exposure * (frame.lights?.exposure ?? 1);
    // Bright light at half size.
    let p = program(0);
    down[0].target.bind();
    source.target.colors[0].bind(0);
    p.setInt('uSource', 0);
    p.setFloat('uThreshold', settings.bloomThreshold);
    p.setFloat('uExposure', exposure);
    frame.fullScreen.draw();
    // Down the chain.
    p = program(1);
    for (let i = 1; i < bloomLevels; i++) {
      down[i].target.bind();
      down[i - 1].target.colors[0].bind(0);
      p.setInt('uSource', 0);
      frame.fullScreen.draw();
    }
    // Back up: each level plus the smaller one's glow enlarged.
    p = program(2);
    for (let i = bloomLevels - 2; i >= 0; i--) {
      up[i].target.bind();
      down[i].target.colors[0].bind(0);
      (i === bloomLevels - 2 ? down[i + 1] : up[i + 1]).target.colors[0].bind(1);
      p.setInt('uSource', 0);
      p.setInt('uSmaller', 1);
      frame.fullScreen.draw();
    }
    // The picture plus the glow.
    p = program(3);
    output.target.bind();
    source.target.colors[0].bind(0);
    up[0].target.colors[0].bind(1);
    p.setInt('uSource', 0);
    p.setInt('uSmaller', 1);
    p.setFloat('uIntensity', settings.bloomIntensity);
    frame.fullScreen.draw();
  }
}
