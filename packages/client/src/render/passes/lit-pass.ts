import type { Material } from '@nvmc/scene';
import { mat3, type mat4 } from 'gl-matrix';
import type { GLContext } from '../../gl/context';
import { DataTexture } from '../../gl/data-texture';
import { blendModes, type PipelineState } from '../../gl/gl-state';
import type { Program } from '../../gl/program';
import { Texture } from '../../gl/texture';
import type { Settings } from '../../settings/settings';
import { isPaint } from '../car-paint';
import { drawBatch } from '../draw-batch';
import type {
  CameraMatrices,
  DrawBatch,
  DrawItem,
  Frame,
  FrameSetup,
  Pass,
  PassBuilder,
  View,
} from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import type { IblPass } from '../ibl/ibl-pass';
import { brdfDefine } from '../lighting/brdf-models';
import { litBaseColor } from '../lighting/colour-space';
import {
  type FrameLights,
  floatsPerPointLight,
  maxAreaLights,
  maxSpotLights,
} from '../lighting/frame-lights';
import { headlightPattern, headlightPatternSize } from '../lighting/headlight-pattern';
import { binLights, type LightTiles, tileTextureWidth } from '../lighting/light-tiles';
import {
  LightsBlock,
  lightsBlockBinding,
  lightsBlockName,
  maxProjectedSpots,
} from '../lighting/lights-block';
import {
  MaterialBlock,
  type MaterialValues,
  materialBlockBinding,
  materialBlockName,
} from '../lighting/material-block';
import { brdfOfItem } from '../lighting/material-class';
import { spotProjectors } from '../lighting/spot-projectors';
import { MotionHistory, maxPreviousModels } from '../post/motion-history';
import {
  ambientLocation,
  type SceneBuffers,
  sceneBuffers,
  sceneClears,
  sceneTargetWith,
} from '../post/scene-buffers';
import type { EnvironmentBinding, EnvironmentPass } from '../reflections/environment-pass';
import litFragmentShader from '../shaders/lit.frag.glsl?raw';
import litVertexShader from '../shaders/lit.vert.glsl?raw';
import type { ShadowSource, StencilShadowSource } from '../shadows/shadow-source';
import { litTextureUnits } from '../texture-units';
import type { SurfaceTextures } from '../texturing/surface-textures';
import type { DeferredPass } from './deferred-pass';
import type { LtcTablePass } from './ltc-table-pass';

/** Chapter 7's texturing for the lit pass: the textures and the lit shaders with its hooks in. */
export interface LitTexturing {
  textures: SurfaceTextures;
  vertex: string;
  fragment: string;
}

/**
 * The scene's linear radiance before tone mapping (book chapter 6 lights in display space; we light in
 * linear units into half floats, so a lamp's pool may be brighter than white until tone mapping): the
 * frame graph falls back to rgba8 where half floats cannot be drawn into.
 */
export const sceneTarget: TargetDescription = {
  colors: ['rgba16f'],
  depth: 'depth24-stencil8',
  filter: 'nearest',
};

/** Pixels per side of a tile of the tiled light lists. */
export const lightTileSize = 16;

/**
 * The lit scene (book chapter 6, clients 6.0–6.3 and the Cook-Torrance client): every item drawn with
 * its material under the frame's lights — the sun (or the moon), the sky's ambient, every street lamp and
 * area-light sample as a point light binned per screen tile, the headlights as spotlights — with the
 * reflection model (`brdf`) and shading frequency (`shading`) of the settings, into the `scene` target,
 * which it creates and clears to the sky.
 */
export class LitPass implements Pass<LitResources> {
  readonly name = 'lit';
  private readonly lightTexture: DataTexture;
  private readonly tileTexture: DataTexture;
  private tiles: LightTiles | null = null;
  /** The programs given this frame's lights so far. */
  private readonly lit = new Set<Program>();
  /**
   * The programs of the batches drawn since `drawBatches` began, by what varies from batch to batch
   * (`batchVariant`): the other defines hold for the whole call, so the 28 of a variant are put together
   * and looked up (`ProgramCache.get` sorts and joins them) once per variant, not once per draw.
   */
  private readonly programsOfCall = new Map<number, Program>();
  /**
   * The other views' programs (the mirror, the cube's faces: drawView), by variant, for the whole frame
   * `viewsFrame`: those views all draw with the same defines (no shadows, no reflections, no screen
   * buffers, no tiles), so each variant is looked up once a frame however many views draw it.
   */
  private readonly programsOfViews = new Map<number, Program>();
  private viewsFrame: Frame | null = null;
  /** The batches of the view being drawn, opaque and see-through (splitBatches), and the latter's depths. */
  private readonly opaque: DrawBatch[] = [];
  private readonly blended: DrawBatch[] = [];
  private readonly blendedDepths: number[] = [];
  /** The map the batches being drawn take their programs from (one of the two above). */
  private programsInUse = this.programsOfCall;
  private readonly polygonOffset: [number, number] = [1, 1];
  /** The draw's pipeline state and material colours, filled in place (no allocation per draw). */
  private readonly pipeline: PipelineState = {};
  private readonly drawOffset: [number, number] = [1, 1];
  private readonly emission: [number, number, number] = [0, 0, 0];
  /** Each drawn item's material constants (the lit shaders' `Material` block), and the draw's values. */
  private readonly materialBlock: MaterialBlock;
  private readonly materialValues: MaterialValues = {
    baseColor: white,
    opacity: 1,
    emission: this.emission,
    roughness: 0,
    metalness: 0,
    specular: 0,
    reflectance: 0,
  };
  /** The programs whose `Material` block reads the block's binding point. */
  private readonly withMaterialBlock = new WeakSet<Program>();
  /** The view's lights (the lit shaders' `Lights` block), and the programs whose block reads it. */
  private readonly lightsBlock: LightsBlock;
  private readonly withLightsBlock = new WeakSet<Program>();
  /** The view's rotation and its inverse, filled in place when a program gets the frame's values. */
  private readonly viewRotation = mat3.create();
  private readonly worldFromView = mat3.create();
  /** The sun's shadow maps to sample (chapter 8), handed over by the frame plan; null: no shadows. */
  shadows: ShadowSource | null = null;
  /** The rectangle lights' table (`areaLights=ltc`), handed over by the frame plan; null: none. */
  ltc: LtcTablePass | null = null;
  /** The sun's shadow volumes (chapter 8, 8.5), handed over by the frame plan; null: none. With `shadows`
   * too (the `shadowCompare` split screen), the maps shade the left half and the volumes the right. */
  volumes: StencilShadowSource | null = null;
  /** The headlights' and lamps' shadow maps (chapter 8), handed over by the frame plan; null: none. */
  localShadows: ShadowSource | null = null;
  /** This frame's headlight and lamp maps as the pass reads them, while it draws the camera's view. */
  private localShadowing: { source: ShadowSource; reads: unknown } | null = null;
  /** This frame's shadow maps as the pass reads them, while it draws (null: drawn without shadows). */
  private shadowing: { source: ShadowSource; reads: unknown } | null = null;

  /** The environment the cars reflect (chapter 7, book 7.7.4), handed over by the frame plan; null: none. */
  environment: EnvironmentPass | null = null;
  /** This frame's environment while the pass draws the camera's view (null: no reflections). */
  private reflecting: EnvironmentBinding | null = null;

  /** Each spotlight's projector this frame (16 floats a spot) and the headlights' pattern (7.7.5). */
  private readonly projectors = new Float32Array(maxProjectedSpots * 16);
  private headlightPattern: Texture | null = null;

  /** The sky's image-based light (chapter 7, `ibl`), handed over by the frame plan; null: the hemisphere. */
  ibl: IblPass | null = null;

  /** Chapter 7's textures, when this pass was made with them (the `textures` setting draws with them). */
  private readonly texturing: LitTexturing | null;
  /** This frame's texturing while the pass draws (null: the `textures` setting is off). */
  private frameTexturing: LitTexturing | null = null;

  /** Chapter 10's deferred shading (`deferred`, passes/deferred-pass.ts), handed over by the frame plan;
   * null: forward. */
  deferred: DeferredPass | null = null;
  /** Why this frame is forward although `deferred` is on (state().render.deferred), null otherwise. */
  forwardBecause: string | null = null;

  /** The screen-space buffers written this frame (chapter 10), and the matrices the velocity needs. */
  private buffers: SceneBuffers = { normals: false, velocity: false };
  readonly motion = new MotionHistory();

  private readonly context: GLContext;

  constructor(context: GLContext, texturing: LitTexturing | null = null) {
    this.context = context;
    this.texturing = texturing;
    this.lightTexture = new DataTexture(context, { format: 'rgba32f', width: tileTextureWidth });
    this.tileTexture = new DataTexture(context, { format: 'r32f', width: tileTextureWidth });
    this.materialBlock = new MaterialBlock(context);
    this.lightsBlock = new LightsBlock(context);
  }

  /** The last frame's tiles (how many light references they hold, for the figures). */
  get lastTiles(): LightTiles | null {
    return this.tiles;
  }

  setup(b: PassBuilder, frame: FrameSetup) {
    const sky = frame.lights?.sky ?? [0, 0, 0];
    // Chapter 10's normal and velocity buffers ride along as more colours when a step needs them
    // (render/post/scene-buffers.ts): no normal where nothing was drawn, no velocity written there.
    const buffers = sceneBuffers(frame.settings);
    const scene = b.create('scene', sceneTargetWith(sceneTarget, buffers), {
      color: [sky[0], sky[1], sky[2], 1],
      colors: sceneClears(buffers),
      depth: 1,
    });
    const shadows = this.shadows?.active ? this.shadows.declareReads(b, frame) : null;
    const local = this.localShadows?.active ? this.localShadows.declareReads(b, frame) : null;
    // The dynamic cube map and the sphere map are drawn earlier in the frame (the environment pass).
    if (this.environment && frame.settings.reflections === 'dynamic') b.read('environment.color');
    if (this.environment && frame.settings.reflections === 'spheremap') b.read('sphereMap.color');
    // Deferred shading's G-buffer, when it applies to this frame's settings (passes/deferred-pass.ts).
    this.forwardBecause = this.deferred
      ? this.deferred.forwardBecause(
          frame.settings,
          !!frame.split,
          this.volumes?.active === true,
          this.context.gl,
        )
      : null;
    const gbuffer = this.deferred && this.forwardBecause === null ? this.deferred.declare(b, buffers) : null;
    return { camera: b.view('camera'), shadows, local, scene, gbuffer };
  }

  execute(frame: Frame, { camera, shadows, local, scene, gbuffer }: LitResources): void {
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "lit" needs the frame\'s lights (FrameInput.lights)');
    const { settings } = frame;
    const view = camera.view;
    const tiled = settings.lightCulling === 'tiles' && settings.shading !== 'gouraud';
    this.buffers = sceneBuffers(settings);
    if (this.buffers.velocity)
      this.motion.advance(
        view.camera.viewProjection,
        view.batches.filter((b) => b.item.dynamic).map((b) => b.item),
      );
    // Shadows are looked up per pixel: Gouraud's lighting per vertex goes without.
    this.shadowing =
      shadows !== null && this.shadows && settings.shading !== 'gouraud'
        ? { source: this.shadows, reads: shadows }
        : null;
    this.localShadowing =
      local !== null && this.localShadows && settings.shading !== 'gouraud'
        ? { source: this.localShadows, reads: local }
        : null;
    this.frameTexturing = settings.textures ? this.texturing : null;
    this.reflecting =
      settings.reflections !== 'off' && settings.shading !== 'gouraud'
        ? (this.environment?.binding ?? null)
        : null;
    if (tiled) {
      this.tiles = binLights(
        lights.spheres,
        lights.pointCount,
        view.camera.projection,
        frame.width,
        frame.height,
        lightTileSize,
        this.tiles?.data ?? null,
      );
      this.tileTexture.upload(this.tiles.data, this.tiles.length);
    } else this.tiles = null;
    // The table's texture (rectangle lights) is uploaded on unit 0 by its pass; bound with the lights.
    this.writeLights(frame, lights);

    const gl = frame.context.gl;
    this.lit.clear();
    // The lab's split screen (`labSplit`): the left half with one model, the right with another; the
    // race's `shadowCompare`: the left half with the shadow maps, the right with the shadow volumes.
    const half = Math.floor(frame.width / 2);
    const left: [number, number, number, number] = [0, 0, half, frame.height];
    const right: [number, number, number, number] = [half, 0, frame.width - half, frame.height];
    const mapped = this.shadowing;
    const volumes = this.volumes?.active && settings.shading !== 'gouraud' ? this.volumes : null;
    const halves: {
      brdf: Settings['brdf'] | 'classes' | null;
      scissor: [number, number, number, number] | null;
      volumes: StencilShadowSource | null;
    }[] = frame.split
      ? [
          { brdf: frame.split[0], scissor: left, volumes: null },
          { brdf: frame.split[1], scissor: right, volumes: null },
        ]
      : volumes && mapped
        ? [
            { brdf: null, scissor: left, volumes: null },
            { brdf: null, scissor: right, volumes },
          ]
        : [{ brdf: null, scissor: null, volumes }];
    if (gbuffer && this.deferred) {
      this.drawDeferred(frame, view, lights, tiled, this.deferred, gbuffer, scene);
      halves.length = 0;
    }
    for (const { brdf, scissor, volumes: counted } of halves) {
      if (scissor) {
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(...scissor);
      }
      this.drawBatches(frame, view, lights, { brdf, tiled, frontFace: 'ccw' }, counted, mapped);
      if (scissor) gl.disable(gl.SCISSOR_TEST);
    }
    this.shadowing = mapped;
    this.shadowing?.source.release(frame, this.shadowing.reads);
    this.shadowing = null;
    this.localShadowing?.source.release(frame, this.localShadowing.reads);
    this.localShadowing = null;
    this.frameTexturing?.textures.endFrame();
    this.frameTexturing = null;
    this.reflecting = null;
  }

  /**
   * The scene of another view drawn with this pass's programs and textures into whatever target is
   * bound (the rear mirror, a face of the car's cube map: book 7.6 and 7.7.4.1), with its own lights
   * (`lightsInView`), no shadows and no light tiles; `frontFace` 'cw' under a mirroring view, whose
   * reflection turns every triangle's winding round.
   */
  drawView(frame: Frame, view: View, lights: FrameLights, frontFace: 'ccw' | 'cw'): void {
    this.lit.clear();
    // Another view's target has one colour: no normal or velocity buffer (and the motion history
    // belongs to the camera's view alone).
    const buffers = this.buffers;
    this.buffers = { normals: false, velocity: false };
    this.shadowing = null;
    this.localShadowing = null;
    // Without reflections: a cube face must not sample the cube it is drawn into.
    this.reflecting = null;
    this.frameTexturing = frame.settings.textures ? this.texturing : null;
    this.writeLights(frame, lights);
    if (this.viewsFrame !== frame) {
      this.viewsFrame = frame;
      this.programsOfViews.clear();
    }
    this.drawBatches(
      frame,
      view,
      lights,
      { brdf: null, tiled: false, frontFace },
      null,
      null,
      this.programsOfViews,
    );
    this.frameTexturing?.textures.endFrame();
    this.frameTexturing = null;
    // The camera's programs get their own lights again the next time the main view draws.
    this.lit.clear();
    this.buffers = buffers;
  }

  /**
   * Deferred shading (chapter 10): the opaque batches' surfaces into the G-buffer (the lit programs with
   * GBUFFER, each pixel's reflection model in the stencil), its depth copied into the scene, every light
   * in a full-screen pass per model, then the glass forward over it as the forward frame draws it.
   */
  private drawDeferred(
    frame: Frame,
    view: View,
    lights: FrameLights,
    tiled: boolean,
    deferred: DeferredPass,
    gbuffer: TargetRef,
    scene: TargetRef,
  ): void {
    this.programsOfCall.clear();
    this.programsInUse = this.programsOfCall;
    const { opaque, blended } = this;
    splitBatches(view, opaque, blended, this.blendedDepths);
    const options = { brdf: null, tiled, frontFace: 'ccw' } as const;
    const [mapped, local] = [this.shadowing, this.localShadowing];
    // The surfaces need no light: their programs go without the shadow receivers.
    this.shadowing = null;
    this.localShadowing = null;
    gbuffer.target.bind();
    const brdfs = new Set<number>();
    for (const batch of opaque)
      brdfs.add(this.drawBatch(frame, view.camera, lights, batch, options, 'gbuffer'));
    this.shadowing = mapped;
    this.localShadowing = local;
    deferred.copyIntoScene(frame, gbuffer, scene, this.buffers);
    for (const brdf of brdfs) {
      const program = frame.programs.get({
        name: 'deferred-light',
        vertex: deferred.vertex,
        fragment: [deferred.fragment, local?.source.receiverShader, mapped?.source.receiverShader]
          .filter((part) => part !== undefined)
          .join(''),
        defines: { ...this.lightDefines(frame, lights, tiled), BRDF: brdf },
      });
      program.use();
      if (!this.lit.has(program)) {
        this.setLights(program, frame, view.camera, lights, tiled);
        mapped?.source.bind(program, frame, mapped.reads);
        local?.source.bind(program, frame, local.reads);
        this.lit.add(program);
      }
      deferred.bindGBuffer(frame, program, gbuffer, this.buffers);
      deferred.drawLights(frame, brdf);
    }
    deferred.finish(frame, scene);
    for (const batch of blended) this.drawBatch(frame, view.camera, lights, batch, options, 'blended');
  }

  /** The defines of the frame's lights, the same for every item (and deferred shading's light pass). */
  private lightDefines(frame: Frame, lights: FrameLights, tiled: boolean) {
    const { settings } = frame;
    const { normals, ambient } = this.buffers;
    return {
      ...this.shadowing?.source.defines(frame),
      ...this.localShadowing?.source.defines(frame),
      TILED: tiled,
      BOOK_ATTENUATION: lights.bookAttenuation,
      MAX_SPOTS: maxSpotLights,
      AREA_LTC: this.ltc !== null && settings.areaLights === 'ltc',
      PROJECTIVE_HEADLIGHTS: settings.projectiveHeadlights && settings.shading !== 'gouraud',
      MAX_PROJECTED: maxProjectedSpots,
      IBL: this.ibl !== null && settings.ibl && settings.shading !== 'gouraud',
      MAX_AREA_LIGHTS: maxAreaLights,
      NORMAL_BUFFER: normals,
      // SSAO's share of the light to darken (chapter 10), at the location after the others.
      AMBIENT_BUFFER: ambient ? ambientLocation(this.buffers) : false,
    };
  }

  /** Opaque first, then what is see-through (glass) back to front over it, without writing depth. */
  private drawBatches(
    frame: Frame,
    view: View,
    lights: FrameLights,
    options: { brdf: Settings['brdf'] | 'classes' | null; tiled: boolean; frontFace: 'ccw' | 'cw' },
    /** The sun's shadow volumes to count for these batches (8.5), and the shadow maps otherwise. */
    volumes: StencilShadowSource | null = null,
    mapped: { source: ShadowSource; reads: unknown } | null = this.shadowing,
    /** Where the programs of the batches' variants are kept: this call's alone unless given. */
    programs: Map<number, Program> | null = null,
  ): void {
    if (programs) this.programsInUse = programs;
    else {
      this.programsOfCall.clear();
      this.programsInUse = this.programsOfCall;
    }
    const { opaque, blended } = this;
    splitBatches(view, opaque, blended, this.blendedDepths);
    // With volumes: the scene without the sun, the volumes counted, the sun added where none covers it
    // (8.5); see-through surfaces after, lit by the sun unshadowed (they are not in the stencil's count).
    this.shadowing = volumes ? { source: volumes, reads: null } : mapped;
    for (const batch of opaque) this.drawBatch(frame, view.camera, lights, batch, options, 'opaque');
    if (volumes) {
      volumes.drawVolumes(frame, view.camera);
      this.shadowing = null;
      // The sun's share is added to the radiance alone: blended into the normal, velocity and ambient
      // attachments too it would count every surface twice (their values are not light).
      const colours = sceneTargetWith(sceneTarget, this.buffers).colors?.length ?? 1;
      drawIntoFirstColour(frame.context.gl, colours);
      for (const batch of opaque) this.drawBatch(frame, view.camera, lights, batch, options, 'sun');
      drawIntoEveryColour(frame.context.gl, colours);
    }
    for (const batch of blended) this.drawBatch(frame, view.camera, lights, batch, options, 'blended');
  }

  /**
   * One batch with its material's reflection model (the material's own `brdf`, else its class's setting,
   * else `brdf`, material-class.ts;
   * the split screen's half overrides both), the program's lights set the first time it is used.
   */
  private drawBatch(
    frame: Frame,
    camera: CameraMatrices,
    lights: FrameLights,
    batch: DrawBatch,
    {
      brdf: splitBrdf,
      tiled,
      frontFace,
    }: { brdf: Settings['brdf'] | 'classes' | null; tiled: boolean; frontFace: 'ccw' | 'cw' },
    /** `sun`: the sun's share alone, added where the stencil holds 0 (after shadow volumes, 8.5);
     * `gbuffer`: the surface into deferred shading's G-buffer (bound), its reflection model in the stencil. */
    step: 'opaque' | 'blended' | 'sun' | 'gbuffer',
  ): number {
    const blended = step === 'blended';
    const sun = step === 'sun';
    const surface = step === 'gbuffer';
    const { settings } = frame;
    const m = batch.item.material;
    const brdf = splitBrdf === null || splitBrdf === 'classes' ? brdfOfItem(batch.item, settings) : splitBrdf;
    const shadowing = this.shadowing;
    const local = this.localShadowing;
    const texturing = this.frameTexturing;
    const litFragment = texturing?.fragment ?? litFragmentShader;
    const fragment = local ? litFragment + local.source.receiverShader : litFragment;
    const { velocity } = this.buffers;
    const normals = this.buffers.normals || surface;
    const ambient = this.buffers.ambient === true && !surface;
    // While velocities are written each moving copy has its own last matrix: instanced, read from a
    // uniform array (at most maxPreviousModels copies; more are drawn one by one, as every item is
    // without instancing, its last matrix set with its own).
    const moving = velocity && batch.item.dynamic === true;
    const oneByOne = velocity && (!settings.instancing || (moving && batch.count > maxPreviousModels));
    const instanced = settings.instancing && !oneByOne;
    // Chapter 11's radiosity bake: its meshes carry the baked light as vertex colours (radiosity-bake.ts);
    // lit per pixel, it replaces the hemisphere ambient, or with the radiosity view is all that shows.
    const baked =
      settings.radiosity && settings.shading !== 'gouraud' && batch.item.mesh.layout.includes('colors');
    // Chapter 7's 3D detail noise on the ground (book 7.10): its own variant of the textured program.
    const detailNoise = texturing !== null && settings.detailNoise && texturing.textures.takesDetailNoise(m);
    // Exercise 8.6.2 #2's glass panel: its picture's coverage in the panel's alpha.
    const coverage = batch.item.coverage !== undefined;
    const variant = batchVariant(brdfDefine[brdf], step, instanced, baked, coverage, detailNoise);
    let program = this.programsInUse.get(variant);
    if (!program) {
      program = frame.programs.get({
        name: texturing ? 'lit.textured' : 'lit',
        vertex: texturing?.vertex ?? litVertexShader,
        fragment: shadowing ? fragment + shadowing.source.receiverShader : fragment,
        defines: {
          ...this.lightDefines(frame, lights, tiled),
          TEXTURED: texturing !== null,
          REFLECTIONS: this.reflecting !== null,
          SPHERE_MAP: this.reflecting?.mode === 'sphere',
          AFFINE: texturing !== null && !settings.perspectiveCorrect,
          MIP_LEVELS: texturing !== null && settings.filtering === 'levels',
          DETAIL_NOISE: detailNoise,
          // Chapter 9's relief mapping, a variant of the textured surface hooks (texturing.frag.glsl).
          RELIEF: texturing !== null && settings.reliefMapping !== 'off',
          RELIEF_PARALLAX: texturing !== null && settings.reliefMapping === 'parallax',
          RELIEF_POM: texturing !== null && settings.reliefMapping === 'pom',
          INSTANCED: instanced,
          BRDF: brdfDefine[brdf],
          FLAT: settings.shading === 'flat',
          GOURAUD: settings.shading === 'gouraud',
          SUN_ONLY: sun,
          TOON: settings.toon && settings.shading !== 'gouraud',
          NORMAL_BUFFER: normals,
          VELOCITY_BUFFER: velocity,
          MAX_PREVIOUS_MODELS: velocity && instanced ? maxPreviousModels : false,
          BAKED_LIGHT: baked,
          COVERAGE: coverage,
          RADIOSITY_VIEW: baked && settings.radiosityView,
          // SSAO's share of the light to darken (chapter 10), at the location after the others.
          AMBIENT_BUFFER: ambient ? ambientLocation(this.buffers) : false,
          GBUFFER: surface && this.deferred ? this.deferred.emissionLocation(this.buffers) : false,
          GBUFFER_POSITION:
            surface && this.deferred ? this.deferred.emissionLocation(this.buffers) + 1 : false,
        },
      });
      this.programsInUse.set(variant, program);
    }
    program.use();
    if (!this.withMaterialBlock.has(program)) {
      program.bindBlock(materialBlockName, materialBlockBinding);
      this.withMaterialBlock.add(program);
    }
    // Uniforms belong to a program: each variant used this frame gets the lights once.
    if (!this.lit.has(program)) {
      this.setLights(program, frame, camera, lights, tiled);
      shadowing?.source.bind(program, frame, shadowing.reads);
      local?.source.bind(program, frame, local.reads);
      texturing?.textures.beginFrame(
        program,
        settings.filtering,
        mat3.fromMat4(this.viewRotation, camera.view as mat4) as Float32Array,
      );
      if (this.reflecting) {
        this.reflecting.bind(environmentUnit);
        program.setInt(this.reflecting.mode === 'cube' ? 'uEnvironment' : 'uSphereMap', environmentUnit);
        const worldFromView = mat3.transpose(
          this.worldFromView,
          mat3.fromMat4(this.viewRotation, camera.view as mat4),
        );
        program.setMat3('uWorldFromView', worldFromView as Float32Array);
      }
      this.lit.add(program);
    }
    const bias = batch.item.depthBias ?? 1;
    const pipeline = this.pipeline;
    pipeline.depthTest = settings.depthTest;
    pipeline.depthWrite = step === 'opaque' || surface;
    // The sun's pass draws the same surfaces again, with the same offset: equal depths pass.
    pipeline.depthFunc = sun ? 'lequal' : 'less';
    pipeline.cullFace = settings.backFaceCulling && !blended ? 'back' : 'none';
    pipeline.frontFace = frontFace;
    this.drawOffset[0] = this.polygonOffset[0] * bias;
    this.drawOffset[1] = this.polygonOffset[1] * bias;
    pipeline.polygonOffset = this.drawOffset;
    pipeline.blend = blended ? blendModes.over : sun ? blendModes.additive : null;
    pipeline.stencil = sun
      ? sunStencil
      : surface && this.deferred
        ? { mode: 'write', ref: this.deferred.stencilOf(brdfDefine[brdf]) }
        : null;
    frame.context.state.applyPipeline(pipeline);
    // The lamps' heads glow brighter at night, when they are on (the cars' lamps keep the emission their
    // model gives them: a tail light's red would wash out to pink).
    const glow = settings.displaySpace ? 1 : 1 + 3 * lights.night;
    const k = batch.item.group === 'treesAndLamps' ? glow : 1;
    const textured =
      texturing?.textures.bindMaterial(
        program,
        m,
        lights.night,
        settings.normalMap,
        settings.reliefMapping,
        settings.occlusionMap,
        detailNoise,
      ) ?? false;
    // Lit per vertex, a textured surface is lit white and the texture modulates the light.
    const gouraud = settings.shading === 'gouraud';
    if (batch.item.coverage) {
      batch.item.coverage.bind(coverageUnit);
      program.setInt('uCoverage', coverageUnit);
    }
    // The material's constants in its item's slot of the uniform block (one bind per draw): the same in
    // every view, so the mirror's and the cube's draws bind the slots the camera's wrote.
    const values = this.materialValues;
    values.baseColor = textured && gouraud ? white : litBaseColor(m, settings.displaySpace);
    values.opacity = blended ? (m.opacity ?? 1) : 1;
    values.roughness = m.roughness;
    values.metalness = m.metalness;
    values.specular = m.specular;
    this.emission[0] = m.emission[0] * k;
    this.emission[1] = m.emission[1] * k;
    this.emission[2] = m.emission[2] * k;
    values.reflectance = reflectance(batch.item);
    this.materialBlock.use(batch.item, values);
    // The 1-bit sun map's casters, the cars (shadow-map-pass.ts, `oneBitCaster`), receive none from it.
    if (shadowing && settings.shadowPacking === '1bit')
      program.setFloat('uShadowReceiver', batch.item.group === 'cars' ? 0 : 1);
    if (velocity) program.setMat4('uPreviousViewProjection', this.motion.cameraBefore);
    if (velocity && instanced) {
      program.setInt('uPreviousCount', moving ? batch.count : 0);
      if (moving)
        program.setMat4Array(
          'uPreviousModels',
          this.motion.previousModels(batch.item, batch.matrices, batch.count),
        );
    }
    if (oneByOne) this.drawMoving(program, batch);
    else drawBatch(program, batch, 'triangles', instanced);
    return brdfDefine[brdf];
  }

  /** A moving item's copies one by one, each with its model matrix and the one it had last frame. */
  private drawMoving(program: Program, batch: DrawBatch): void {
    const mesh = batch.item.mesh;
    const vertexArray = mesh.plain.triangles;
    if (batch.count === 0 || !vertexArray) return;
    vertexArray.bind();
    const state = program.context.state;
    for (let i = 0; i < batch.count; i++) {
      program.setMat4('uModelMatrix', batch.matrices.subarray(i * 16, i * 16 + 16));
      program.setMat4('uPreviousModelMatrix', this.motion.previousOf(batch.item, batch.matrices, i * 16));
      state.drawElements(state.gl.TRIANGLES, mesh.triangleIndexCount, mesh.indexType);
    }
  }

  /**
   * A view's lights into the light texture and the Lights block, before the view draws: once per view
   * for every program (chapter 7's exercise 7.7.5 adds each projected spotlight's view-projection).
   */
  private writeLights(frame: Frame, lights: FrameLights): void {
    this.lightTexture.upload(lights.points, Math.max(1, lights.pointCount) * floatsPerPointLight);
    const projected = frame.settings.projectiveHeadlights && frame.settings.shading !== 'gouraud';
    if (projected)
      spotProjectors(
        lights.spots.position,
        lights.spots.axis,
        Math.min(lights.spots.count, maxProjectedSpots),
        lights.up,
        this.projectors,
      );
    this.lightsBlock.write(lights, projected ? this.projectors : null);
  }

  /** The frame's lights on a program (uniforms are per program: each variant gets them). */
  private setLights(
    program: Program,
    frame: Frame,
    camera: CameraMatrices,
    lights: FrameLights,
    tiled: boolean,
  ): void {
    // Uploading binds unit 0: each texture is bound to its unit here, after both uploads (both stay
    // bound for the rest of the pass: nothing else binds a texture).
    this.lightTexture.bind(0);
    program.setInt('uPointLights', 0);
    if (!this.withLightsBlock.has(program)) {
      program.bindBlock(lightsBlockName, lightsBlockBinding);
      this.withLightsBlock.add(program);
    }
    if (tiled && this.tiles) {
      this.tileTexture.bindForSampling(1);
      program.setInt('uLightTiles', 1);
      program.setInt('uTileSize', lightTileSize);
      program.setInt('uTileColumns', this.tiles.columns);
    }
    // The view's lights themselves are in the Lights block (writeLights, once per view).
    if (frame.settings.projectiveHeadlights && frame.settings.shading !== 'gouraud') {
      this.headlightPattern ??= new Texture(frame.context, {
        width: headlightPatternSize,
        height: headlightPatternSize,
        data: headlightPattern(),
      });
      this.headlightPattern.bind(headlightPatternUnit);
      program.setInt('uHeadlightPattern', headlightPatternUnit);
    }
    if (this.ltc && frame.settings.areaLights === 'ltc') {
      this.ltc.bind(this.ltc.unit);
      program.setInt('uLtcTable', this.ltc.unit);
      program.setInt('uLtcSize', this.ltc.table.size);
      program.setFloatArray('uAreaCorners', lights.areas.corners, 3);
      program.setFloatArray('uAreaSide', lights.areas.side, 4);
      program.setFloatArray('uAreaRadiance', lights.areas.radiance, 3);
      program.setInt('uAreaCount', lights.areas.count);
    }
    if (this.ibl && frame.settings.ibl && frame.settings.shading !== 'gouraud')
      this.ibl.bind(
        program,
        mat3.transpose(
          this.worldFromView,
          mat3.fromMat4(this.viewRotation, camera.view as mat4),
        ) as Float32Array,
      );
    program.setMat4('uViewMatrix', camera.view as Float32Array);
    program.setMat4('uProjectionMatrix', camera.projection as Float32Array);
  }
}

/** What a batch's program varies by within one `drawBatches` call, as one number: the reflection model
 * (0–5), the step, instancing, the baked light, the glass panel's coverage and the ground's detail noise. */
function batchVariant(
  brdf: number,
  step: 'opaque' | 'blended' | 'sun' | 'gbuffer',
  instanced: boolean,
  baked: boolean,
  coverage: boolean,
  detailNoise: boolean,
) {
  const stepIndex = step === 'opaque' ? 0 : step === 'blended' ? 1 : step === 'sun' ? 2 : 3;
  const flags =
    (instanced ? 1 : 0) + 2 * (baked ? 1 : 0) + 4 * (coverage ? 1 : 0) + 8 * (detailNoise ? 1 : 0);
  return brdf + 8 * (stepIndex + 4 * flags);
}

/** The sun's step draws where no shadow volume counted (8.5). */
const sunStencil = { mode: 'equal', ref: 0 } as const;
const white = [1, 1, 1] as const;

const headlightPatternUnit = litTextureUnits.headlightPattern;
const coverageUnit = litTextureUnits.glassPanelPicture;
const environmentUnit = litTextureUnits.environment;

/**
 * How much of the environment a surface reflects head-on (Schlick's F0; more at grazing angles): the cars'
 * paint under its clear coat and their windows (book 7.7.4 reflects on the whole car), nothing else.
 */
export function reflectance(item: DrawItem): number {
  if (item.group !== 'cars') return 0;
  if (isPaint(item.material.name)) return 0.12;
  return isBlended(item.material) || /glass|window/i.test(item.material.name) ? 0.08 : 0;
}

/** Fragment outputs past the first colour attachment go nowhere (the bound framebuffer's draw buffers). */
function drawIntoFirstColour(gl: WebGL2RenderingContext, colours: number): void {
  gl.drawBuffers(Array.from({ length: colours }, (_, i) => (i === 0 ? gl.COLOR_ATTACHMENT0 : gl.NONE)));
}

/** Every colour attachment of the bound framebuffer drawn into again, as its target attached them. */
function drawIntoEveryColour(gl: WebGL2RenderingContext, colours: number): void {
  gl.drawBuffers(Array.from({ length: colours }, (_, i) => gl.COLOR_ATTACHMENT0 + i));
}

/** What the lit pass's setup hands its execute. */
interface LitResources {
  camera: ViewRef;
  shadows: unknown;
  local: unknown;
  scene: TargetRef;
  /** Deferred shading's G-buffer this frame, null when the frame is forward. */
  gbuffer: TargetRef | null;
}

/**
 * A view's batches with copies to draw, into `opaque` and `blended` (emptied first; the lit pass's own
 * arrays, so a view allocates none): the see-through ones back to front by `depths` (insertion keeps
 * equal depths in the view's order).
 */
function splitBatches(view: View, opaque: DrawBatch[], blended: DrawBatch[], depths: number[]): void {
  opaque.length = 0;
  blended.length = 0;
  depths.length = 0;
  for (const batch of view.batches) {
    if (batch.count === 0) continue;
    if (!isBlended(batch.item.material)) {
      opaque.push(batch);
      continue;
    }
    const depth = viewDepth(view.camera.view, batch.matrices);
    let i = blended.length;
    for (; i > 0 && depths[i - 1] > depth; i--) {
      blended[i] = blended[i - 1];
      depths[i] = depths[i - 1];
    }
    blended[i] = batch;
    depths[i] = depth;
  }
}

/** Glass and whatever else the model says is see-through: blended over the opaque scene. */
function isBlended(material: Material): boolean {
  return material.alphaMode === 'blend' && (material.opacity ?? 1) < 1;
}

/** The eye's distance to a batch (its first instance's origin), for drawing see-through ones back to front. */
function viewDepth(view: ArrayLike<number>, matrices: Float32Array): number {
  const x = matrices[12];
  const y = matrices[13];
  const z = matrices[14];
  return view[2] * x + view[6] * y + view[10] * z + view[14];
}
