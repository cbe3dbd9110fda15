import { mat4 } from 'gl-matrix';
import { Framebuffer } from '../../gl/framebuffer';
import type { Texture } from '../../gl/texture';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import { canvasTarget, type TargetRef, type ViewRef } from '../frame-graph';
import { attachmentNames, type RenderTarget, type TargetDescription } from '../frame-resources';
import { FullScreenTriangle } from '../full-screen-triangle';
import fillFragment from '../shaders/fill.frag.glsl?raw';
import inspectFragment from '../shaders/inspect.frag.glsl?raw';

/** How an attachment's texels are shown (see `shaders/inspect.frag.glsl`). */
export type InspectKind = 'color' | 'depth' | 'mask' | 'channel' | 'cube';

/** The short names the settings, the I key and the URL use, and the attachment each shows. */
export const inspectorShortcuts = {
  depth: 'screen.depth',
  stencil: 'screen.stencil',
  color: 'screen.color',
} as const;

/** What each kind of picture means, for the caption. */
const meanings: Record<InspectKind, string> = {
  color: 'the colours as drawn',
  depth: 'distance from the camera, linearised: near white, far black, nothing drawn black',
  mask: 'white where the stencil is set, black where it is 0',
  channel: 'one channel in grey, 0 black to 1 white',
  cube: 'the six faces unfolded as a cross',
};

export interface InspectorPassOptions {
  /** Width of the picture-in-picture as a fraction of the canvas's. */
  size?: number;
  /** Gap to the canvas's bottom-right corner, pixels. */
  margin?: number;
  /** The attachment shown at start (a short name or `<target>.<attachment>`), or null for none. */
  selected?: string | null;
  /** Told the caption whenever it changes (the page shows it over the picture). */
  onCaption?: ((caption: string | null) => void) | null;
}

interface InspectorResources {
  /** The attachment shown, its target, and how. */
  shown: { attachment: string; ref: TargetRef; kind: InspectKind } | null;
  mask: TargetRef | null;
  camera: ViewRef | null;
}

/**
 * The inspector (ARCHITECTURE.md, "The renderer"): shows one attachment of the frame's real targets as
 * a picture-in-picture in the bottom-right corner of the canvas, after the screen is presented, so a
 * learner sees the buffers the frame is made of — the depth buffer of chapter 5 ("Turning Vertices into
 * Pixels"), the cockpit's stencil
 * mask (client 5.0), later shadow maps (§8.2), the G-buffer, ping-pong buffers. Nothing is drawn again: depth
 * and colour are sampled from the targets the passes drew; the stencil, which GL cannot sample, is
 * turned into a mask by a full-screen draw tested against the screen's own stencil. Its draws are
 * counted apart from the frame's (it is a tool).
 */
export class InspectorPass implements Pass<InspectorResources> {
  readonly name = 'inspector';
  readonly tool = true;
  private readonly size: number;
  private readonly margin: number;
  private selectedName: string | null;
  private maskFramebuffer: { fb: Framebuffer; color: Texture; depth: Texture } | null = null;
  private readonly inverseProjection = mat4.create();
  private captionText: string | null = null;
  private readonly onCaption: ((caption: string | null) => void) | null;
  /** Every attachment of the last frame's targets but the inspector's own (what the I key cycles through). */
  private available: string[] = [];

  constructor({ size = 1 / 3, margin = 8, selected = null, onCaption = null }: InspectorPassOptions = {}) {
    if (!(size > 0 && size <= 1)) throw new Error(`render: inspector: size ${size} is not in (0, 1]`);
    this.size = size;
    this.margin = margin;
    this.onCaption = onCaption;
    this.selectedName = null;
    this.select(selected);
  }

  /** The attachment shown (as selected: a short name or a full one), or null. */
  get selected(): string | null {
    return this.selectedName;
  }

  /**
   * What the picture shows, its format and what the colours mean — or why it is empty (a buffer no pass
   * of this frame writes, such as the stencil in chapters 2–4). Null while nothing is selected.
   */
  get caption(): string | null {
    return this.captionText;
  }

  /** The screen's depth-stencil buffer always has a stencil (the cockpit mask of client 5.0 uses it). */
  get hasStencil(): boolean {
    return true;
  }

  /** Shows an attachment (null hides the picture); a malformed name is an error. */
  select(name: string | null): void {
    if (
      name !== null &&
      !(name in inspectorShortcuts) &&
      !/^[\w-]+(\.[\w-]+)*\.(color\d*|depth|stencil)$/.test(name)
    )
      throw new Error(
        `render: inspector: "${name}" is neither ${Object.keys(inspectorShortcuts).join(', ')} nor <target>.<color|depth|stencil>`,
      );
    this.selectedName = name;
  }

  /**
   * The next buffer (the I key): the screen's depth, stencil and colour by their short names, then every
   * other attachment of the frame's targets (shadow maps, G-buffer, ping-pong buffers), then none.
   */
  cycle(): string | null {
    const screen = Object.values(inspectorShortcuts) as string[];
    const names = [
      ...Object.keys(inspectorShortcuts),
      ...this.available.filter((name) => !screen.includes(name)),
    ];
    const index = this.selectedName === null ? -1 : names.indexOf(this.selectedName);
    this.selectedName = index + 1 < names.length ? names[index + 1] : null;
    return this.selectedName;
  }

  setup(b: PassBuilder, frame: FrameSetup): InspectorResources {
    return this.declare(b, frame);
  }

  private setCaption(text: string | null): void {
    if (text === this.captionText) return;
    this.captionText = text;
    this.onCaption?.(text);
  }

  private declare(b: PassBuilder, frame: FrameSetup): InspectorResources {
    const none = { shown: null, mask: null, camera: null };
    this.available = [];
    for (const [name, description] of b.targets())
      if (!name.startsWith('inspector.'))
        for (const attachment of attachmentNames(name, description))
          if (b.written(attachment)) this.available.push(attachment);
    if (this.selectedName === null) {
      this.setCaption(null);
      return none;
    }
    const attachment =
      inspectorShortcuts[this.selectedName as keyof typeof inspectorShortcuts] ?? this.selectedName;
    const targetName = attachment.slice(0, attachment.lastIndexOf('.'));
    const description = b.targets().get(targetName);
    if (!description) {
      this.setCaption(`${attachment}: no target "${targetName}" in this frame`);
      return none;
    }
    if (!b.written(attachment)) {
      this.setCaption(
        `${attachment}: empty by design — no pass of this frame writes it${
          attachment === 'screen.stencil'
            ? ' (the cockpit mask of chapter 5 does, in the driver’s view)'
            : attachment === 'screen.depth'
              ? ' (the first triangle of chapter 2 has no depth)'
              : ''
        }`,
      );
      return none;
    }
    const kind = inspectKind(attachment.slice(targetName.length + 1), description);
    const ref = b.read(attachment);
    const mask = kind === 'mask' ? b.create('inspector.mask', { colors: ['rgba8'], filter: 'linear' }) : null;
    b.write(canvasTarget);
    const camera = kind === 'depth' && frame.viewNames.includes('camera') ? b.view('camera') : null;
    return { shown: { attachment, ref, kind }, mask, camera };
  }

  execute(frame: Frame, { shown, mask, camera }: InspectorResources): void {
    if (!shown) return;
    const { state } = frame.context;
    const target = shown.ref.target;
    const attachmentKind = shown.attachment.slice(target.name.length + 1);
    const format =
      attachmentKind === 'stencil' || attachmentKind === 'depth'
        ? target.formats[target.formats.length - 1]
        : target.formats[Number(attachmentKind.slice(5)) || 0];
    this.setCaption(
      `${shown.attachment} (${format}, ${target.width}×${target.height}): ${meanings[shown.kind]}`,
    );
    let texture: Texture | null =
      attachmentKind === 'depth' || attachmentKind === 'stencil'
        ? target.depth
        : (target.colors[Number(attachmentKind.slice(5)) || 0] ?? null);
    if (!texture) {
      this.setCaption(`${shown.attachment}: multisampled, cannot be shown before it is resolved`);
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

/**
 * How to show an attachment (`color1`, `depth`, `stencil` of a target so described): the stencil as a
 * mask, depth linearised, a cube map unfolded, a colour of fewer than four channels (r32f, rg16f…) as
 * its first channel in grey, anything else as colour.
 */
function inspectKind(attachment: string, description: TargetDescription): InspectKind {
  if (attachment === 'stencil') return 'mask';
  if (attachment === 'depth') return 'depth';
  if ((description.kind ?? '2d') === 'cube') return 'cube';
  const format = description.colors?.[Number(attachment.slice('color'.length)) || 0] ?? 'rgba8';
  return format.startsWith('rgba') ? 'color' : 'channel';
}

/** Distance from the eye of the point at normalised depth z on the view axis, through the inverse
 * projection. */
function eyeDistance(inverseProjection: mat4, z: number): number {
  const m = inverseProjection;
  const w = m[11] * z + m[15];
  return -(m[10] * z + m[14]) / w;
}
