import type { GLContext } from '../../gl/context';
import { DataTexture } from '../../gl/data-texture';
import { drawBatch } from '../draw-batch';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { brdfDefine } from '../lighting/brdf-models';
import { litBaseColor } from '../lighting/colour-space';
import { floatsPerPointLight, maxSpotLights } from '../lighting/frame-lights';
import { binLights, type LightTiles, tileTextureWidth } from '../lighting/light-tiles';
import litFragmentShader from '../shaders/lit.frag.glsl?raw';
import litVertexShader from '../shaders/lit.vert.glsl?raw';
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
export class LitPass implements Pass<{ camera: ViewRef }> {
  readonly name = 'lit';
  private readonly lightTexture: DataTexture;
  private readonly tileTexture: DataTexture;
  private tiles: LightTiles | null = null;
  private readonly polygonOffset: [number, number] = [1, 1];

  /** Chapter 7's textures, when this pass was made with them (the `textures` setting draws with them). */
  private readonly texturing: LitTexturing | null;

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
    return { camera: b.view('camera') };
  }

  execute(frame: Frame, { camera }: { camera: ViewRef }): void {
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "lit" needs the frame\'s lights (FrameInput.lights)');
    const { state } = frame.context;
    const { settings } = frame;
    const view = camera.view;
    const tiled = settings.lightCulling === 'tiles';
    const gouraud = settings.shading === 'gouraud';
    const texturing = settings.textures ? this.texturing : null;
    const program = frame.programs.get({
      name: texturing ? 'lit.textured' : 'lit',
      vertex: texturing?.vertex ?? litVertexShader,
      fragment: texturing?.fragment ?? litFragmentShader,
      defines: {
        TEXTURED: texturing !== null,
        AFFINE: texturing !== null && !settings.perspectiveCorrect,
        MIP_LEVELS: texturing !== null && settings.filtering === 'levels',
        INSTANCED: settings.instancing,
        BRDF: brdfDefine[settings.brdf],
        FLAT: settings.shading === 'flat',
        GOURAUD: gouraud,
        TILED: tiled && !gouraud,
        BOOK_ATTENUATION: lights.bookAttenuation,
        MAX_SPOTS: maxSpotLights,
      },
    });
    program.use();

    // THE LIGHTS, in view space: the point lights' texture and, tiled, each tile's list.
    this.lightTexture.upload(lights.points, Math.max(1, lights.pointCount) * floatsPerPointLight);
    this.lightTexture.bind(0);
    program.setInt('uPointLights', 0);
    program.setInt('uPointCount', lights.pointCount);
    if (tiled && !gouraud) {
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
      // Uploading binds unit 0: each texture is bound to its unit after both uploads.
      this.lightTexture.bind(0);
      this.tileTexture.bind(1);
      program.setInt('uLightTiles', 1);
      program.setInt('uTileSize', lightTileSize);
      program.setInt('uTileColumns', this.tiles.columns);
    } else this.tiles = null;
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
    program.setFloatArray('uSpotPosition', lights.spots.position, 4);
    program.setFloatArray('uSpotAxis', lights.spots.axis, 4);
    program.setFloatArray('uSpotColor', lights.spots.color, 4);
    program.setInt('uSpotCount', lights.spots.count);
    program.setMat4('uViewMatrix', view.camera.view as Float32Array);
    program.setMat4('uProjectionMatrix', view.camera.projection as Float32Array);

    const textures = texturing?.textures ?? null;
    textures?.beginFrame(program, settings.filtering);

    // The lamps' heads glow brighter at night, when nothing outshines them.
    const glow = settings.displaySpace ? 1 : 1 + 7 * lights.night;
    for (const batch of view.batches) {
      if (batch.count === 0) continue;
      const bias = batch.item.depthBias ?? 1;
      state.applyPipeline({
        depthTest: settings.depthTest,
        depthWrite: true,
        depthFunc: 'less',
        cullFace: settings.backFaceCulling ? 'back' : 'none',
        polygonOffset: [this.polygonOffset[0] * bias, this.polygonOffset[1] * bias],
        stencil: null,
      });
      const m = batch.item.material;
      const textured = textures?.bindMaterial(program, m, lights.night) ?? false;
      // Lit per vertex, a textured surface is lit white and the texture modulates the light.
      program.setVec3('uBaseColor', textured && gouraud ? [1, 1, 1] : litBaseColor(m, settings.displaySpace));
      program.setFloat('uRoughness', m.roughness);
      program.setFloat('uMetalness', m.metalness);
      program.setFloat('uSpecular', m.specular);
      program.setVec3('uEmission', [m.emission[0] * glow, m.emission[1] * glow, m.emission[2] * glow]);
      drawBatch(program, batch, 'triangles', settings.instancing);
    }
    textures?.endFrame();
  }
}
