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
import { MotionHistory } from '../post/motion-history';
import { type SceneBuffers, sceneBuffers, sceneTargetWith, unwrittenVelocity } from '../post/scene-buffers';
import litFragmentShader from '../shaders/lit.frag.glsl?raw';
import litVertexShader from '../shaders/lit.vert.glsl?raw';
import type { ShadowSource } from '../shadows/shadow-source';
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
  /** This frame's shadow maps as the pass reads them, while it draws (null: drawn without shadows). */
  private shadowing: { source: ShadowSource; reads: unknown } | null = null;

  /** Chapter 7's textures, when this pass was made with them (the `textures` setting draws with them). */
  private readonly texturing: LitTexturing | null;
  /** This frame's texturing while the pass draws (null: the `textures` setting is off). */
  private frameTexturing: LitTexturing | null = null;

  /** The screen-space buffers written this frame (chapter 10), and the matrices the velocity needs. */
  private buffers: SceneBuffers = { normals: false, velocity: false };
  readonly motion = new MotionHistory();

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
    // Chapter 10's normal and velocity buffers ride along as more colours when a step needs them
    // (render/post/scene-buffers.ts): no normal where nothing was drawn, no velocity written there.
    b.create('scene', sceneTargetWith(sceneTarget, sceneBuffers(frame.settings)), {
      color: [sky[0], sky[1], sky[2], 1],
      colors: [undefined, [0, 0, 0, 0], [unwrittenVelocity, 0, 0, 0]],
      depth: 1,
    });
    const shadows = this.shadows?.active ? this.shadows.declareReads(b, frame) : null;
    return { camera: b.view('camera'), shadows };
  }

  execute(frame: Frame, { camera, shadows }: { camera: ViewRef; shadows: unknown }): void {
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
    // The lab's split screen (`labSplit`): the left half with one model, the right with another.
    const halves: { brdf: Settings['brdf'] | null; scissor: [number, number, number, number] | null }[] =
      frame.split
        ? [
            { brdf: frame.split[0], scissor: [0, 0, Math.floor(frame.width / 2), frame.height] },
            {
              brdf: frame.split[1],
              scissor: [
                Math.floor(frame.width / 2),
                0,
                frame.width - Math.floor(frame.width / 2),
                frame.height,
              ],
            },
          ]
        : [{ brdf: null, scissor: null }];
    const gl = frame.context.gl;
    this.lit.clear();
    for (const half of halves) {
      if (half.scissor) {
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(...half.scissor);
      }
      for (const batch of opaque) this.drawBatch(frame, view.camera, batch, half.brdf, tiled, false);
      for (const batch of blended) this.drawBatch(frame, view.camera, batch, half.brdf, tiled, true);
      if (half.scissor) gl.disable(gl.SCISSOR_TEST);
    }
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
    blended: boolean,
  ): void {
    const { settings } = frame;
    const lights = frame.lights!;
    const m = batch.item.material;
    const brdf = splitBrdf ?? m.brdf ?? settings.brdf;
    const shadowing = this.shadowing;
    const texturing = this.frameTexturing;
    const fragment = texturing?.fragment ?? litFragmentShader;
    const { normals, velocity } = this.buffers;
    // Moving items are drawn one by one while velocities are written: each copy has its own last matrix
    // (and without instancing every item is, its last matrix set with its own).
    const oneByOne = velocity && (batch.item.dynamic === true || !settings.instancing);
    const instanced = settings.instancing && !oneByOne;
    const program = frame.programs.get({
      name: texturing ? 'lit.textured' : 'lit',
      vertex: texturing?.vertex ?? litVertexShader,
      fragment: shadowing ? fragment + shadowing.source.receiverShader : fragment,
      defines: {
        ...shadowing?.source.defines(frame),
        TEXTURED: texturing !== null,
        AFFINE: texturing !== null && !settings.perspectiveCorrect,
        MIP_LEVELS: texturing !== null && settings.filtering === 'levels',
        INSTANCED: instanced,
        BRDF: brdfDefine[brdf],
        FLAT: settings.shading === 'flat',
        GOURAUD: settings.shading === 'gouraud',
        TILED: tiled,
        BOOK_ATTENUATION: lights.bookAttenuation,
        MAX_SPOTS: maxSpotLights,
        TOON: settings.toon && settings.shading !== 'gouraud',
        NORMAL_BUFFER: normals,
        VELOCITY_BUFFER: velocity,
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
      depthWrite: !blended,
      depthFunc: 'less',
      cullFace: settings.backFaceCulling && !blended ? 'back' : 'none',
      polygonOffset: [this.polygonOffset[0] * bias, this.polygonOffset[1] * bias],
      blend: blended ? blendModes.over : null,
      stencil: null,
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
    if (velocity) program.setMat4('uPreviousViewProjection', this.motion.cameraBefore);
    if (oneByOne) this.drawMoving(program, batch);
    else drawBatch(program, batch, 'triangles', instanced);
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
