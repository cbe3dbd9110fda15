import type { GLContext, Restorable } from './context';
import { developmentBuild } from './development';

export interface ProgramOptions {
  /** Name used in error messages: `gl: program "flat" …`. */
  name: string;
  vertex: string;
  fragment: string;
  /**
   * Throw on a uniform or attribute the sources do not declare (a misspelt name would otherwise be
   * silently ignored by GL). On by default in development builds.
   */
  strict?: boolean;
  /** Vertex outputs captured by transform feedback, interleaved in this order (set before linking). */
  transformFeedback?: readonly string[];
}

/** Thrown when a shader fails to compile or a program to link; the message quotes the failing GLSL lines. */
export class ShaderError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ShaderError';
  }
}

/**
 * Quotes the source lines a GLSL info log points at (ANGLE/driver logs read `ERROR: 0:12: …`), with
 * one line of context either side, numbered as the compiler numbers them (from 1).
 */
export function quoteFailingLines(source: string, infoLog: string, context = 1): string {
  const lines = source.split('\n');
  const failing = new Set<number>();
  for (const match of infoLog.matchAll(/(?:ERROR|WARNING):\s*\d+:(\d+):/g)) failing.add(Number(match[1]));
  const shown = new Set<number>();
  for (const line of failing)
    for (let n = line - context; n <= line + context; n++) if (n >= 1 && n <= lines.length) shown.add(n);
  return [...shown]
    .sort((a, b) => a - b)
    .map((n) => `${failing.has(n) ? '>' : ' '} ${String(n).padStart(4)} | ${lines[n - 1]}`)
    .join('\n');
}

/**
 * The names a GLSL source declares: uniforms (arrays by their base name), uniform blocks and vertex
 * inputs with their `layout(location = N)`. Read from the text, so a uniform the compiler optimised
 * away (declared but unused in this variant) is still known, and only a name no stage declares is an
 * error. Lines in `#if` branches the defines switch off are skipped.
 */
export function declaredNames(source: string): {
  uniforms: Set<string>;
  blocks: Set<string>;
  attributes: Map<string, number | null>;
} {
  const uniforms = new Set<string>();
  const blocks = new Set<string>();
  const attributes = new Map<string, number | null>();
  const active = activeLines(source);
  const text = active.join('\n').replace(/\/\/.*$/gm, '');
  for (const m of text.matchAll(/\buniform\s+(\w+)\s*\{/g)) blocks.add(m[1]);
  for (const m of text.matchAll(
    /\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)\s*(?:\[[^\]]*\])?\s*;/g,
  ))
    uniforms.add(m[1]);
  for (const m of text.matchAll(
    /(?:layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*)?\bin\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)\s*;/g,
  ))
    attributes.set(m[2], m[1] === undefined ? null : Number(m[1]));
  return { uniforms, blocks, attributes };
}

/** The lines of a source that its `#define`s and `#ifdef`/`#ifndef`/`#if`/`#else`/`#endif` keep. */
function activeLines(source: string): string[] {
  const defines = new Map<string, string>();
  const stack: boolean[] = [];
  const kept: string[] = [];
  const on = () => stack.every(Boolean);
  for (const line of source.split('\n')) {
    const directive = line.trim().match(/^#\s*(\w+)\s*(.*)$/);
    if (!directive) {
      if (on()) kept.push(line);
      continue;
    }
    const [, name, rest] = directive;
    const word = rest.trim().split(/\s+/)[0] ?? '';
    if (name === 'define' && on()) defines.set(word, rest.trim().slice(word.length).trim() || '1');
    else if (name === 'ifdef') stack.push(defines.has(word));
    else if (name === 'ifndef') stack.push(!defines.has(word));
    else if (name === 'if') {
      const defined = rest.match(/^\s*defined\s*\(?\s*(\w+)/);
      stack.push(defined ? defines.has(defined[1]) : (defines.get(word) ?? word) !== '0');
    } else if (name === 'else') stack.push(!stack.pop());
    else if (name === 'endif') stack.pop();
  }
  return kept;
}

/**
 * One uniform of a program: its location (null: the compiler removed it, nothing to send) and the value
 * last sent to it, so a setter can skip a value the program already holds.
 */
export class UniformSlot {
  readonly location: WebGLUniformLocation | null;
  private value: Float64Array | null = null;

  constructor(location: WebGLUniformLocation | null) {
    this.location = location;
  }

  /** True (and remembered) when `x` differs from the value held, or none was sent yet. */
  changed1(x: number): boolean {
    const value = this.value;
    if (value !== null && value.length === 1 && value[0] === x) return false;
    if (value === null || value.length !== 1) this.value = new Float64Array(1);
    this.value![0] = x;
    return true;
  }

  /** True (and remembered) when the first `length` values differ from those held, or none were sent. */
  changed(values: ArrayLike<number>, length: number): boolean {
    let value = this.value;
    if (value !== null && value.length === length) {
      let same = true;
      for (let i = 0; i < length; i++)
        if (value[i] !== values[i]) {
          same = false;
          break;
        }
      if (same) return false;
    } else {
      value = new Float64Array(length);
      this.value = value;
    }
    for (let i = 0; i < length; i++) value[i] = values[i];
    return true;
  }
}

/** A linked vertex + fragment program with its uniform locations looked up once. */
export class Program implements Restorable {
  readonly name: string;
  readonly context: GLContext;
  readonly strict: boolean;
  private readonly vertexSource: string;
  private readonly fragmentSource: string;
  private readonly declared: ReturnType<typeof declaredNames>;
  private handle!: WebGLProgram;
  /** Each uniform's location and the value last sent, by name; cleared when the program is relinked. */
  private uniforms = new Map<string, UniformSlot>();
  private readonly blockBindings = new Map<string, number>();
  private readonly feedback: readonly string[];

  constructor(
    context: GLContext,
    { name, vertex, fragment, strict = developmentBuild, transformFeedback = [] }: ProgramOptions,
  ) {
    this.context = context;
    this.feedback = transformFeedback;
    this.name = name;
    this.strict = strict;
    this.vertexSource = vertex;
    this.fragmentSource = fragment;
    const v = declaredNames(vertex);
    const f = declaredNames(fragment);
    this.declared = {
      uniforms: new Set([...v.uniforms, ...f.uniforms]),
      blocks: new Set([...v.blocks, ...f.blocks]),
      attributes: v.attributes,
    };
    this.restore();
    context.track(this);
  }

  get program(): WebGLProgram {
    return this.handle;
  }

  /** Vertex inputs by name, with their `layout(location)` (null when the source gives none). */
  get attributes(): ReadonlyMap<string, number | null> {
    return this.declared.attributes;
  }

  restore(): void {
    const gl = this.context.gl;
    const vertex = this.compile(gl.VERTEX_SHADER, this.vertexSource, 'vertex');
    const fragment = this.compile(gl.FRAGMENT_SHADER, this.fragmentSource, 'fragment');
    const program = gl.createProgram();
    gl.attachShader(program, vertex);
    gl.attachShader(program, fragment);
    if (this.feedback.length > 0)
      gl.transformFeedbackVaryings(program, [...this.feedback], gl.INTERLEAVED_ATTRIBS);
    gl.linkProgram(program);
    // Shaders are no longer needed once linked (or once the link has failed).
    gl.deleteShader(vertex);
    gl.deleteShader(fragment);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
      const log = gl.getProgramInfoLog(program) ?? '';
      gl.deleteProgram(program);
      throw new ShaderError(`gl: program "${this.name}" failed to link: ${log.trim()}`);
    }
    this.handle = program;
    this.uniforms.clear();
    // Uniform blocks keep their binding points across a restore.
    for (const [block, binding] of this.blockBindings) this.bindBlock(block, binding);
  }

  /** Makes this the current program (through the state cache). */
  use(): void {
    this.context.state.useProgram(this.handle);
  }

  /** The location of a vertex input: an unknown name throws when strict (null otherwise). */
  attributeLocation(name: string): number | null {
    if (!this.declared.attributes.has(name)) {
      if (this.strict)
        throw new ShaderError(
          `gl: program "${this.name}" has no attribute "${name}"${this.known('attributes')}`,
        );
      return null;
    }
    return this.declared.attributes.get(name) ?? this.context.gl.getAttribLocation(this.handle, name);
  }

  // Every setter below goes through the uniform's slot: a value the program already holds is not sent
  // again (uniforms belong to a program and keep their values until it is relinked), and a uniform the
  // compiler optimised away (no location) costs no call at all. The lit pass sets each material's
  // constants on every draw; most draws share them with the one before.

  setFloat(name: string, value: number): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed1(value)) return;
    this.context.gl.uniform1f(slot.location, value);
  }

  setInt(name: string, value: number): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed1(value)) return;
    this.context.gl.uniform1i(slot.location, value);
  }

  setVec2(name: string, value: Float32Array | readonly number[]): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(value, 2)) return;
    this.context.gl.uniform2f(slot.location, value[0], value[1]);
  }

  setVec3(name: string, value: Float32Array | readonly number[]): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(value, 3)) return;
    this.context.gl.uniform3f(slot.location, value[0], value[1], value[2]);
  }

  setVec4(name: string, value: Float32Array | readonly number[]): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(value, 4)) return;
    this.context.gl.uniform4f(slot.location, value[0], value[1], value[2], value[3]);
  }

  setMat3(name: string, value: Float32Array | number[]): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(value, 9)) return;
    this.context.gl.uniformMatrix3fv(slot.location, false, value);
  }

  setMat4(name: string, value: Float32Array | number[]): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(value, 16)) return;
    this.context.gl.uniformMatrix4fv(slot.location, false, value);
  }

  /** A float[] uniform, or vec2/vec3/vec4[] with `components` 2–4, from back-to-back values. */
  setFloatArray(name: string, values: Float32Array | number[], components: 1 | 2 | 3 | 4 = 1): void {
    if (values.length % components !== 0)
      throw new Error(
        `gl: program "${this.name}": ${name}: ${values.length} floats are not whole vec${components}s`,
      );
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(values, values.length)) return;
    const gl = this.context.gl;
    if (components === 1) gl.uniform1fv(slot.location, values);
    else if (components === 2) gl.uniform2fv(slot.location, values);
    else if (components === 3) gl.uniform3fv(slot.location, values);
    else gl.uniform4fv(slot.location, values);
  }

  /** An int[] (or sampler[]) uniform. */
  setIntArray(name: string, values: Int32Array | number[]): void {
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(values, values.length)) return;
    this.context.gl.uniform1iv(slot.location, values);
  }

  /** A mat4[] uniform from back-to-back matrices (16 floats each). */
  setMat4Array(name: string, values: Float32Array | number[]): void {
    if (values.length % 16 !== 0)
      throw new Error(`gl: program "${this.name}": ${name}: ${values.length} floats are not whole mat4s`);
    const slot = this.slot(name);
    if (slot.location === null || !slot.changed(values, values.length)) return;
    this.context.gl.uniformMatrix4fv(slot.location, false, values);
  }

  /**
   * Reads the uniform block `block` (the lights of §6.7, light source types) from binding point
   * `binding`, where a UniformBuffer is bound. An unknown block throws when strict.
   */
  bindBlock(block: string, binding: number): void {
    if (!this.declared.blocks.has(block)) {
      if (this.strict) throw new ShaderError(`gl: program "${this.name}" has no uniform block "${block}"`);
      return;
    }
    const gl = this.context.gl;
    const index = gl.getUniformBlockIndex(this.handle, block);
    if (index !== gl.INVALID_INDEX) gl.uniformBlockBinding(this.handle, index, binding);
    this.blockBindings.set(block, binding);
  }

  dispose(): void {
    this.context.gl.deleteProgram(this.handle);
    this.context.untrack(this);
  }

  private slot(name: string): UniformSlot {
    let slot = this.uniforms.get(name);
    if (slot === undefined) {
      // `lights[2]` and `lights[0].color` are declared by `lights`.
      const base = name.match(/^\w+/)?.[0] ?? name;
      if (this.strict && !this.declared.uniforms.has(base))
        throw new ShaderError(`gl: program "${this.name}" has no uniform "${name}"${this.known('uniforms')}`);
      slot = new UniformSlot(this.context.gl.getUniformLocation(this.handle, name));
      this.uniforms.set(name, slot);
    }
    return slot;
  }

  private known(kind: 'uniforms' | 'attributes'): string {
    const names = [...(kind === 'uniforms' ? this.declared.uniforms : this.declared.attributes.keys())];
    return names.length > 0 ? ` (it declares ${names.join(', ')})` : '';
  }

  private compile(type: number, source: string, stage: 'vertex' | 'fragment'): WebGLShader {
    const gl = this.context.gl;
    const shader = gl.createShader(type);
    if (!shader) throw new ShaderError(`gl: program "${this.name}": could not create the ${stage} shader`);
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
      const log = (gl.getShaderInfoLog(shader) ?? '').trim();
      gl.deleteShader(shader);
      throw new ShaderError(
        `gl: program "${this.name}": ${stage} shader failed to compile:\n${log}\n${quoteFailingLines(source, log)}`,
      );
    }
    return shader;
  }
}
