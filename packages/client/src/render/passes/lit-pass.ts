import type { Material } from '@nvmc/scene';
import type { GLContext } from '../../gl/context';
import { DataTexture } from '../../gl/data-texture';
import { blendModes } from '../../gl/gl-state';
import type { Program } from '../../gl/program';
import type { Settings } from '../../settings/settings';
import { drawBatch } from '../draw-batch';
import type { CameraMatrices, DrawBatch, Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { brdfDefine } from '../lighting/brdf-models';
import { litBaseColor } from '../lighting/colour-space';
import { type FrameLights, floatsPerPointLight, maxSpotLights } from '../lighting/frame-lights';
import { binLights, type LightTiles, tileTextureWidth } from '../lighting/light-tiles';
import litFragmentShader from '../shaders/lit.frag.glsl?raw';
import litVertexShader from '../shaders/lit.vert.glsl?raw';
import type { ShadowSource, StencilShadowSource } from '../shadows/shadow-source';
import type { SurfaceTextures } from '../texturing/surface-textures';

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
export class LitPass implements Pass<{ camera: ViewRef; shadows: unknown }> {
  readonly name = 'lit';
  private readonly lightTexture: DataTexture;
  private readonly tileTexture: DataTexture;
  private tiles: LightTiles | null = null;
  /** The programs given this frame's lights so far. */
  private readonly lit = new Set<Program>();
  private readonly polygonOffset: [number, number] = [1, 1];
  /** The sun's shadow maps to sample (chapter 8), handed over by the frame plan; null: no shadows. */
  shadows: ShadowSource | null = null;
  /** The sun's shadow volumes (chapter 8, 8.5), handed over by the frame plan; null: none. With `shadows`
   * too (the `shadowCompare` split screen), the maps shade the left half and the volumes the right. */
  volumes: StencilShadowSource | null = null;
  /** This frame's shadow maps as the pass reads them, while it draws (null: drawn without shadows). */
  private shadowing: { source: ShadowSource; reads: unknown } | null = null;

  /** Chapter 7's textures, when this pass was made with them (the `textures` setting draws with them). */
  private readonly texturing: LitTexturing | null;
  /** This frame's texturing while the pass draws (null: the `textures` setting is off). */
  private frameTexturing: LitTexturing | null = null;

  constructor(context: GLContext, texturing: LitTexturing | null = null) {
    this.texturing = texturing;
    this.lightTexture = new DataTexture(context, { format: 'rgba32f', width: tileTextureWidth });
    this.tileTexture = new DataTexture(context, { format: 'r32f', width: tileTextureWidth });
  }

  /** The last frame's tiles (how many light references they hold, for the figures). */
  get lastTiles(): LightTiles | null {
    return this.tiles;
  }

  setup(b: PassBuilder, frame: FrameSetup) {
    const sky = frame.lights?.sky ?? [0, 0, 0];
    b.create('scene', sceneTarget, { color: [sky[0], sky[1], sky[2], 1], depth: 1 });
    const shadows = this.shadows?.active ? this.shadows.declareReads(b, frame) : null;
    return { camera: b.view('camera'), shadows };
  }

  execute(frame: Frame, { camera, shadows }: { camera: ViewRef; shadows: unknown }): void {
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "lit" needs the frame\'s lights (FrameInput.lights)');
    const { settings } = frame;
    const view = camera.view;
    const tiled = settings.lightCulling === 'tiles' && settings.shading !== 'gouraud';
    // Shadows are looked up per pixel: Gouraud's lighting per vertex goes without.
    this.shadowing =
      shadows !== null && this.shadows && settings.shading !== 'gouraud'
        ? { source: this.shadows, reads: shadows }
        : null;
    this.frameTexturing = settings.textures ? this.texturing : null;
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
    this.lightTexture.upload(lights.points, Math.max(1, lights.pointCount) * floatsPerPointLight);

    // Opaque first, then what is see-through (glass) back to front over it, without writing depth.
    const opaque = view.batches.filter((b) => b.count > 0 && !isBlended(b.item.material));
    const blended = view.batches
      .filter((b) => b.count > 0 && isBlended(b.item.material))
      .map((b) => ({ batch: b, depth: viewDepth(view.camera.view, b.matrices) }))
      .sort((a, b) => a.depth - b.depth)
      .map((b) => b.batch);
    // The lab's split screen (`labSplit`): the left half with one model, the right with another; the
    // race's `shadowCompare`: the left half with the shadow maps, the right with the shadow volumes.
    const left: [number, number, number, number] = [0, 0, Math.floor(frame.width / 2), frame.height];
    const right: [number, number, number, number] = [
      Math.floor(frame.width / 2),
      0,
      frame.width - Math.floor(frame.width / 2),
      frame.height,
    ];
    const mapped = this.shadowing;
    const volumes = this.volumes?.active && settings.shading !== 'gouraud' ? this.volumes : null;
    const halves: {
      brdf: Settings['brdf'] | null;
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
    const gl = frame.context.gl;
    this.lit.clear();
    for (const half of halves) {
      if (half.scissor) {
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(...half.scissor);
      }
      // With volumes: the scene without the sun, the volumes counted, the sun added where none covers it
      // (8.5); see-through surfaces after, lit by the sun unshadowed (they are not in the stencil's count).
      this.shadowing = half.volumes ? { source: half.volumes, reads: null } : mapped;
      for (const batch of opaque) this.drawBatch(frame, view.camera, batch, half.brdf, tiled, 'opaque');
      if (half.volumes) {
        half.volumes.drawVolumes(frame, view.camera);
        this.shadowing = null;
        for (const batch of opaque) this.drawBatch(frame, view.camera, batch, half.brdf, tiled, 'sun');
      }
      for (const batch of blended) this.drawBatch(frame, view.camera, batch, half.brdf, tiled, 'blended');
      if (half.scissor) gl.disable(gl.SCISSOR_TEST);
    }
    this.shadowing = mapped;
    this.shadowing?.source.release(frame, this.shadowing.reads);
    this.shadowing = null;
    this.frameTexturing?.textures.endFrame();
    this.frameTexturing = null;
  }

  /**
   * One batch with its material's reflection model (the material's own `brdf`, else the setting's;
   * the split screen's half overrides both), the program's lights set the first time it is used.
   */
  private drawBatch(
    frame: Frame,
    camera: CameraMatrices,
    batch: DrawBatch,
    splitBrdf: Settings['brdf'] | null,
    tiled: boolean,
    /** `sun`: the sun's share alone, added where the stencil holds 0 (after shadow volumes, 8.5). */
    step: 'opaque' | 'blended' | 'sun',
  ): void {
    const blended = step === 'blended';
    const sun = step === 'sun';
    const { settings } = frame;
    const lights = frame.lights!;
    const m = batch.item.material;
    const brdf = splitBrdf ?? m.brdf ?? settings.brdf;
    const shadowing = this.shadowing;
    const texturing = this.frameTexturing;
    const fragment = texturing?.fragment ?? litFragmentShader;
    const program = frame.programs.get({
      name: texturing ? 'lit.textured' : 'lit',
      vertex: texturing?.vertex ?? litVertexShader,
      fragment: shadowing ? fragment + shadowing.source.receiverShader : fragment,
      defines: {
        ...shadowing?.source.defines(frame),
        TEXTURED: texturing !== null,
        AFFINE: texturing !== null && !settings.perspectiveCorrect,
        MIP_LEVELS: texturing !== null && settings.filtering === 'levels',
        INSTANCED: settings.instancing,
        BRDF: brdfDefine[brdf],
        FLAT: settings.shading === 'flat',
        GOURAUD: settings.shading === 'gouraud',
        TILED: tiled,
        BOOK_ATTENUATION: lights.bookAttenuation,
        MAX_SPOTS: maxSpotLights,
        SUN_ONLY: sun,
      },
    });
    program.use();
    // Uniforms belong to a program: each variant used this frame gets the lights once.
    if (!this.lit.has(program)) {
      this.setLights(program, camera, lights, tiled);
      shadowing?.source.bind(program, frame, shadowing.reads);
      texturing?.textures.beginFrame(program, settings.filtering);
      this.lit.add(program);
    }
    const bias = batch.item.depthBias ?? 1;
    frame.context.state.applyPipeline({
      depthTest: settings.depthTest,
      depthWrite: step === 'opaque',
      // The sun's pass draws the same surfaces again, with the same offset: equal depths pass.
      depthFunc: sun ? 'lequal' : 'less',
      cullFace: settings.backFaceCulling && !blended ? 'back' : 'none',
      polygonOffset: [this.polygonOffset[0] * bias, this.polygonOffset[1] * bias],
      blend: blended ? blendModes.over : sun ? blendModes.additive : null,
      stencil: sun ? { mode: 'equal', ref: 0 } : null,
    });
    // The lamps' heads glow brighter at night, when they are on (the cars' lamps keep the emission their
    // model gives them: a tail light's red would wash out to pink).
    const glow = settings.displaySpace ? 1 : 1 + 3 * lights.night;
    const k = batch.item.group === 'treesAndLamps' ? glow : 1;
    const textured = texturing?.textures.bindMaterial(program, m, lights.night) ?? false;
    // Lit per vertex, a textured surface is lit white and the texture modulates the light.
    const gouraud = settings.shading === 'gouraud';
    program.setVec3('uBaseColor', textured && gouraud ? [1, 1, 1] : litBaseColor(m, settings.displaySpace));
    program.setFloat('uOpacity', blended ? (m.opacity ?? 1) : 1);
    program.setFloat('uRoughness', m.roughness);
    program.setFloat('uMetalness', m.metalness);
    program.setFloat('uSpecular', m.specular);
    program.setVec3('uEmission', [m.emission[0] * k, m.emission[1] * k, m.emission[2] * k]);
    drawBatch(program, batch, 'triangles', settings.instancing);
  }

  /** The frame's lights on a program (uniforms are per program: each variant gets them). */
  private setLights(program: Program, camera: CameraMatrices, lights: FrameLights, tiled: boolean): void {
    // Uploading binds unit 0: each texture is bound to its unit here, after both uploads (both stay
    // bound for the rest of the pass: nothing else binds a texture).
    this.lightTexture.bind(0);
    program.setInt('uPointLights', 0);
    program.setInt('uPointCount', lights.pointCount);
    if (tiled && this.tiles) {
      this.tileTexture.bind(1);
      program.setInt('uLightTiles', 1);
      program.setInt('uTileSize', lightTileSize);
      program.setInt('uTileColumns', this.tiles.columns);
    }
    const directions = new Float32Array(6);
    const irradiances = new Float32Array(6);
    lights.directional.forEach((light, i) => {
      directions.set(light.direction, i * 3);
      irradiances.set(light.irradiance, i * 3);
    });
    program.setFloatArray('uDirectionalDirection', directions, 3);
    program.setFloatArray('uDirectionalIrradiance', irradiances, 3);
    program.setInt('uDirectionalCount', lights.directional.length);
    program.setVec3('uAmbient', lights.ambient);
    program.setVec3('uAmbientGround', lights.ambientGround);
    program.setVec3('uUp', lights.up);
    program.setFloatArray('uSpotPosition', lights.spots.position, 4);
    program.setFloatArray('uSpotAxis', lights.spots.axis, 4);
    program.setFloatArray('uSpotColor', lights.spots.color, 4);
    program.setInt('uSpotCount', lights.spots.count);
    program.setMat4('uViewMatrix', camera.view as Float32Array);
    program.setMat4('uProjectionMatrix', camera.projection as Float32Array);
  }
}

/** Glass and whatever else the model says is see-through: blended over the opaque scene. */
function isBlended(material: Material): boolean {
  return material.alphaMode === 'blend' && (material.opacity ?? 1) < 1;
}

/** The eye's distance to a batch (its first instance's origin), for drawing see-through ones back to front. */
function viewDepth(view: ArrayLike<number>, matrices: Float32Array): number {
  const [x, y, z] = [matrices[12], matrices[13], matrices[14]];
  return view[2] * x + view[6] * y + view[10] * z + view[14];
}
