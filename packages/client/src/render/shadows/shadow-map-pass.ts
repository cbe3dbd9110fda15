import { mat4 } from 'gl-matrix';
import type { Program } from '../../gl/program';
import type { Settings } from '../../settings/settings';
import type { Box6, CameraMatrices, DrawItem, Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import shadowReceiveShader from '../shaders/shadow-receive.glsl?raw';
import { litTextureUnits } from '../texture-units';
import type { ViewDefinition } from '../views';
import type { CascadeKeeper } from './cascade-schedule';
import type { DrawnViewMemo } from './drawn-view-memo';
import { drawShadowCasters } from './shadow-casters';
import type { ShadowSource } from './shadow-source';
import { type SunCascade, sliceCorners, sunCascades } from './sun-cascades';

/** Farthest the sun's shadows reach from the camera, metres: beyond it the maps' texels are too coarse. */
export const sunShadowDistance = 240;

/** Texture units of the cascades' maps in the lit pass, one after the other. */
const firstShadowUnit = litTextureUnits.firstSunShadow;

/** Fraction of each slice, at its far end, blended into the next cascade. */
const blendFraction = 0.15;

/** The target of cascade i's map, as `state().render.targets` and the inspector name it. */
export function sunShadowTargetName(cascade: number): string {
  return `shadow.sun${cascade}`;
}

/** The view of cascade i's light camera, as `state().render.views` names it. */
export function sunShadowViewName(cascade: number): string {
  return `sun${cascade}`;
}

/** One cascade's map: depth packed into RGBA8 (8.3.1, read nearest: filtering packed bytes mixes digits)
 * with a depth buffer for the test, or a depth texture alone. */
export function shadowMapTarget(
  settings: Pick<Settings, 'shadowPacking' | 'shadowMapSize'>,
): TargetDescription {
  const size = Number(settings.shadowMapSize);
  // One bit (exercise 8.6.2 #1): covered or not, in an 8-bit channel (WebGL has no 1-bit colour format);
  // unlike packed digits, coverage may be filtered: linear, a soft edge for free.
  if (settings.shadowPacking === '1bit')
    return { size: [size, size], colors: ['r8'], depth: 'depth24', filter: 'linear' };
  return settings.shadowPacking === 'depth'
    ? { size: [size, size], depth: 'depth24', filter: 'nearest' }
    : { size: [size, size], colors: ['rgba8'], depth: 'depth24', filter: 'nearest' };
}

interface ShadowMapResources {
  maps: TargetRef[];
  /** Per cascade, its view when its map is drawn this frame (else null: the map is kept). */
  views: (ViewRef | null)[];
}

interface ShadowReads {
  maps: TargetRef[];
}

/**
 * The sun's shadow maps (8.2 Shadow Mapping, 8.3 Upgrade Your Client: Add Shadows, client 8.0): one map
 * per cascade, each the scene drawn from the sun's light camera fitted to a slice of the camera's view
 * (`sun-cascades.ts`), culled per light view by the frame graph; and the lit pass's receiving half
 * (`ShadowSource`): the maps bound, their matrices and biases set.
 */
export class ShadowMapPass implements Pass<ShadowMapResources>, ShadowSource {
  readonly name = 'shadowMap';
  readonly receiverShader = shadowReceiveShader;
  private cascades: SunCascade[] = [];
  /** Per cascade, true when its map is drawn this frame (cascade-schedule.ts). */
  private redraw: boolean[] = [];
  /** Loaded after the pass (kept out of the start bundle of the presets casting shadows): until then,
   * every cascade is drawn every frame. */
  private keeper: CascadeKeeper | null = null;
  /** The maps' storage last drawn into: another (made again) means every map is drawn anew. */
  private storage: unknown[] = [];
  private listening = false;
  /** What each cascade's map was last drawn from: drawn again the same, it is kept (drawn-view-memo.ts). */
  private memos: DrawnViewMemo[] | null = null;

  private framesPlanned = 0;

  /** Loads the cascades' keeper and memos once the first frame is drawn (not in the start bundle). */
  private loadKeeper(): void {
    void Promise.all([import('./cascade-schedule'), import('./drawn-view-memo')]).then(([schedule, memo]) => {
      this.keeper = new schedule.CascadeKeeper();
      this.memos = Array.from({ length: 4 }, () => new memo.DrawnViewMemo());
    });
  }
  private under = '';
  private cameraView: mat4 = mat4.create();
  private readonly inverseView = mat4.create();
  private readonly matrices = new Float32Array(64);
  private readonly cascadeFigures = new Float32Array(16);

  get active(): boolean {
    return this.cascades.length > 0;
  }

  /** The cascades of the last frame (their light cameras and slices). */
  get lastCascades(): readonly SunCascade[] {
    return this.cascades;
  }

  /**
   * The light views of this frame, one per cascade: called before the frame with the camera and the
   * direction towards the sun (null at night without a moon: no maps).
   */
  views(
    settings: Settings,
    camera: CameraMatrices,
    towardsSun: readonly [number, number, number] | null,
    sceneBox: Box6,
  ): ViewDefinition[] {
    if (!towardsSun) {
      this.cascades = [];
      this.redraw = [];
      return [];
    }
    if (++this.framesPlanned === 2) this.loadKeeper();
    const fresh = sunCascades(
      camera,
      towardsSun,
      sceneBox,
      settings.cascades,
      Number(settings.shadowMapSize),
      sunShadowDistance,
    );
    // What every map depends on beyond its light camera: the sun, the scene, the settings drawing it.
    const under = JSON.stringify([
      towardsSun,
      sceneBox,
      settings.shadowMapSize,
      settings.shadowPacking,
      settings.shadowCullFront,
      settings.backFaceCulling,
      settings.treesAndLamps,
      settings.shadowAlphaTest,
      settings.glassPanel,
      settings.instancing,
    ]);
    // What cascade k shades now: its slice, and the end of the previous slice blended into it.
    const corners = (k: number) => {
      const previous = fresh[k - 1];
      const from = previous
        ? previous.sliceFar - blendFraction * (previous.sliceFar - previous.sliceNear)
        : fresh[k].sliceNear;
      return sliceCorners(camera, from, fresh[k].sliceFar);
    };
    this.under = under;
    const plan = this.keeper?.plan(fresh, corners, under, settings.cascadeUpdate);
    this.cascades = plan?.cascades ?? fresh;
    this.redraw = plan?.redraw ?? fresh.map(() => true);
    this.cameraView = mat4.clone(camera.view as mat4);
    // Every item casts, the player's own car too (its shadow shows in the driver's view); trees and lamps
    // only when they are drawn; never the ghost car (`castsShadow: false`).
    const include =
      settings.shadowPacking === '1bit'
        ? (item: DrawItem) => item.castsShadow !== false && oneBitCaster(item)
        : (item: DrawItem) =>
            item.castsShadow !== false && (settings.treesAndLamps || item.group !== 'treesAndLamps');
    return this.cascades
      .map((cascade, i) => ({
        name: sunShadowViewName(i),
        camera: cascade.camera,
        frustumCulling: settings.frustumCulling,
        instancing: settings.instancing,
        include,
      }))
      .filter((_, i) => this.redraw[i]);
  }

  setup(b: PassBuilder, frame: FrameSetup): ShadowMapResources {
    const description = shadowMapTarget(frame.settings);
    // Not cleared by the frame graph: a map not drawn this frame keeps its picture (execute clears the
    // ones it draws).
    const maps: TargetRef[] = [];
    const views: (ViewRef | null)[] = [];
    this.cascades.forEach((_, i) => {
      maps.push(b.create(sunShadowTargetName(i), description));
      views.push(this.redraw[i] ? b.view(sunShadowViewName(i)) : null);
    });
    return { maps, views };
  }

  execute(frame: Frame, { maps, views }: ShadowMapResources): void {
    const { settings } = frame;
    const packing = settings.shadowPacking;
    const defines = {
      PACKED: packing === 'rgba8' || packing === 'rgba8-book',
      PACK_BASE: packing === 'rgba8-book' ? 256 : 255,
      ONE_BIT: packing === '1bit',
    };
    const { gl, state } = frame.context;
    if (!this.listening) {
      // A lost context loses the maps' pictures: every one is drawn anew after it.
      frame.context.onRestored(() => this.forget());
      this.listening = true;
    }
    if (maps.some((map, i) => map.target !== this.storage[i] && !views[i])) {
      // A map made again under a cascade thought kept (its picture is undefined): all drawn next frame.
      this.forget();
    }
    maps.forEach((map, i) => {
      if (map.target !== this.storage[i]) this.memos?.[i].reset();
    });
    this.storage = maps.map((map) => map.target);
    maps.forEach((map, i) => {
      const view = views[i];
      if (!view) return;
      // Due, but its light camera and its casters are as when it was last drawn (a still camera): kept.
      if (this.memos?.[i].unchanged(view.view.camera.viewProjection, view.view.batches, this.under)) return;
      map.target.bind();
      state.prepareClear();
      let bits = gl.DEPTH_BUFFER_BIT;
      if (map.target.description.colors) {
        state.setClearColor(1, 1, 1, 1);
        bits |= gl.COLOR_BUFFER_BIT;
      }
      gl.clearDepth(1);
      gl.clear(bits);
      drawShadowCasters(frame, view.view.batches, view.view.camera.viewProjection as Float32Array, defines, {
        depthTest: true,
        depthWrite: true,
        depthFunc: 'less',
        // Front faces culled: the map keeps the back faces (8.4.1.1 Avoid Acne in Closed Objects).
        cullFace: settings.shadowCullFront ? 'front' : settings.backFaceCulling ? 'back' : 'none',
        polygonOffset: null,
        stencil: null,
      });
    });
  }

  /** Forgets every map drawn (their pictures were lost or made again): all drawn anew next frame. */
  private forget(): void {
    this.keeper?.reset();
    for (const memo of this.memos ?? []) memo.reset();
  }

  // THE RECEIVING HALF (ShadowSource), for the lit pass.

  declareReads(b: PassBuilder, frame: FrameSetup): ShadowReads {
    const attachment = frame.settings.shadowPacking === 'depth' ? 'depth' : 'color';
    return { maps: this.cascades.map((_, i) => b.read(`${sunShadowTargetName(i)}.${attachment}`)) };
  }

  defines({ settings }: FrameSetup): Record<string, boolean | number> {
    // With volumes (the `shadowCompare` split screen's map half): PCF.
    const oneBit = settings.shadowPacking === '1bit';
    // One bit has no depths: no blocker search (PCSS is PCF), no depth error to show.
    const filter = { off: 0, map: 0, pcf: 1, pcss: oneBit ? 1 : 2, volumes: 1 }[settings.shadows];
    const debug = { none: 0, cascades: 1, depthError: oneBit ? 0 : 2 }[settings.shadowDebug];
    return {
      SHADOWS: true,
      CASCADES: this.cascades.length,
      ONE_BIT: oneBit,
      SHADOW_PACKED: settings.shadowPacking === 'rgba8' || settings.shadowPacking === 'rgba8-book',
      PACK_BASE: settings.shadowPacking === 'rgba8-book' ? 256 : 255,
      SHADOW_COMPARE: usesHardwareCompare(settings),
      SHADOW_FILTER: filter,
      PCF_TAPS: settings.pcfTaps,
      POISSON: settings.pcfPattern === 'poisson',
      CULL_FRONT: settings.shadowCullFront,
      SHADOW_DEBUG: debug === 0 ? false : debug,
    };
  }

  bind(program: Program, frame: Frame, reads: unknown): void {
    const { maps } = reads as ShadowReads;
    const { gl } = frame.context;
    const { settings } = frame;
    const compare = usesHardwareCompare(settings);
    // View space → world → the cascade's light clip space → [0, 1]³ (the book's shadowPos = ·0.5 + 0.5).
    mat4.invert(this.inverseView, this.cameraView);
    const toUnit = mat4.fromValues(0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1);
    const m = mat4.create();
    this.cascades.forEach((cascade, i) => {
      mat4.multiply(m, cascade.camera.viewProjection as mat4, this.inverseView);
      mat4.multiply(m, toUnit, m);
      this.matrices.set(m, i * 16);
      const blendStart = cascade.sliceFar - blendFraction * (cascade.sliceFar - cascade.sliceNear);
      this.cascadeFigures.set([cascade.sliceFar, cascade.texelWorld, cascade.depthRange, blendStart], i * 4);
      const map = maps[i].target;
      const texture = settings.shadowPacking === 'depth' ? map.depth! : map.colors[0];
      texture.bind(firstShadowUnit + i);
      if (compare) {
        // sampler2DShadow: the hardware compares (and, linear, filters the four nearest results).
        const linear = settings.shadows !== 'map';
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, linear ? gl.LINEAR : gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, linear ? gl.LINEAR : gl.NEAREST);
      }
      program.setInt(`uShadowMap${i}`, firstShadowUnit + i);
    });
    const count = this.cascades.length;
    program.setMat4Array('uShadowMatrix', this.matrices.subarray(0, count * 16));
    program.setFloatArray('uCascade', this.cascadeFigures.subarray(0, count * 4), 4);
    program.setVec3('uShadowBias', [settings.shadowBias, settings.slopeBias, settings.normalOffset]);
    program.setFloat('uShadowTexel', 1 / Number(settings.shadowMapSize));
  }

  release(frame: Frame, reads: unknown): void {
    if (!usesHardwareCompare(frame.settings)) return;
    const { gl } = frame.context;
    (reads as ShadowReads).maps.forEach((map, i) => {
      map.target.depth!.bind(firstShadowUnit + i);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.NONE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    });
  }
}

/**
 * The casters of the 1-bit map (exercise 8.6.2 #1, the book's UFOs "always closer to the sun than anything
 * else"): the cars. Everything else only receives, and the cars receive none (lit-pass.ts,
 * `uShadowReceiver`): with coverage alone a caster would shadow itself wherever the sun sees it.
 */
export function oneBitCaster(item: DrawItem): boolean {
  return item.group === 'cars';
}

/** A depth texture is compared in hardware unless the shader must read raw depths (PCSS's blocker search,
 * the depth-error view). */
function usesHardwareCompare(settings: Settings): boolean {
  return (
    settings.shadowPacking === 'depth' && settings.shadows !== 'pcss' && settings.shadowDebug !== 'depthError'
  );
}
