import { mat4 } from 'gl-matrix';
import { Framebuffer } from '../../gl/framebuffer';
import type { Texture } from '../../gl/texture';
import type { Frame } from '../frame';
import type { RenderTarget } from '../frame-resources';
import { FullScreenTriangle } from '../full-screen-triangle';
import fillFragment from '../shaders/fill.frag.glsl?raw';
import inspectFragment from '../shaders/inspect.frag.glsl?raw';
import type { InspectKind, InspectorResources } from './inspector-pass';

/** What each kind of picture means, for the caption. */
const meanings: Record<InspectKind, string> = {
  color: 'the colours as drawn',
  depth: 'distance from the camera, linearised: near white, far black, nothing drawn black',
  mask: 'white where the stencil is set, black where it is 0',
  channel: 'one channel in grey, 0 black to 1 white',
  cube: 'the six faces unfolded as a cross',
};

/**
 * The inspector's drawing (inspector-pass.ts chooses what to show): the attachment sampled into the
 * picture-in-picture, the depth linearised, the stencil turned into a mask. A chunk of its own, fetched
 * the first time a learner shows a buffer.
 */
export class InspectorPicture {
  private maskFramebuffer: { fb: Framebuffer; color: Texture; depth: Texture } | null = null;
  private readonly inverseProjection = mat4.create();

  constructor(
    private readonly size: number,
    private readonly margin: number,
  ) {}

  /** Draws the picture of `shown` (its caption told through `setCaption`). */
  draw(frame: Frame, { shown, mask, camera }: InspectorResources, setCaption: (text: string) => void): void {
    if (!shown) return;
    const { state } = frame.context;
    const target = shown.ref.target;
    const attachmentKind = shown.attachment.slice(target.name.length + 1);
    const format =
      attachmentKind === 'stencil' || attachmentKind === 'depth'
        ? target.formats[target.formats.length - 1]
        : target.formats[Number(attachmentKind.slice(5)) || 0];
    setCaption(`${shown.attachment} (${format}, ${target.width}×${target.height}): ${meanings[shown.kind]}`);
    let texture: Texture | null =
      attachmentKind === 'depth' || attachmentKind === 'stencil'
        ? target.depth
        : (target.colors[Number(attachmentKind.slice(5)) || 0] ?? null);
    if (!texture) {
      setCaption(`${shown.attachment}: multisampled, cannot be shown before it is resolved`);
      return;
    }
    if (shown.kind === 'mask' && mask) texture = this.drawMask(frame, target, mask.target);

    // THE PICTURE-IN-PICTURE in the bottom-right corner, the canvas's aspect.
    const width = Math.max(1, Math.round(frame.width * this.size));
    const height = Math.max(1, Math.round(frame.height * this.size));
    state.bindFramebuffer(null);
    state.setViewport({ x: frame.width - width - this.margin, y: this.margin, width, height });
    state.applyPipeline({ depthTest: false, depthWrite: false });
    const defines = {
      DEPTH: shown.kind === 'depth',
      MASK: shown.kind === 'mask',
      CHANNEL: shown.kind === 'channel',
      CUBE: shown.kind === 'cube',
    };
    const program = frame.programs.get({
      name: 'inspect',
      vertex: FullScreenTriangle.vertexShader,
      fragment: inspectFragment,
      defines,
    });
    program.use();
    texture.bind(0);
    program.setInt(shown.kind === 'cube' ? 'uCube' : 'uTexture', 0);
    if (shown.kind === 'channel') program.setInt('uChannel', 0);
    if (shown.kind === 'depth') {
      const projection = camera?.view.camera.projection ?? mat4.create();
      if (!mat4.invert(this.inverseProjection, projection))
        throw new Error("render: inspector: the depth's projection is not invertible");
      program.setMat4('uInverseProjection', this.inverseProjection as Float32Array);
      program.setFloat('uNear', eyeDistance(this.inverseProjection, -1));
      program.setFloat('uFar', eyeDistance(this.inverseProjection, 1));
    }
    frame.fullScreen.draw();
    state.setViewport({ x: 0, y: 0, width: frame.width, height: frame.height });
  }

  /**
   * The stencil as a picture: the mask target is cleared to black and painted white where the screen's
   * stencil is not 0, drawing with the screen's own depth-stencil attached (GL cannot sample a stencil).
   */
  private drawMask(frame: Frame, screen: RenderTarget, mask: RenderTarget): Texture {
    const { state } = frame.context;
    const color = mask.colors[0];
    const depth = screen.depth!;
    if (
      !this.maskFramebuffer ||
      this.maskFramebuffer.color !== color ||
      this.maskFramebuffer.depth !== depth
    ) {
      this.maskFramebuffer?.fb.dispose();
      const fb = new Framebuffer(frame.context, {
        attachments: { colors: [{ texture: color }], depth: { texture: depth } },
      });
      this.maskFramebuffer = { fb, color, depth };
    }
    this.maskFramebuffer.fb.bind();
    const program = frame.programs.get({
      name: 'inspect-fill',
      vertex: FullScreenTriangle.vertexShader,
      fragment: fillFragment,
    });
    program.use();
    state.applyPipeline({ depthTest: false, depthWrite: false });
    program.setVec4('uColor', [0, 0, 0, 1]);
    frame.fullScreen.draw();
    state.applyPipeline({ depthTest: false, depthWrite: false, stencil: { mode: 'notEqual', ref: 0 } });
    program.setVec4('uColor', [1, 1, 1, 1]);
    frame.fullScreen.draw();
    return color;
  }
}

/** Distance from the eye of the point at normalised depth z on the view axis, through the inverse
 * projection. */
function eyeDistance(inverseProjection: mat4, z: number): number {
  const m = inverseProjection;
  const w = m[11] * z + m[15];
  return -(m[10] * z + m[14]) / w;
}
