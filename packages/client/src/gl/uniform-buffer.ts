import type { GLContext, Restorable } from './context';

/**
 * A uniform buffer: a block of uniforms (`uniform Lights { … };`) shared by every program that binds
 * the same binding point, written once a frame instead of once per program (the scene's lights,
 * §6.7, light source types). Keeps its floats on the CPU, so it refills itself after context loss.
 * The layout is std140: the caller packs vec3s into four floats.
 */
export class UniformBuffer implements Restorable {
  readonly binding: number;
  private readonly context: GLContext;
  private data: Float32Array;
  private handle!: WebGLBuffer;

  constructor(context: GLContext, { binding, floats }: { binding: number; floats: number }) {
    const max = context.gl.getParameter(context.gl.MAX_UNIFORM_BUFFER_BINDINGS) as number;
    if (!Number.isInteger(binding) || binding < 0 || binding >= max)
      throw new Error(`gl: uniform buffer binding ${binding} is not in 0–${max - 1}`);
    if (!Number.isInteger(floats) || floats < 4 || floats % 4 !== 0)
      throw new Error(`gl: a uniform buffer holds whole vec4s (std140), got ${floats} floats`);
    this.context = context;
    this.binding = binding;
    this.data = new Float32Array(floats);
    this.restore();
    context.track(this);
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createBuffer();
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.handle);
    gl.bufferData(gl.UNIFORM_BUFFER, this.data, gl.DYNAMIC_DRAW);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, this.binding, this.handle);
    gl.bindBuffer(gl.UNIFORM_BUFFER, null);
  }

  /** Writes `values` from float `offset` on and uploads them. */
  write(values: ArrayLike<number>, offset = 0): void {
    if (offset + values.length > this.data.length)
      throw new Error(
        `gl: uniform buffer: ${values.length} floats at ${offset} overflow its ${this.data.length}`,
      );
    this.data.set(values, offset);
    const gl = this.context.gl;
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.handle);
    gl.bufferSubData(gl.UNIFORM_BUFFER, offset * 4, this.data, offset, values.length);
    gl.bindBuffer(gl.UNIFORM_BUFFER, null);
  }

  dispose(): void {
    this.context.gl.deleteBuffer(this.handle);
    this.context.untrack(this);
  }
}
