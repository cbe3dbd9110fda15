import type { GLContext, Restorable } from './context';
import { formatInfo, glEnum, type TextureFormat } from './formats';

export type { TextureFormat } from './formats';
export type TextureFilter = 'nearest' | 'linear';
/** A plain 2D texture, a cube map (six square faces) or a 2D array (layers of one size). */
export type TextureKind = '2d' | 'cube' | 'array';

export interface TextureOptions {
  width: number;
  height: number;
  format?: TextureFormat;
  filter?: TextureFilter;
  kind?: TextureKind;
  /** Layers of an array texture (1 otherwise). */
  layers?: number;
  /** Mip levels allocated (1: the base level only); a pass renders into each level itself. */
  levels?: number;
  /** Initial texels (2D rgba8 only): width · height · 4 bytes, rows bottom to top as GL reads them. */
  data?: Uint8Array | null;
}

/**
 * A texture that can be re-created (and refilled from its CPU texels, if it has them) after context
 * loss: 2D, cube or array, in any of the formats of `formats.ts`, with mip levels. Render targets
 * (render/frame-resources.ts) are made of these.
 */
export class Texture implements Restorable {
  readonly format: TextureFormat;
  readonly filter: TextureFilter;
  readonly kind: TextureKind;
  readonly layers: number;
  readonly levels: number;
  private readonly context: GLContext;
  private texels: Uint8Array | null;
  private size: { width: number; height: number };
  private handle!: WebGLTexture;

  constructor(
    context: GLContext,
    {
      width,
      height,
      format = 'rgba8',
      filter = 'linear',
      kind = '2d',
      layers = 1,
      levels = 1,
      data = null,
    }: TextureOptions,
  ) {
    const info = formatInfo(format);
    checkSize(width, height);
    if (kind !== '2d' && kind !== 'cube' && kind !== 'array')
      throw new Error(`gl: texture kind must be 2d, cube or array, got "${String(kind)}"`);
    if (kind === 'cube' && width !== height)
      throw new Error(`gl: a cube texture's faces are square, got ${width}×${height}`);
    if (!Number.isInteger(layers) || layers < 1 || (kind !== 'array' && layers !== 1))
      throw new Error(`gl: texture layers must be 1 (or an integer ≥ 1 for an array), got ${layers}`);
    const maxLevels = Math.floor(Math.log2(Math.max(width, height))) + 1;
    if (!Number.isInteger(levels) || levels < 1 || levels > maxLevels)
      throw new Error(
        `gl: texture levels must be an integer in [1, ${maxLevels}] for ${width}×${height}, got ${levels}`,
      );
    if (data && (format !== 'rgba8' || kind !== '2d'))
      throw new Error(`gl: only a 2D rgba8 texture takes initial texels (this one is ${kind} ${format})`);
    if (data && data.length !== width * height * 4)
      throw new Error(
        `gl: texture data has ${data.length} bytes, expected ${width * height * 4} (${width}×${height} rgba8)`,
      );
    this.context = context;
    this.format = format;
    // Depth and 32-bit float texels cannot be filtered: they are always read nearest.
    this.filter = info.filterable ? filter : 'nearest';
    this.kind = kind;
    this.layers = layers;
    this.levels = levels;
    this.texels = data;
    this.size = { width, height };
    this.restore();
    context.track(this);
  }

  get texture(): WebGLTexture {
    return this.handle;
  }

  get width(): number {
    return this.size.width;
  }

  get height(): number {
    return this.size.height;
  }

  /** TEXTURE_2D, TEXTURE_CUBE_MAP or TEXTURE_2D_ARRAY. */
  get target(): number {
    const gl = this.context.gl;
    return this.kind === 'cube'
      ? gl.TEXTURE_CUBE_MAP
      : this.kind === 'array'
        ? gl.TEXTURE_2D_ARRAY
        : gl.TEXTURE_2D;
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createTexture();
    this.allocate();
  }

  /** Changes the size; the contents become undefined (render targets are redrawn every frame). */
  resize(width: number, height: number): void {
    checkSize(width, height);
    if (this.kind === 'cube' && width !== height)
      throw new Error(`gl: a cube texture's faces are square, got ${width}×${height}`);
    this.size = { width, height };
    this.texels = null;
    this.allocate();
  }

  /** Binds it to a texture unit (through the state cache). */
  bind(unit: number): void {
    this.context.state.bindTexture(unit, this.target, this.handle);
  }

  dispose(): void {
    this.context.gl.deleteTexture(this.handle);
    this.context.untrack(this);
  }

  private allocate(): void {
    const gl = this.context.gl;
    const target = this.target;
    const info = formatInfo(this.format);
    this.bind(0);
    const linear = this.filter === 'linear';
    const minFilter =
      this.levels > 1
        ? linear
          ? gl.LINEAR_MIPMAP_LINEAR
          : gl.NEAREST_MIPMAP_NEAREST
        : linear
          ? gl.LINEAR
          : gl.NEAREST;
    gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, minFilter);
    gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, linear ? gl.LINEAR : gl.NEAREST);
    gl.texParameteri(target, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(target, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    // Only a texture with levels says where they stop: a one-level texture sampled with a mipmap filter
    // stays incomplete (black), as GL defines it, rather than silently reading its base level.
    if (this.levels > 1) gl.texParameteri(target, gl.TEXTURE_MAX_LEVEL, this.levels - 1);
    const internal = glEnum(gl, info.internal);
    const format = glEnum(gl, info.format);
    const type = glEnum(gl, info.type);
    for (let level = 0; level < this.levels; level++) {
      const width = Math.max(1, this.size.width >> level);
      const height = Math.max(1, this.size.height >> level);
      const texels = level === 0 ? this.texels : null;
      if (this.kind === 'array')
        gl.texImage3D(target, level, internal, width, height, this.layers, 0, format, type, null);
      else if (this.kind === 'cube')
        for (let face = 0; face < 6; face++)
          gl.texImage2D(
            gl.TEXTURE_CUBE_MAP_POSITIVE_X + face,
            level,
            internal,
            width,
            height,
            0,
            format,
            type,
            null,
          );
      else gl.texImage2D(target, level, internal, width, height, 0, format, type, texels);
    }
  }
}

function checkSize(width: number, height: number): void {
  if (!Number.isInteger(width) || width < 1 || !Number.isInteger(height) || height < 1)
    throw new Error(`gl: texture size must be integers ≥ 1, got ${width}×${height}`);
}
