import type { GLContext, Restorable } from './context';
import { formatInfo } from './formats';
import { Renderbuffer } from './renderbuffer';
import { Texture, type TextureFilter } from './texture';

/**
 * One image a framebuffer draws into: a level of a 2D texture, one face of a cube map (the six views
 * of a dynamic environment map, §7.7.4.1, the cube map computed on the fly) or one layer of an array texture
 * (cascaded shadow maps, beyond §8.4.2), or a renderbuffer.
 */
export interface Attachment {
  texture?: Texture;
  renderbuffer?: Renderbuffer;
  /** Mip level of the texture (0 by default). */
  level?: number;
  /** Cube face index 0–5 (+x −x +y −y +z −z) of a cube texture, or layer of an array texture. */
  layer?: number;
}

export interface FramebufferOptions {
  width?: number;
  height?: number;
  /**
   * The images to draw into, owned by the caller (a render target of the frame): colour attachments in
   * order (`layout(location = i) out` of the fragment shader writes the i-th: multiple render targets)
   * and one depth or depth-stencil image. When given, the convenience options below are ignored.
   */
  attachments?: { colors: readonly Attachment[]; depth?: Attachment | null };
  /** One rgba8 colour texture (most passes) or none (a depth-only target such as a shadow map). */
  color?: boolean;
  /** A depth24 texture (default, when no `depthStencil`), so later passes can sample the depth. */
  depth?: boolean;
  /**
   * 'renderbuffer': a depth24-stencil8 renderbuffer instead of the depth texture, for passes that need a
   * stencil (the cockpit mask of book client 5.0) and never sample the depth.
   */
  depthStencil?: 'renderbuffer';
  filter?: TextureFilter;
}

/**
 * An off-screen render target: colour attachments (several for MRT) and a depth or depth-stencil
 * attachment, reattached after context loss. Made either from attachments the caller owns (the frame's
 * targets) or, for small fixed uses, with its own rgba8 colour and depth images.
 */
export class Framebuffer implements Restorable {
  readonly colors: readonly Attachment[];
  readonly depthAttachment: Attachment | null;
  private readonly owned: (Texture | Renderbuffer)[] = [];
  private readonly context: GLContext;
  private handle!: WebGLFramebuffer;

  constructor(context: GLContext, options: FramebufferOptions) {
    this.context = context;
    if (options.attachments) {
      this.colors = [...options.attachments.colors];
      this.depthAttachment = options.attachments.depth ?? null;
    } else {
      const { width, height, color = true, depth, depthStencil, filter = 'linear' } = options;
      if (width === undefined || height === undefined)
        throw new Error('gl: a framebuffer without attachments needs a width and a height');
      if (depthStencil !== undefined && depthStencil !== 'renderbuffer')
        throw new Error(`gl: framebuffer depthStencil must be 'renderbuffer', got "${String(depthStencil)}"`);
      if (depthStencil && depth)
        throw new Error("gl: a framebuffer takes a depth texture or depthStencil: 'renderbuffer', not both");
      const depthTexture = depth ?? !depthStencil;
      const own = <T extends Texture | Renderbuffer>(image: T): T => {
        this.owned.push(image);
        return image;
      };
      this.colors = color
        ? [{ texture: own(new Texture(context, { width, height, format: 'rgba8', filter })) }]
        : [];
      this.depthAttachment = depthTexture
        ? { texture: own(new Texture(context, { width, height, format: 'depth24' })) }
        : depthStencil
          ? { renderbuffer: own(new Renderbuffer(context, { width, height, format: 'depth24-stencil8' })) }
          : null;
    }
    if (this.colors.length === 0 && !this.depthAttachment)
      throw new Error('gl: a framebuffer needs a colour or a depth attachment');
    const max = context.gl.getParameter(context.gl.MAX_DRAW_BUFFERS) as number;
    if (this.colors.length > max)
      throw new Error(
        `gl: a framebuffer takes at most ${max} colour attachments here, got ${this.colors.length}`,
      );
    for (const a of [...this.colors, ...(this.depthAttachment ? [this.depthAttachment] : [])])
      if (!a.texture === !a.renderbuffer) throw new Error('gl: an attachment is a texture or a renderbuffer');
    this.restore();
    // Tracked after its attachments, so on restore they exist again before we attach them.
    context.track(this);
  }

  get framebuffer(): WebGLFramebuffer {
    return this.handle;
  }

  /** The first colour attachment's texture (or null). */
  get color(): Texture | null {
    return this.colors[0]?.texture ?? null;
  }

  /** The depth attachment's texture (or null when none or a renderbuffer). */
  get depth(): Texture | null {
    return this.depthAttachment?.texture ?? null;
  }

  get depthStencil(): Renderbuffer | null {
    return this.depthAttachment?.renderbuffer ?? null;
  }

  get width(): number {
    const a = this.colors[0] ?? this.depthAttachment!;
    return Math.max(1, (a.texture ?? a.renderbuffer)!.width >> (a.level ?? 0));
  }

  get height(): number {
    const a = this.colors[0] ?? this.depthAttachment!;
    return Math.max(1, (a.texture ?? a.renderbuffer)!.height >> (a.level ?? 0));
  }

  restore(): void {
    this.handle = this.context.gl.createFramebuffer();
    this.attach();
  }

  /** Resizes the attachments it owns, then reattaches (call after resizing attachments it does not own). */
  resize(width: number, height: number): void {
    for (const image of this.owned)
      if (image.width !== width || image.height !== height) image.resize(width, height);
    this.attach();
  }

  /** Binds it for drawing (through the state cache) and sets the viewport to its size. */
  bind(): void {
    this.context.state.bindFramebuffer(this.handle);
    this.context.state.setViewport({ x: 0, y: 0, width: this.width, height: this.height });
  }

  dispose(): void {
    for (const image of this.owned) image.dispose();
    this.context.gl.deleteFramebuffer(this.handle);
    this.context.untrack(this);
  }

  /** Attaches every image again (after a resize reallocated them, or on a new context). */
  attach(): void {
    const gl = this.context.gl;
    this.context.state.bindFramebuffer(this.handle);
    this.colors.forEach((a, i) => {
      attachOne(gl, gl.COLOR_ATTACHMENT0 + i, a);
    });
    if (this.colors.length === 0) {
      gl.drawBuffers([gl.NONE]);
      gl.readBuffer(gl.NONE);
    } else gl.drawBuffers(this.colors.map((_, i) => gl.COLOR_ATTACHMENT0 + i));
    if (this.depthAttachment) {
      const image = this.depthAttachment.texture ?? this.depthAttachment.renderbuffer!;
      const stencil = image.format === 'depth24-stencil8';
      attachOne(gl, stencil ? gl.DEPTH_STENCIL_ATTACHMENT : gl.DEPTH_ATTACHMENT, this.depthAttachment);
    }
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    this.context.state.bindFramebuffer(null);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost())
      throw new Error(
        `gl: framebuffer ${this.width}×${this.height} (${this.describe()}) is incomplete (status 0x${status.toString(16)})`,
      );
  }

  private describe(): string {
    const name = (a: Attachment) =>
      a.texture ? `${a.texture.kind} ${a.texture.format}` : `renderbuffer ${a.renderbuffer!.format}`;
    return [...this.colors.map(name), ...(this.depthAttachment ? [name(this.depthAttachment)] : [])].join(
      ', ',
    );
  }
}

function attachOne(gl: WebGL2RenderingContext, point: number, a: Attachment): void {
  const level = a.level ?? 0;
  if (a.renderbuffer) {
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER, a.renderbuffer.renderbuffer);
    return;
  }
  const texture = a.texture!;
  if (level >= texture.levels)
    throw new Error(`gl: attachment level ${level} but the texture has ${texture.levels} levels`);
  const layer = a.layer ?? 0;
  if (texture.kind === 'cube') {
    if (!(Number.isInteger(layer) && layer >= 0 && layer < 6))
      throw new Error(`gl: cube face ${layer} is not in 0–5`);
    gl.framebufferTexture2D(
      gl.FRAMEBUFFER,
      point,
      gl.TEXTURE_CUBE_MAP_POSITIVE_X + layer,
      texture.texture,
      level,
    );
  } else if (texture.kind === 'array') {
    if (!(Number.isInteger(layer) && layer >= 0 && layer < texture.layers))
      throw new Error(`gl: array layer ${layer} is not in 0–${texture.layers - 1}`);
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, point, texture.texture, level, layer);
  } else gl.framebufferTexture2D(gl.FRAMEBUFFER, point, gl.TEXTURE_2D, texture.texture, level);
}

/** Whether a texture format can be a depth attachment. */
export function isDepthFormat(format: Texture['format']): boolean {
  return formatInfo(format).depth;
}
