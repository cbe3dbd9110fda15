import type { GLContext, Restorable } from './context';

/**
 * A float texture a pass fills from the CPU every frame (the light list and the tiles' light lists of
 * tiled forward shading): `rgba32f` (4 floats a texel) or `r32f` (1), `width` texels a row and as many
 * rows as the data needs, read in the shader with texelFetch (never filtered). After a context loss it
 * is re-created empty; the next frame's upload fills it again.
 */
export class DataTexture implements Restorable {
  readonly format: 'rgba32f' | 'r32f';
  readonly width: number;
  private readonly context: GLContext;
  private handle!: WebGLTexture;
  private rows = 0;
  private staging = new Float32Array(0);

  constructor(context: GLContext, { format, width = 1024 }: { format: 'rgba32f' | 'r32f'; width?: number }) {
    this.context = context;
    this.format = format;
    this.width = width;
    this.restore();
    context.track(this);
  }

  get texture(): WebGLTexture {
    return this.handle;
  }

  restore(): void {
    this.handle = this.context.gl.createTexture();
    this.rows = 0;
  }

  /** Uploads the first `floats` values of `data` (the last row padded). */
  upload(data: Float32Array, floats: number): void {
    const gl = this.context.gl;
    const perTexel = this.format === 'rgba32f' ? 4 : 1;
    const perRow = this.width * perTexel;
    const rows = Math.max(1, Math.ceil(floats / perRow));
    if (floats > data.length)
      throw new Error(`gl: data texture upload of ${floats} floats from an array of ${data.length}`);
    let source = data;
    if (data.length < rows * perRow) {
      // GL reads whole rows: the last one is padded in a staging copy.
      if (this.staging.length < rows * perRow) this.staging = new Float32Array(rows * perRow);
      this.staging.set(data.subarray(0, floats));
      source = this.staging;
    }
    const [internal, format] = this.format === 'rgba32f' ? [gl.RGBA32F, gl.RGBA] : [gl.R32F, gl.RED];
    this.context.state.bindTexture(0, gl.TEXTURE_2D, this.handle);
    const texels = source.subarray(0, rows * perRow);
    if (rows > this.rows) {
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, this.width, rows, 0, format, gl.FLOAT, texels);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      this.rows = rows;
    } else gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, this.width, rows, format, gl.FLOAT, texels);
  }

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
