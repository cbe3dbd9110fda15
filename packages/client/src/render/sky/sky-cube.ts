import type { GLContext, Restorable } from '../../gl/context';

/**
 * A half-float cube map of the sky's linear radiance (book 7.7.2, cube mapping), refilled from its CPU
 * faces whenever the sky changes and after context loss. Filtered linearly, clamped at the edges.
 */
export class SkyCube implements Restorable {
  readonly size: number;
  private readonly context: GLContext;
  private faces: Float32Array[] | null = null;
  private handle!: WebGLTexture;

  constructor(context: GLContext, size: number) {
    if (!Number.isInteger(size) || size < 1)
      throw new Error(`render: sky cube size must be an integer ≥ 1, got ${size}`);
    this.context = context;
    this.size = size;
    this.restore();
    context.track(this);
  }

  /** Six faces of size² RGBA floats, GL's order +x −x +y −y +z −z. */
  fill(faces: Float32Array[]): void {
    const expected = this.size * this.size * 4;
    if (faces.length !== 6 || faces.some((f) => f.length !== expected))
      throw new Error(`render: sky cube takes 6 faces of ${expected} floats`);
    this.faces = faces;
    this.upload();
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createTexture();
    this.bind(0);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R])
      gl.texParameteri(gl.TEXTURE_CUBE_MAP, wrap, gl.CLAMP_TO_EDGE);
    this.upload();
  }

  /** The faces last filled (CPU texels: the image-based lighting projects them), null before the first. */
  get texels(): readonly Float32Array[] | null {
    return this.faces;
  }

  bind(unit: number): void {
    this.context.state.bindTexture(unit, this.context.gl.TEXTURE_CUBE_MAP, this.handle);
  }

  private upload(): void {
    const gl = this.context.gl;
    this.bind(0);
    for (let face = 0; face < 6; face++)
      gl.texImage2D(
        gl.TEXTURE_CUBE_MAP_POSITIVE_X + face,
        0,
        gl.RGBA16F,
        this.size,
        this.size,
        0,
        gl.RGBA,
        gl.FLOAT,
        this.faces ? this.faces[face] : null,
      );
  }
}
