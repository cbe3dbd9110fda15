/**
 * The one cache every WebGL2 state change goes through (STYLE.md principle 3). It remembers what is
 * bound and enabled so redundant calls are skipped, and so a pass can describe the whole fixed-function
 * state it needs (`applyPipeline`) instead of relying on what the previous pass left behind.
 *
 * Ownership: one `GLState` per context; after a context loss `forget()` drops the cache, because the
 * new context starts from GL's defaults, not from what we remember.
 */

export type DepthFunction = 'less' | 'lequal' | 'equal' | 'always';
export type CullFace = 'none' | 'back' | 'front';

/**
 * The common stencil tests in short (chapter 5 ("Turning Vertices into Pixels"), the stencil buffer):
 * `write` replaces the stencil
 * value with `ref` wherever a fragment is drawn; `equal` / `notEqual` draw only where the stencil holds /
 * does not hold `ref`.
 */
export interface StencilShorthand {
  mode: 'write' | 'equal' | 'notEqual';
  ref: number;
}

export type StencilFunction =
  | 'never'
  | 'less'
  | 'lequal'
  | 'greater'
  | 'gequal'
  | 'equal'
  | 'notEqual'
  | 'always';
export type StencilOperation =
  | 'keep'
  | 'zero'
  | 'replace'
  | 'incr'
  | 'incrWrap'
  | 'decr'
  | 'decrWrap'
  | 'invert';

/** The whole stencil state of one face orientation (GL's stencilFuncSeparate and stencilOpSeparate). */
export interface StencilFace {
  func: StencilFunction;
  ref: number;
  /** Bits compared (0xff by default). */
  readMask?: number;
  /** Bits written (0xff by default). */
  writeMask?: number;
  /** When the stencil test fails, when it passes but the depth test fails, when both pass. */
  fail?: StencilOperation;
  depthFail?: StencilOperation;
  pass?: StencilOperation;
}

/**
 * The full stencil state, front and back faces apart: shadow volumes (§8.5 "Shadow Volumes")
 * increment the count on front faces and decrement it on back faces (`incrWrap` / `decrWrap`, so the
 * count wraps instead of saturating). `back` defaults to `front`.
 */
export interface StencilFaces {
  front: StencilFace;
  back?: StencilFace;
}

export type StencilState = StencilShorthand | StencilFaces;

export type BlendFactor =
  | 'zero'
  | 'one'
  | 'srcColor'
  | 'oneMinusSrcColor'
  | 'dstColor'
  | 'oneMinusDstColor'
  | 'srcAlpha'
  | 'oneMinusSrcAlpha'
  | 'dstAlpha'
  | 'oneMinusDstAlpha';
export type BlendEquation = 'add' | 'subtract' | 'reverseSubtract' | 'min' | 'max';

/** How a fragment is combined with what the target holds: result = src · srcFactor (op) dst · dstFactor. */
export interface BlendMode {
  src: BlendFactor;
  dst: BlendFactor;
  op?: BlendEquation;
  /** The alpha channel's own factors (the colour's by default). */
  srcAlpha?: BlendFactor;
  dstAlpha?: BlendFactor;
  opAlpha?: BlendEquation;
}

/**
 * Blend modes by name (§5.3.2 "Blending"): `over` for transparent surfaces drawn back to front,
 * `additive` for light that adds up (particles, lens flare), `premultiplied` for colours already
 * multiplied by their alpha, `multiply` for darkening (decals).
 */
export const blendModes = {
  over: { src: 'srcAlpha', dst: 'oneMinusSrcAlpha' },
  additive: { src: 'one', dst: 'one' },
  premultiplied: { src: 'one', dst: 'oneMinusSrcAlpha' },
  multiply: { src: 'dstColor', dst: 'zero' },
} as const satisfies Record<string, BlendMode>;

/** What the draws of a frame cost: counted by `GLState` on every draw call it issues. */
export interface DrawCounters {
  drawCalls: number;
  triangles: number;
}

/** The fixed-function state a draw needs; anything not given takes the default below. */
export interface PipelineState {
  depthTest?: boolean;
  depthWrite?: boolean;
  depthFunc?: DepthFunction;
  cullFace?: CullFace;
  /**
   * Which winding is a front face: counter-clockwise, or clockwise under a mirroring view (a reflection's
   * determinant is −1, so it turns every triangle's winding round: book 7.6, the rear mirror).
   */
  frontFace?: 'ccw' | 'cw';
  /**
   * Polygon offset [factor, units] pushing filled triangles back in depth so that edges drawn on them
   * afterwards win the depth test (chapter 5 ("Turning Vertices into Pixels"), the depth buffer and
   * polygon offset); null disables it.
   */
  polygonOffset?: [number, number] | null;
  /** A blend mode (`blendModes.over`…), null for none. */
  blend?: BlendMode | null;
  colorWrite?: boolean;
  /** null: no stencil test. */
  stencil?: StencilState | null;
}

const defaultPipeline: Required<PipelineState> = {
  depthTest: true,
  depthWrite: true,
  depthFunc: 'less',
  cullFace: 'none',
  frontFace: 'ccw',
  polygonOffset: null,
  blend: null,
  colorWrite: true,
  stencil: null,
};

export interface Viewport {
  x: number;
  y: number;
  width: number;
  height: number;
}

export class GLState {
  readonly gl: WebGL2RenderingContext;
  // Cache of GL state; `undefined` means "unknown, set it next time".
  private program: WebGLProgram | null | undefined;
  private vertexArray: WebGLVertexArrayObject | null | undefined;
  private framebuffer: WebGLFramebuffer | null | undefined;
  private viewport: Viewport | undefined;
  private clearColor: string | undefined;
  private capabilities = new Map<number, boolean>();
  private depthFunc: number | undefined;
  private depthMask: boolean | undefined;
  private cullFaceMode: number | undefined;
  private frontFace: number | undefined;
  private offsetFactor: number | undefined;
  private offsetUnits: number | undefined;
  private colorMask: boolean | undefined;
  private activeUnit: number | undefined;
  private textures = new Map<number, WebGLTexture | null>();
  /** The full stencil state's key (front and back faces), or undefined when the shorthand holds. */
  private stencil: string | undefined;
  /** The stencil shorthand last set (undefined: unknown, or the full state holds). */
  private stencilMode: StencilShorthand['mode'] | undefined;
  private stencilRef: number | undefined;
  private blend: string | undefined;
  /** The blend mode object last applied (its key is `blend`). */
  private blendMode: BlendMode | undefined;
  private samplers = new Map<number, WebGLSampler | null>();
  /** Draw calls and triangles since the last `resetCounters` (the renderer resets them every frame). */
  readonly counters: DrawCounters = { drawCalls: 0, triangles: 0 };

  constructor(gl: WebGL2RenderingContext) {
    this.gl = gl;
  }

  /** Drops every cached value: the next call of each setter really talks to GL (after context loss). */
  forget(): void {
    this.program = undefined;
    this.vertexArray = undefined;
    this.framebuffer = undefined;
    this.viewport = undefined;
    this.clearColor = undefined;
    this.capabilities.clear();
    this.depthFunc = undefined;
    this.depthMask = undefined;
    this.cullFaceMode = undefined;
    this.frontFace = undefined;
    this.offsetFactor = undefined;
    this.offsetUnits = undefined;
    this.colorMask = undefined;
    this.activeUnit = undefined;
    this.textures.clear();
    this.stencil = undefined;
    this.stencilMode = undefined;
    this.stencilRef = undefined;
    this.blend = undefined;
    this.blendMode = undefined;
    this.samplers.clear();
  }

  /** Binds a sampler object to a texture unit (null: the texture's own parameters), skipped when bound. */
  bindSampler(unit: number, sampler: WebGLSampler | null): void {
    if (this.samplers.get(unit) === sampler) return;
    this.gl.bindSampler(unit, sampler);
    this.samplers.set(unit, sampler);
  }

  resetCounters(): void {
    this.counters.drawCalls = 0;
    this.counters.triangles = 0;
  }

  /** gl.drawElements, or gl.drawElementsInstanced when `instances` > 1, counted. */
  drawElements(mode: number, count: number, type: number, instances = 1): void {
    if (instances <= 0 || count <= 0) return;
    if (instances === 1) this.gl.drawElements(mode, count, type, 0);
    else this.gl.drawElementsInstanced(mode, count, type, 0, instances);
    this.count(mode, count, instances);
  }

  /** gl.drawArrays, counted (from vertex `first`, 0 by default). */
  drawArrays(mode: number, count: number, first = 0): void {
    if (count <= 0) return;
    this.gl.drawArrays(mode, first, count);
    this.count(mode, count, 1);
  }

  private count(mode: number, vertices: number, instances: number): void {
    this.counters.drawCalls++;
    if (mode === this.gl.TRIANGLES) this.counters.triangles += (vertices / 3) * instances;
  }

  useProgram(program: WebGLProgram | null): void {
    if (this.program === program) return;
    this.gl.useProgram(program);
    this.program = program;
  }

  bindVertexArray(vertexArray: WebGLVertexArrayObject | null): void {
    if (this.vertexArray === vertexArray) return;
    this.gl.bindVertexArray(vertexArray);
    this.vertexArray = vertexArray;
  }

  /** Binds a framebuffer for drawing and reading; null is the canvas. */
  bindFramebuffer(framebuffer: WebGLFramebuffer | null): void {
    if (this.framebuffer === framebuffer) return;
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, framebuffer);
    this.framebuffer = framebuffer;
  }

  bindTexture(unit: number, target: number, texture: WebGLTexture | null): void {
    if (this.activeUnit !== unit) {
      this.gl.activeTexture(this.gl.TEXTURE0 + unit);
      this.activeUnit = unit;
    }
    if (this.textures.get(unit) === texture) return;
    this.gl.bindTexture(target, texture);
    this.textures.set(unit, texture);
  }

  /**
   * Binds a texture that is only sampled from here on: no call at all when it is already bound to
   * `unit`, not even the switch of the active unit `bindTexture` makes (a draw binds its three or four
   * maps, most of them where the last draw left them). Nothing may upload to or set parameters of "the
   * bound texture" after this: the active unit may be another one (bindTexture is for that).
   */
  bindTextureForSampling(unit: number, target: number, texture: WebGLTexture | null): void {
    if (this.textures.get(unit) === texture) return;
    this.bindTexture(unit, target, texture);
  }

  /**
   * Makes every buffer writable for a clear (colour, depth and all stencil bits): a clear obeys the
   * write masks the last draw left.
   */
  prepareClear(): void {
    this.applyPipeline({ depthTest: false, depthWrite: true, colorWrite: true });
    this.gl.stencilMask(0xff);
    this.stencil = undefined;
    this.stencilMode = undefined;
  }

  /** Copies the colour of `from` (a framebuffer of this size) onto the canvas, texel for texel. */
  blitToCanvas(from: WebGLFramebuffer, width: number, height: number): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    // The read and draw bindings now differ: the next bindFramebuffer must really bind.
    this.framebuffer = undefined;
  }

  /** Copies the colour of one framebuffer onto another of the same size and format (a blit). */
  blitColor(from: WebGLFramebuffer, to: WebGLFramebuffer, width: number, height: number): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, to);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    // The read and draw bindings now differ: the next bindFramebuffer must really bind.
    this.framebuffer = undefined;
  }

  /** Copies the depth of one framebuffer onto another of the same size and depth format (a blit). */
  blitDepth(from: WebGLFramebuffer, to: WebGLFramebuffer, width: number, height: number): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, to);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.DEPTH_BUFFER_BIT, gl.NEAREST);
    // The read and draw bindings now differ: the next bindFramebuffer must really bind.
    this.framebuffer = undefined;
  }

  /** Copies the depth of a `width` × `height` region at (x, y) of one framebuffer onto the same region of
   * another of the same depth format (a blit: the lamps' cached shadow faces, chapter 8). */
  blitDepthRegion(
    from: WebGLFramebuffer,
    to: WebGLFramebuffer,
    x: number,
    y: number,
    width: number,
    height: number,
  ): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, to);
    gl.blitFramebuffer(
      x,
      y,
      x + width,
      y + height,
      x,
      y,
      x + width,
      y + height,
      gl.DEPTH_BUFFER_BIT,
      gl.NEAREST,
    );
    // The read and draw bindings now differ: the next bindFramebuffer must really bind.
    this.framebuffer = undefined;
  }

  /** Copies the buffers `bits` names (gl.DEPTH_BUFFER_BIT, STENCIL_BUFFER_BIT, COLOR_BUFFER_BIT: the read
   * buffer onto the draw buffers) of one framebuffer onto another of the same size and formats. */
  blitBuffers(
    from: WebGLFramebuffer,
    to: WebGLFramebuffer,
    width: number,
    height: number,
    bits: number,
  ): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, to);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, bits, gl.NEAREST);
    // The read and draw bindings now differ: the next bindFramebuffer must really bind.
    this.framebuffer = undefined;
  }

  setViewport(viewport: Viewport): void {
    const v = this.viewport;
    if (
      v &&
      v.x === viewport.x &&
      v.y === viewport.y &&
      v.width === viewport.width &&
      v.height === viewport.height
    )
      return;
    this.gl.viewport(viewport.x, viewport.y, viewport.width, viewport.height);
    this.viewport = { ...viewport };
  }

  setClearColor(r: number, g: number, b: number, a: number): void {
    const key = `${r},${g},${b},${a}`;
    if (this.clearColor === key) return;
    this.gl.clearColor(r, g, b, a);
    this.clearColor = key;
  }

  /**
   * Sets every fixed-function switch a draw depends on, defaults for those not given. Called once per
   * draw, so it allocates nothing: each field is compared with what the cache holds, and only a change
   * reaches GL.
   */
  applyPipeline(state: PipelineState = defaultPipeline): void {
    const gl = this.gl;
    const depthTest = state.depthTest ?? defaultPipeline.depthTest;
    this.setCapability(gl.DEPTH_TEST, depthTest);
    if (depthTest) {
      const depthFunc = state.depthFunc ?? defaultPipeline.depthFunc;
      const func =
        depthFunc === 'less'
          ? gl.LESS
          : depthFunc === 'lequal'
            ? gl.LEQUAL
            : depthFunc === 'equal'
              ? gl.EQUAL
              : gl.ALWAYS;
      if (this.depthFunc !== func) {
        gl.depthFunc(func);
        this.depthFunc = func;
      }
    }
    const depthWrite = state.depthWrite ?? defaultPipeline.depthWrite;
    if (this.depthMask !== depthWrite) {
      gl.depthMask(depthWrite);
      this.depthMask = depthWrite;
    }
    const cullFace = state.cullFace ?? defaultPipeline.cullFace;
    this.setCapability(gl.CULL_FACE, cullFace !== 'none');
    if (cullFace !== 'none') {
      const mode = cullFace === 'back' ? gl.BACK : gl.FRONT;
      if (this.cullFaceMode !== mode) {
        gl.cullFace(mode);
        this.cullFaceMode = mode;
      }
    }
    const frontFace = (state.frontFace ?? defaultPipeline.frontFace) === 'cw' ? gl.CW : gl.CCW;
    if (this.frontFace !== frontFace) {
      gl.frontFace(frontFace);
      this.frontFace = frontFace;
    }
    const offset = state.polygonOffset ?? defaultPipeline.polygonOffset;
    this.setCapability(gl.POLYGON_OFFSET_FILL, offset !== null);
    if (offset !== null && (this.offsetFactor !== offset[0] || this.offsetUnits !== offset[1])) {
      gl.polygonOffset(offset[0], offset[1]);
      this.offsetFactor = offset[0];
      this.offsetUnits = offset[1];
    }
    const blend = state.blend ?? defaultPipeline.blend;
    this.setCapability(gl.BLEND, blend !== null);
    if (blend !== null) this.setBlend(blend);
    const colorWrite = state.colorWrite ?? defaultPipeline.colorWrite;
    if (this.colorMask !== colorWrite) {
      gl.colorMask(colorWrite, colorWrite, colorWrite, colorWrite);
      this.colorMask = colorWrite;
    }
    const stencil = state.stencil ?? defaultPipeline.stencil;
    this.setCapability(gl.STENCIL_TEST, stencil !== null);
    if (stencil !== null) this.setStencil(stencil);
  }

  private setBlend(mode: BlendMode): void {
    // The named modes (`blendModes.over`…) are the same objects every time: no key to build.
    if (mode === this.blendMode) return;
    const key = `${mode.src},${mode.dst},${mode.op},${mode.srcAlpha},${mode.dstAlpha},${mode.opAlpha}`;
    if (this.blend === key) {
      this.blendMode = mode;
      return;
    }
    const gl = this.gl;
    const factor = (f: BlendFactor) => gl[blendFactors[f]] as number;
    const equation = (e: BlendEquation | undefined) => gl[blendEquations[e ?? 'add']] as number;
    if (mode.srcAlpha === undefined && mode.dstAlpha === undefined && mode.opAlpha === undefined) {
      gl.blendFunc(factor(mode.src), factor(mode.dst));
      gl.blendEquation(equation(mode.op));
    } else {
      gl.blendFuncSeparate(
        factor(mode.src),
        factor(mode.dst),
        factor(mode.srcAlpha ?? mode.src),
        factor(mode.dstAlpha ?? mode.dst),
      );
      gl.blendEquationSeparate(equation(mode.op), equation(mode.opAlpha ?? mode.op));
    }
    this.blend = key;
    this.blendMode = mode;
  }

  private setStencil(stencil: StencilState): void {
    const gl = this.gl;
    if ('mode' in stencil) {
      const { mode, ref } = stencil;
      if (this.stencil === undefined && this.stencilMode === mode && this.stencilRef === ref) return;
      this.stencil = undefined;
      this.stencilMode = mode;
      this.stencilRef = ref;
      if (mode === 'write') {
        gl.stencilFunc(gl.ALWAYS, ref, 0xff);
        gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE);
      } else {
        gl.stencilFunc(mode === 'equal' ? gl.EQUAL : gl.NOTEQUAL, ref, 0xff);
        gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP);
      }
      gl.stencilMask(0xff);
      return;
    }
    this.stencilMode = undefined;
    const back = stencil.back ?? stencil.front;
    const key = JSON.stringify([stencil.front, back]);
    if (this.stencil === key) return;
    const func = (f: StencilFunction) => gl[stencilFunctions[f]] as number;
    const op = (o: StencilOperation | undefined) => gl[stencilOperations[o ?? 'keep']] as number;
    for (const [face, s] of [
      [gl.FRONT, stencil.front],
      [gl.BACK, back],
    ] as const) {
      gl.stencilFuncSeparate(face, func(s.func), s.ref, s.readMask ?? 0xff);
      gl.stencilOpSeparate(face, op(s.fail), op(s.depthFail), op(s.pass));
      gl.stencilMaskSeparate(face, s.writeMask ?? 0xff);
    }
    this.stencil = key;
  }

  private setCapability(capability: number, enabled: boolean): void {
    if (this.capabilities.get(capability) === enabled) return;
    if (enabled) this.gl.enable(capability);
    else this.gl.disable(capability);
    this.capabilities.set(capability, enabled);
  }
}

const blendFactors = {
  zero: 'ZERO',
  one: 'ONE',
  srcColor: 'SRC_COLOR',
  oneMinusSrcColor: 'ONE_MINUS_SRC_COLOR',
  dstColor: 'DST_COLOR',
  oneMinusDstColor: 'ONE_MINUS_DST_COLOR',
  srcAlpha: 'SRC_ALPHA',
  oneMinusSrcAlpha: 'ONE_MINUS_SRC_ALPHA',
  dstAlpha: 'DST_ALPHA',
  oneMinusDstAlpha: 'ONE_MINUS_DST_ALPHA',
} as const satisfies Record<BlendFactor, keyof WebGL2RenderingContext>;

const blendEquations = {
  add: 'FUNC_ADD',
  subtract: 'FUNC_SUBTRACT',
  reverseSubtract: 'FUNC_REVERSE_SUBTRACT',
  min: 'MIN',
  max: 'MAX',
} as const satisfies Record<BlendEquation, keyof WebGL2RenderingContext>;

const stencilFunctions = {
  never: 'NEVER',
  less: 'LESS',
  lequal: 'LEQUAL',
  greater: 'GREATER',
  gequal: 'GEQUAL',
  equal: 'EQUAL',
  notEqual: 'NOTEQUAL',
  always: 'ALWAYS',
} as const satisfies Record<StencilFunction, keyof WebGL2RenderingContext>;

const stencilOperations = {
  keep: 'KEEP',
  zero: 'ZERO',
  replace: 'REPLACE',
  incr: 'INCR',
  incrWrap: 'INCR_WRAP',
  decr: 'DECR',
  decrWrap: 'DECR_WRAP',
  invert: 'INVERT',
} as const satisfies Record<StencilOperation, keyof WebGL2RenderingContext>;
