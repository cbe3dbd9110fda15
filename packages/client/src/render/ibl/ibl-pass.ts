import type { GLContext, Restorable } from '../../gl/context';
import type { Framebuffer } from '../../gl/framebuffer';
import type { Program } from '../../gl/program';
import { Texture } from '../../gl/texture';
import { cubeFaceChunks, cubeFaceFramebuffers, drawCubeFaces } from '../cube-face-draw';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { SkyPass } from '../passes/sky-pass';
import prefilterFragment from '../shaders/ibl-prefilter.frag.glsl?raw';
import { litTextureUnits } from '../texture-units';
import { irradianceCoefficients, projectCube } from './spherical-harmonics';
import { brdfTable, brdfTableSize } from './split-sum';

/** Texels per side of the pre-filtered specular cube's base level (the sky is smooth). */
export const iblCubeSize = 32;
/** Its mip levels, 32² … 1²: level k holds roughness k / (levels − 1). */
export const iblLevels = 6;
/** GGX samples per texel of a rough level (the smooth level 0 takes the one direction it reflects). */
const prefilterSamples = 64;

/** The lit pass's texture units for the image-based light. */
const specularUnit = litTextureUnits.iblSpecular;
const brdfUnit = litTextureUnits.iblBrdf;

/**
 * Image-based lighting (chapter 7, environment mapping, beyond the book 7.7.4): the ambient light of
 * chapter 6's physically based materials (Cook–Torrance) taken from the sky's cube map instead of the
 * hemisphere term. When the sky changes (the hour; the sky pass rebuilds its cube only then), its CPU
 * faces are projected on nine spherical harmonics (the diffuse irradiance, ibl/spherical-harmonics.ts)
 * and the GPU pre-filters a specular cube, one roughness per mip level (ibl-prefilter.frag.glsl), one
 * level a frame after the first (amortised: the cars keep the previous hour's levels meanwhile); the
 * split-sum table of the BRDF (ibl/split-sum.ts) is computed once. The lit pass binds them (`bind`).
 */
export class IblPass implements Pass<{ camera: ViewRef }>, Restorable {
  readonly name = 'ibl';
  /** The frame's sky pass, when it has one (else the pass keeps its own sky cube). */
  sky: SkyPass | null = null;
  /** The mip levels drawn in the last frame (the figures and the tests). */
  lastLevels: number[] = [];
  /** How many times the sky's harmonics were projected (once per change of the sky, not per frame). */
  projections = 0;
  private readonly context: GLContext;
  private ownSky: SkyPass | null = null;
  private readonly specular: Texture;
  private readonly brdf: Texture;
  private readonly brdfTexels: Float32Array;
  private readonly faces: Framebuffer[][];
  private readonly irradiance = new Float32Array(27);
  /** The sky cube's rebuild count the light was made from (-1: none yet, or lost with the context). */
  private seenRebuild = -1;
  private seenSky: SkyPass | null = null;
  /** The next level to pre-filter; `iblLevels` when all are up to date. */
  private nextLevel = 0;
  private filled = false;

  constructor(context: GLContext) {
    this.context = context;
    // Drawing into the half-float cube's levels (the scene target enables it too).
    context.extension('EXT_color_buffer_float');
    this.specular = new Texture(context, {
      width: iblCubeSize,
      height: iblCubeSize,
      kind: 'cube',
      format: 'rgba16f',
      levels: iblLevels,
    });
    this.brdf = new Texture(context, { width: brdfTableSize, height: brdfTableSize, format: 'rgba16f' });
    const table = brdfTable();
    this.brdfTexels = new Float32Array(brdfTableSize * brdfTableSize * 4);
    for (let k = 0; k < brdfTableSize * brdfTableSize; k++) {
      this.brdfTexels[k * 4] = table[k * 2];
      this.brdfTexels[k * 4 + 1] = table[k * 2 + 1];
    }
    this.faces = Array.from({ length: iblLevels }, (_, level) =>
      cubeFaceFramebuffers(context, this.specular, level),
    );
    this.uploadBrdf();
    context.track(this);
  }

  /** After a context loss the textures come back empty: the table is uploaded and every level drawn again. */
  restore(): void {
    this.uploadBrdf();
    this.seenRebuild = -1;
    this.filled = false;
  }

  setup(b: PassBuilder) {
    return { camera: b.view('camera') };
  }

  execute(frame: Frame, { camera }: { camera: ViewRef }): void {
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "ibl" needs the frame\'s lights (FrameInput.lights)');
    const sky = this.skyPass();
    const cube = sky.skyCube(frame, camera.view.camera, lights);
    this.lastLevels = [];
    if (sky !== this.seenSky || sky.rebuilds !== this.seenRebuild) {
      // Another sky pass (the frame's, after start-up frames drawn with the light's own sky while the
      // sky loaded; an HDRI chosen): every level at once, as the first time, so `settled` comes in one
      // frame. The same sky at another hour keeps the amortised one level a frame.
      if (sky !== this.seenSky) this.filled = false;
      this.seenSky = sky;
      this.seenRebuild = sky.rebuilds;
      const texels = cube.texels;
      if (!texels) throw new Error('render: pass "ibl" found the sky cube without faces');
      // Under the horizon the ground hides the sky and sends back its own bounce: a uniform radiance
      // whose irradiance on a surface facing down is chapter 6's ground term (E = π L).
      const ground = lights.ambientGround.map((e) => e / Math.PI);
      this.irradiance.set(irradianceCoefficients(projectCube(texels, cube.size, ground)));
      this.projections++;
      this.nextLevel = 0;
    }
    if (this.nextLevel >= iblLevels) return;
    // The first time every level at once (nothing older to show); then one level a frame.
    const last = this.filled ? this.nextLevel + 1 : iblLevels;
    const program = useFullScreenProgram(frame, {
      name: 'ibl-prefilter',
      fragment: prefilterFragment,
      chunks: cubeFaceChunks,
    });
    cube.bind(0);
    program.setInt('uEnvironment', 0);
    for (let level = this.nextLevel; level < last; level++) {
      program.setFloat('uRoughness', level / (iblLevels - 1));
      program.setInt('uSamples', level === 0 ? 1 : prefilterSamples);
      drawCubeFaces(frame, program, this.faces[level]);
      this.lastLevels.push(level);
    }
    this.nextLevel = last;
    if (last === iblLevels) this.filled = true;
  }

  /**
   * True once every level is pre-filtered from the frame's sky (false from a change of the sky until
   * its last level is drawn, and while the frame's sky pass is not yet the one the light was made from).
   */
  settled(): boolean {
    return this.nextLevel >= iblLevels && this.seenSky === this.skyPass();
  }

  /** The irradiance harmonics (27 floats, RGB per coefficient, each times its band's cosine lobe). */
  get irradianceCoefficients(): Float32Array {
    return this.irradiance;
  }

  /** The light on a lit program (its IBL define on): the harmonics, the specular cube, the BRDF table. */
  bind(program: Program, worldFromView: Float32Array): void {
    program.setFloatArray('uIblIrradiance', this.irradiance, 3);
    this.specular.bind(specularUnit);
    program.setInt('uIblSpecular', specularUnit);
    this.brdf.bind(brdfUnit);
    program.setInt('uIblBrdf', brdfUnit);
    program.setFloat('uIblMaxLevel', iblLevels - 1);
    program.setMat3('uIblWorldFromView', worldFromView);
  }

  private uploadBrdf(): void {
    const gl = this.context.gl;
    this.brdf.bind(0);
    gl.texSubImage2D(
      gl.TEXTURE_2D,
      0,
      0,
      0,
      brdfTableSize,
      brdfTableSize,
      gl.RGBA,
      gl.FLOAT,
      this.brdfTexels,
    );
  }

  /** The frame's sky pass, or one of the pass's own (its cube only; it draws no background). */
  private skyPass(): SkyPass {
    if (this.sky) return this.sky;
    this.ownSky ??= new SkyPass(this.context);
    return this.ownSky;
  }
}
