import type { GLContext, Restorable } from './context';

export type BufferKind = 'vertices' | 'indices';
export type BufferData = Float32Array | Uint16Array | Uint32Array;

export interface BufferOptions {
  /** `vertices` → ARRAY_BUFFER, `indices` → ELEMENT_ARRAY_BUFFER. */
  kind?: BufferKind;
  data: BufferData;
  /** Hint: data written once (`static`) or every frame (`dynamic`). */
  usage?: 'static' | 'dynamic';
}

/** A GPU buffer that keeps its data on the CPU too, so it can be refilled after context loss. */
export class Buffer implements Restorable {
  readonly kind: BufferKind;
  private readonly context: GLContext;
  private readonly usage: 'static' | 'dynamic';
  private cpuData: BufferData;
  private handle!: WebGLBuffer;

  constructor(context: GLContext, { kind = 'vertices', data, usage = 'static' }: BufferOptions) {
    this.context = context;
    this.kind = kind;
    this.usage = usage;
    this.cpuData = data;
    this.restore();
    context.track(this);
  }

  get buffer(): WebGLBuffer {
    return this.handle;
  }

  get data(): BufferData {
    return this.cpuData;
  }

  /** Number of elements (floats or indices) held. */
  get length(): number {
    return this.cpuData.length;
  }

  get target(): number {
    return this.kind === 'indices' ? this.context.gl.ELEMENT_ARRAY_BUFFER : this.context.gl.ARRAY_BUFFER;
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createBuffer();
    this.upload();
  }

  /** Replaces the contents (and the CPU copy). */
  update(data: BufferData): void {
    this.cpuData = data;
    this.upload();
  }

  /**
   * Overwrites the start of the buffer with `data` (bufferSubData), keeping its size; the CPU copy
   * takes the new values too, so a restore after context loss uploads what was drawn last.
   */
  write(data: BufferData): void {
    if (data.length > this.cpuData.length)
      throw new Error(`gl: buffer: write of ${data.length} elements into a buffer of ${this.cpuData.length}`);
    this.cpuData.set(data as never);
    const gl = this.context.gl;
    if (this.kind === 'indices') this.context.state.bindVertexArray(null);
    gl.bindBuffer(this.target, this.handle);
    gl.bufferSubData(this.target, 0, data);
    gl.bindBuffer(this.target, null);
  }

  /**
   * Uploads the first `length` elements of the CPU copy, which the caller has filled in place (`data`):
   * one bufferSubData for many writes (a view's instance matrices, render/views.ts). Nothing for 0.
   */
  flush(length: number): void {
    if (length > this.cpuData.length)
      throw new Error(`gl: buffer: flush of ${length} elements from a buffer of ${this.cpuData.length}`);
    if (length <= 0) return;
    const gl = this.context.gl;
    if (this.kind === 'indices') this.context.state.bindVertexArray(null);
    gl.bindBuffer(this.target, this.handle);
    gl.bufferSubData(this.target, 0, this.cpuData, 0, length);
    gl.bindBuffer(this.target, null);
  }

  dispose(): void {
    this.context.gl.deleteBuffer(this.handle);
    this.context.untrack(this);
  }

  private upload(): void {
    const gl = this.context.gl;
    // An element buffer binds into the current vertex array: unbind it so we never edit someone's VAO.
    if (this.kind === 'indices') this.context.state.bindVertexArray(null);
    gl.bindBuffer(this.target, this.handle);
    gl.bufferData(this.target, this.cpuData, this.usage === 'static' ? gl.STATIC_DRAW : gl.DYNAMIC_DRAW);
    gl.bindBuffer(this.target, null);
  }
}
