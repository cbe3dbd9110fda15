import type { GLContext, Restorable } from './context';
import type { TextureFilter } from './texture';

/** The six faces in GL's order: +x −x +y −y +z −z (TEXTURE_CUBE_MAP_POSITIVE_X + i). */
export const cubeFaces = ['+x', '-x', '+y', '-y', '+z', '-z'] as const;
export type CubeFace = (typeof cubeFaces)[number];

export interface CubeTextureOptions {
  /** Width and height of every (square) face, texels. */
  size: number;
  /** Initial texels per face (rgba8, size · size · 4 bytes each), in `cubeFaces` order; null leaves a face
   * undefined. */
  faces?: readonly (Uint8Array | null)[] | null;
  filter?: TextureFilter;
  /** Builds the mipmap chain with generateMipmap (needs initial texels) and filters between levels. */
  mipmaps?: boolean;
}

/**
 * An rgba8 cube map (environment maps and skyboxes, §7.7.2 "Cube Mapping"), rebuilt from its CPU copy
 * of the faces after context loss.
 */
export class CubeTexture implements Restorable {
  readonly size: number;
  readonly filter: TextureFilter;
  readonly mipmaps: boolean;
  private readonly context: GLContext;
  private readonly faces: (Uint8Array | null)[];
  private handle!: WebGLTexture;

  constructor(
    context: GLContext,
    { size, faces = null, filter = 'linear', mipmaps = false }: CubeTextureOptions,
  ) {
    if (!Number.isInteger(size) || size < 1)
      throw new Error(`gl: cube texture size must be an integer ≥ 1, got ${size}`);
    const given = faces ?? [];
    if (given.length !== 0 && given.length !== 6)
      throw new Error(`gl: cube texture takes 6 faces (+x −x +y −y +z −z), got ${given.length}`);
    const expected = size * size * 4;
    given.forEach((face, i) => {
      if (face && face.length !== expected)
        throw new Error(
          `gl: cube texture face ${cubeFaces[i]} has ${face.length} bytes, expected ${expected} (${size}×${size} rgba8)`,
        );
    });
    if (mipmaps && (given.length !== 6 || given.some((face) => !face)))
      throw new Error('gl: cube texture mipmaps need initial texels on all six faces');
    this.context = context;
    this.size = size;
    this.filter = filter;
    this.mipmaps = mipmaps;
    this.faces = given.length === 6 ? [...given] : [null, null, null, null, null, null];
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
    const filter = this.filter === 'linear' ? gl.LINEAR : gl.NEAREST;
    const minFilter = !this.mipmaps
      ? filter
      : this.filter === 'linear'
        ? gl.LINEAR_MIPMAP_LINEAR
        : gl.NEAREST_MIPMAP_NEAREST;
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, minFilter);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_R, gl.CLAMP_TO_EDGE);
    for (let i = 0; i < 6; i++)
      gl.texImage2D(
        gl.TEXTURE_CUBE_MAP_POSITIVE_X + i,
        0,
        gl.RGBA8,
        this.size,
        this.size,
        0,
        gl.RGBA,
        gl.UNSIGNED_BYTE,
        this.faces[i] ?? null,
      );
    if (this.mipmaps) gl.generateMipmap(gl.TEXTURE_CUBE_MAP);
  }

  /** Binds it to a texture unit (through the state cache). */
  bind(unit: number): void {
    this.context.state.bindTexture(unit, this.context.gl.TEXTURE_CUBE_MAP, this.handle);
  }

  dispose(): void {
    this.context.gl.deleteTexture(this.handle);
    this.context.untrack(this);
  }
}
