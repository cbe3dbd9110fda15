import type { GLContext } from '../../gl/context';
import { blendModes } from '../../gl/gl-state';
import { Texture } from '../../gl/texture';
import type { Frame, Pass, PassBuilder } from '../frame';
import {
  dialMaxKmh,
  digitUvRect,
  needleAngleDegrees,
  type ScreenRect,
  speedDigits,
  speedometerLayout,
} from '../impostors/speedometer-gauge';
import { dialPicture, digitStripPicture, needlePicture, type Picture } from '../impostors/sprite-pictures';
import spriteFragment from '../shaders/screen-sprite.frag.glsl?raw';
import spriteVertex from '../shaders/screen-sprite.vert.glsl?raw';

/** The dial's ticks: every 20 km/h over its range. */
function tickAngles(): number[] {
  const angles: number[] = [];
  for (let kmh = 0; kmh <= dialMaxKmh; kmh += 20) angles.push(needleAngleDegrees(kmh));
  return angles;
}

function pictureTexture(context: GLContext, picture: Picture): Texture {
  return new Texture(context, {
    width: picture.width,
    height: picture.height,
    data: picture.texels,
    filter: 'linear',
  });
}

/** One draw's sprites, packed for the uniform arrays of `screen-sprite.vert.glsl`. */
function spriteUniforms(sprites: { rect: ScreenRect; uv: readonly number[]; angle: number }[]) {
  const rects = new Float32Array(sprites.length * 4);
  const uvs = new Float32Array(sprites.length * 4);
  const angles = new Float32Array(sprites.length);
  sprites.forEach(({ rect, uv, angle }, i) => {
    rects.set([rect.centre[0], rect.centre[1], rect.halfSize[0], rect.halfSize[1]], i * 4);
    uvs.set(uv, i * 4);
    angles[i] = angle;
  });
  return { rects, uvs, angles };
}

/**
 * Book client 9.0 (chapter 9, 9.2 Billboarding, fixed-screen gadgets): the speedometer drawn over the
 * finished frame as screen-aligned billboards, the depth test off — the dial, then the needle turned by
 * the car's speed about the dial's centre, and/or the digits, three billboards sharing the digit strip,
 * each choosing its digit by its texture rectangle. In the driver's view it sits on the dashboard, drawn
 * after the cockpit.
 */
export class SpeedometerPass implements Pass<null> {
  readonly name = 'speedometer';
  private readonly dial: Texture;
  private readonly needle: Texture;
  private readonly digits: Texture;

  constructor(context: GLContext) {
    this.dial = pictureTexture(context, dialPicture(tickAngles()));
    this.needle = pictureTexture(context, needlePicture());
    this.digits = pictureTexture(context, digitStripPicture());
  }

  setup(b: PassBuilder): null {
    b.write('screen.color');
    return null;
  }

  execute(frame: Frame): void {
    const { state } = frame.context;
    const mode = frame.settings.speedometer;
    if (mode === 'off' || !frame.player) return;
    const speed = frame.player.speedKmh;
    const layout = speedometerLayout(frame.width, frame.height, frame.player.cameraName === 'driver');
    state.applyPipeline({
      depthTest: false,
      depthWrite: false,
      cullFace: 'none',
      blend: blendModes.premultiplied,
      stencil: null,
    });
    const program = frame.programs.get({
      name: 'screen-sprite',
      vertex: spriteVertex,
      fragment: spriteFragment,
    });
    program.use();
    program.setVec2('uViewport', [frame.width, frame.height]);
    program.setInt('uPicture', 0);
    const whole = [0, 0, 1, 1];
    const draw = (
      texture: Texture,
      sprites: { rect: ScreenRect; uv: readonly number[]; angle: number }[],
    ) => {
      if (sprites.length === 0) return;
      const { rects, uvs, angles } = spriteUniforms(sprites);
      program.setFloatArray('uRect', rects, 4);
      program.setFloatArray('uUvRect', uvs, 4);
      program.setFloatArray('uAngle', angles);
      texture.bind(0);
      state.bindVertexArray(null);
      state.drawArrays(state.gl.TRIANGLES, 6 * sprites.length);
    };
    if (mode === 'analog' || mode === 'both') {
      draw(this.dial, [{ rect: layout.dial, uv: whole, angle: 0 }]);
      draw(this.needle, [
        { rect: layout.needle, uv: whole, angle: (needleAngleDegrees(speed) * Math.PI) / 180 },
      ]);
    }
    if (mode === 'digital' || mode === 'both') {
      const sprites = speedDigits(speed).flatMap((digit, i) =>
        digit === null ? [] : [{ rect: layout.digits[i], uv: digitUvRect(digit), angle: 0 }],
      );
      draw(this.digits, sprites);
    }
  }
}
