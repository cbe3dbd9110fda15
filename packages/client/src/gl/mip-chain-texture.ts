import { mipAtlasLayout, mipBaseSize, type RgbaImage } from '@nvmc/scene';
import type { GLContext, Restorable } from './context';

/**
 * A 2D texture whose whole mip chain comes from one packed image (`packMipChain` of @nvmc/scene, as the
 * asset script writes it): each level is uploaded from its rectangle of the image (UNPACK_ROW_LENGTH and
 * the skips), so the chain is the pre-filtered one, not generateMipmap's (book 7.3.2 Minification with Mipmapping).
 * Colour maps are `srgb` (SRGB8_ALPHA8: the sampler decodes to linear before filtering); normal maps and
 * other data are `linear`. Rebuilt from the packed image after context loss. Filtering and wrapping are
 * the sampler's (gl/sampler.ts).
 */
export class MipChainTexture implements Restorable {
  readonly width: number;
  readonly height: number;
  readonly levels: number;
  private readonly context: GLContext;
  private readonly packed: RgbaImage;
  private readonly colorSpace: 'srgb' | 'linear';
  private handle!: WebGLTexture;

  constructor(context: GLContext, packed: RgbaImage, colorSpace: 'srgb' | 'linear', name = 'texture') {
    if (packed.data.length !== packed.width * packed.height * 4)
      throw new Error(
        `gl: texture "${name}" has ${packed.data.length} bytes, expected ${packed.width * packed.height * 4} (${packed.width}×${packed.height} rgba8)`,
      );
    let base: { width: number; height: number };
    try {
      base = mipBaseSize(packed.width, packed.height);
    } catch (error) {
      throw new Error(`gl: texture "${name}" is not a packed mip chain: ${(error as Error).message}`);
    }
    this.context = context;
    this.packed = packed;
    this.colorSpace = colorSpace;
    this.width = base.width;
    this.height = base.height;
    this.levels = mipAtlasLayout(base.width, base.height).rects.length;
    this.restore();
    context.track(this);
  }

  get texture(): WebGLTexture {
    return this.handle;
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createTexture();
    this.bind(0);
    const internal = this.colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8;
    gl.pixelStorei(gl.UNPACK_ROW_LENGTH, this.packed.width);
    for (const rect of mipAtlasLayout(this.width, this.height).rects) {
      gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, rect.x);
      gl.pixelStorei(gl.UNPACK_SKIP_ROWS, rect.y);
      gl.texImage2D(
        gl.TEXTURE_2D,
        rect.level,
        internal,
        rect.width,
        rect.height,
        0,
        gl.RGBA,
        gl.UNSIGNED_BYTE,
        this.packed.data,
      );
    }
    gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
    gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0);
    gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, this.levels - 1);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  }

  /** Binds it to a texture unit (through the state cache). */
  bind(unit: number): void {
    this.context.state.bindTexture(unit, this.context.gl.TEXTURE_2D, this.handle);
  }

  /** Binds it to a unit for sampling alone (GLState.bindTextureForSampling: nothing if it is there). */
  bindForSampling(unit: number): void {
    this.context.state.bindTextureForSampling(unit, this.context.gl.TEXTURE_2D, this.handle);
  }

  dispose(): void {
    this.context.gl.deleteTexture(this.handle);
    this.context.untrack(this);
  }
}
