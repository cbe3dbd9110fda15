import type { GLContext, Restorable } from './context';

export type SamplerMinFilter =
  | 'nearest'
  | 'linear'
  | 'nearest-mipmap-nearest'
  | 'linear-mipmap-nearest'
  | 'nearest-mipmap-linear'
  | 'linear-mipmap-linear';
export type SamplerMagFilter = 'nearest' | 'linear';
export type SamplerWrap = 'repeat' | 'clamp' | 'mirror';
/** Depth comparison for shadow lookups (sampler2DShadow): the sample is 1 where `ref <op> depth`. */
export type SamplerCompare = 'none' | 'lequal' | 'gequal' | 'less' | 'greater';

export interface SamplerOptions {
  minFilter?: SamplerMinFilter;
  magFilter?: SamplerMagFilter;
  wrapS?: SamplerWrap;
  wrapT?: SamplerWrap;
  wrapR?: SamplerWrap;
  /** Maximum anisotropy (≥ 1); used where EXT_texture_filter_anisotropic exists, clamped to its maximum. */
  anisotropy?: number;
  compare?: SamplerCompare;
}

/**
 * A WebGL2 sampler object: how a texture unit filters and wraps, separate from the texture itself,
 * so one texture can be read with several samplings. Holds only its options, so it rebuilds from them.
 */
export class Sampler implements Restorable {
  readonly options: Readonly<Required<SamplerOptions>>;
  private readonly context: GLContext;
  private handle!: WebGLSampler;

  constructor(context: GLContext, options: SamplerOptions = {}) {
    const {
      minFilter = 'linear',
      magFilter = 'linear',
      wrapS = 'repeat',
      wrapT = 'repeat',
      wrapR = 'repeat',
      anisotropy = 1,
      compare = 'none',
    } = options;
    if (!(minFilter in minFilters))
      throw new Error(
        `gl: sampler minFilter "${minFilter}" is not one of ${Object.keys(minFilters).join(', ')}`,
      );
    if (magFilter !== 'nearest' && magFilter !== 'linear')
      throw new Error(`gl: sampler magFilter "${magFilter}" must be nearest or linear`);
    for (const [name, wrap] of [
      ['wrapS', wrapS],
      ['wrapT', wrapT],
      ['wrapR', wrapR],
    ] as const)
      if (!(wrap in wraps)) throw new Error(`gl: sampler ${name} "${wrap}" must be repeat, clamp or mirror`);
    if (!Number.isFinite(anisotropy) || anisotropy < 1)
      throw new Error(`gl: sampler anisotropy must be a number ≥ 1, got ${anisotropy}`);
    if (!(compare in compares))
      throw new Error(`gl: sampler compare "${compare}" is not one of ${Object.keys(compares).join(', ')}`);
    this.context = context;
    this.options = { minFilter, magFilter, wrapS, wrapT, wrapR, anisotropy, compare };
    this.restore();
    context.track(this);
  }

  get sampler(): WebGLSampler {
    return this.handle;
  }

  restore(): void {
    const gl = this.context.gl;
    const o = this.options;
    this.handle = gl.createSampler();
    gl.samplerParameteri(this.handle, gl.TEXTURE_MIN_FILTER, gl[minFilters[o.minFilter]]);
    gl.samplerParameteri(
      this.handle,
      gl.TEXTURE_MAG_FILTER,
      o.magFilter === 'linear' ? gl.LINEAR : gl.NEAREST,
    );
    gl.samplerParameteri(this.handle, gl.TEXTURE_WRAP_S, gl[wraps[o.wrapS]]);
    gl.samplerParameteri(this.handle, gl.TEXTURE_WRAP_T, gl[wraps[o.wrapT]]);
    gl.samplerParameteri(this.handle, gl.TEXTURE_WRAP_R, gl[wraps[o.wrapR]]);
    if (o.compare === 'none') gl.samplerParameteri(this.handle, gl.TEXTURE_COMPARE_MODE, gl.NONE);
    else {
      gl.samplerParameteri(this.handle, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE);
      gl.samplerParameteri(this.handle, gl.TEXTURE_COMPARE_FUNC, gl[compares[o.compare]]);
    }
    const anisotropic = gl.getExtension('EXT_texture_filter_anisotropic');
    if (anisotropic && o.anisotropy > 1) {
      const max = gl.getParameter(anisotropic.MAX_TEXTURE_MAX_ANISOTROPY_EXT) as number;
      gl.samplerParameterf(this.handle, anisotropic.TEXTURE_MAX_ANISOTROPY_EXT, Math.min(o.anisotropy, max));
    }
  }

  /** Makes texture unit `unit` sample with it (until `unbind`), whatever the bound texture's own
   * parameters. */
  bind(unit: number): void {
    this.context.state.bindSampler(unit, this.handle);
  }

  /** Gives texture unit `unit` back to its texture's own parameters. */
  unbind(unit: number): void {
    this.context.state.bindSampler(unit, null);
  }

  dispose(): void {
    this.context.gl.deleteSampler(this.handle);
    this.context.untrack(this);
  }
}

const minFilters = {
  nearest: 'NEAREST',
  linear: 'LINEAR',
  'nearest-mipmap-nearest': 'NEAREST_MIPMAP_NEAREST',
  'linear-mipmap-nearest': 'LINEAR_MIPMAP_NEAREST',
  'nearest-mipmap-linear': 'NEAREST_MIPMAP_LINEAR',
  'linear-mipmap-linear': 'LINEAR_MIPMAP_LINEAR',
} as const satisfies Record<SamplerMinFilter, keyof WebGL2RenderingContext>;

const wraps = {
  repeat: 'REPEAT',
  clamp: 'CLAMP_TO_EDGE',
  mirror: 'MIRRORED_REPEAT',
} as const satisfies Record<SamplerWrap, keyof WebGL2RenderingContext>;

const compares = {
  none: 'NONE',
  lequal: 'LEQUAL',
  gequal: 'GEQUAL',
  less: 'LESS',
  greater: 'GREATER',
} as const satisfies Record<SamplerCompare, keyof WebGL2RenderingContext>;
