import type { GLContext, Restorable } from './context';

/**
 * A uniform buffer: the storage behind a block of uniforms (`uniform Lights { … };`) that every program
 * binding the same binding point shares, written once instead of once per program — the WebGL2 form of the
 * book's uniforms (render/lighting/lights-block.ts, material-block.ts). Keeps its contents on the CPU
 * (`floats`, and `ints` over the same bytes for the block's int members), so it refills itself after a
 * context loss. The layout is std140: the caller packs vec3s into four floats.
 */
export class UniformBuffer implements Restorable {
  readonly floats: Float32Array;
  readonly ints: Int32Array;
  private readonly context: GLContext;
  private readonly onRestore: (() => void) | null;
  private handle!: WebGLBuffer;

  /** `floats` long; `onRestore` is told after a context loss made the buffer anew (nothing bound to it). */
  constructor(context: GLContext, floats: number, onRestore: (() => void) | null = null) {
    if (!Number.isInteger(floats) || floats < 4 || floats % 4 !== 0)
      throw new Error(`gl: a uniform buffer holds whole vec4s (std140), got ${floats} floats`);
    this.context = context;
    this.floats = new Float32Array(floats);
    this.ints = new Int32Array(this.floats.buffer);
    this.onRestore = onRestore;
    this.restore();
    context.track(this);
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createBuffer();
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.handle);
    gl.bufferData(gl.UNIFORM_BUFFER, this.floats, gl.DYNAMIC_DRAW);
    this.onRestore?.();
  }

  /** Uploads `count` floats from float `offset` on (all of it by default). */
  upload(offset = 0, count = this.floats.length - offset): void {
    const gl = this.context.gl;
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.handle);
    gl.bufferSubData(gl.UNIFORM_BUFFER, offset * 4, this.floats, offset, count);
  }

  /**
   * Binds the whole buffer to `binding` and uploads all of it (`bindBufferBase` also makes it the bound
   * UNIFORM_BUFFER, so the upload needs no bind of its own): a block written whole, once a view.
   */
  uploadAt(binding: number): void {
    const gl = this.context.gl;
    gl.bindBufferBase(gl.UNIFORM_BUFFER, binding, this.handle);
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, this.floats);
  }

  /** Binds `count` floats from float `offset` on to `binding` (the offset aligned as GL asks). */
  bindRange(binding: number, offset: number, count: number): void {
    const gl = this.context.gl;
    gl.bindBufferRange(gl.UNIFORM_BUFFER, binding, this.handle, offset * 4, count * 4);
  }

  dispose(): void {
    this.context.gl.deleteBuffer(this.handle);
    this.context.untrack(this);
  }
}
