import type { PointLight, SpotLight } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { Program } from '../../gl/program';
import type { Settings } from '../../settings/settings';
import type { CameraMatrices, DrawItem, Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { cubeFaceAxes } from '../reflections/cube-faces';
import localShadowReceiveShader from '../shaders/local-shadow-receive.glsl?raw';
import { litTextureUnits } from '../texture-units';
import type { ViewDefinition } from '../views';
import { DrawnViewMemo } from './drawn-view-memo';
import { LampShadowCache, lampKey } from './lamp-shadow-cache';
import {
  closestLamps,
  eyeOf,
  lampFaceCamera,
  lampFaces,
  lampFaceTexels,
  lampShadowNear,
  lampShadowViewName,
  maxLampShadows,
  maxSpotShadows,
  spotShadowAngle,
  spotShadowCamera,
  spotShadowTexels,
  spotShadowViewName,
} from './local-lights';
import { drawShadowCasters } from './shadow-casters';

/** The atlases' targets, as `state().render.targets` and the inspector name them. */
export const spotShadowTarget = 'shadow.headlights';
export const lampShadowTarget = 'shadow.lamps';
/** The lamps' static casters' depth, kept from frame to frame (`lamp-shadow-cache.ts`). */
export const lampCacheTarget = 'shadow.lamps.static';

/**
 * The view drawing the static casters of face `face` of the `nth` row drawn anew this frame into the
 * cache: named by that order, not by the row, so the few views a frame needs are the same few kept
 * views (each view keeps its batches and vertex arrays from frame to frame, render/views.ts).
 */
export function lampStaticViewName(nth: number, face: number): string {
  return `${lampShadowViewName(nth, face)}.static`;
}

/** Spotlights' maps per row of their atlas; a lamp's six faces make one row of its atlas (+y left empty). */
const spotColumns = 4;
const lampColumns = 6;

/** Texture units of the two atlases in the lit pass (render/texture-units.ts). */
const spotUnit = litTextureUnits.spotShadows;
const lampUnit = litTextureUnits.lampShadows;

/** Depth slope and constant offsets while drawing the maps (with the receiver's normal offset: no acne). */
const drawOffset: [number, number] = [2, 2];

interface LocalShadowResources {
  spots: TargetRef | null;
  lamps: TargetRef | null;
  lampCache: TargetRef | null;
  spotViews: ViewRef[];
  /** Per row, per drawn face: the cars reaching it (drawn each frame over the cached static depth). */
  lampViews: ViewRef[][];
  /** Per row, per drawn face, for the rows drawn anew this frame: the static casters (else null). */
  lampStaticViews: (ViewRef[] | null)[];
}

interface LocalShadowReads {
  spots: TargetRef | null;
  lamps: TargetRef | null;
}

/** A chosen lamp this frame: its index among the point lights and the light. */
interface ChosenLamp {
  index: number;
  lamp: PointLight;
}

/** One depth atlas of `columns` × `rows` square tiles of `texels` each. */
function atlasTarget(columns: number, rows: number, texels: number): TargetDescription {
  return { size: [columns * texels, rows * texels], depth: 'depth24', filter: 'nearest' };
}

/** The view matrix's rotation, world → a cube face's eye, for face `face` (the lookAt of `cubeFaceAxes`). */
function faceRotations(): Float32Array {
  const out = new Float32Array(16 * 6);
  cubeFaceAxes.forEach((axis, face) => {
    out.set(mat4.lookAt(mat4.create(), [0, 0, 0], axis.forward, axis.up), face * 16);
  });
  return out;
}

/**
 * The headlights' and the street lamps' shadow maps (8.2.1.3 Spotlights, 8.2.1.2 Point Light; issue 14,
 * build item 3): each headlight gets a perspective map along its axis
 * (`headlightShadows`), each of the `lampShadows` lamps nearest the camera a cube map of five drawn faces
 * (`lampShadows`); every map is a view of the frame graph (culled per light) drawn into a tile of one
 * of two depth atlases, and the lit pass samples them (`ShadowSource`) for the spot and point lights.
 */
export class LocalShadowPass implements Pass<LocalShadowResources> {
  readonly name = 'localShadows';
  readonly receiverShader = localShadowReceiveShader;
  private spots: SpotLight[] = [];
  /** The chosen lamps in their atlas rows (a lamp keeps its row while it stays chosen). */
  private lamps: ChosenLamp[] = [];
  /** Per row, true when its static casters are drawn into the cache this frame. */
  private freshRows: boolean[] = [];
  private readonly lampCache = new LampShadowCache();
  /** The cache's storage last drawn into: another (made again) invalidates it. */
  private cacheStorage: unknown = null;
  private listening = false;
  /** What each headlight's tile and each lamp face's cars were last drawn from (drawn-view-memo.ts). */
  private readonly spotMemos = Array.from({ length: maxSpotShadows }, () => new DrawnViewMemo());
  private readonly faceMemos = Array.from(
    { length: maxLampShadows * lampFaces.length },
    () => new DrawnViewMemo(),
  );
  private spotStorage: unknown = null;
  /** What the maps' casters depend on beyond the views (drawn anew when it changes). */
  private under = '';
  private cameraView: mat4 = mat4.create();
  private readonly rotations = faceRotations();
  private readonly spotMatrices = new Float32Array(16 * maxSpotShadows);
  private readonly spotShapes = new Float32Array(4 * maxSpotShadows);
  private readonly lampFigures = new Float32Array(4 * maxLampShadows);
  private readonly lampRanges = new Float32Array(2 * maxLampShadows);

  get active(): boolean {
    return this.spots.length > 0 || this.lamps.length > 0;
  }

  /** The lights given maps in the last frame: the spotlights' names and the lamps' indices, for state(). */
  get lastChoice(): { spots: string[]; lamps: number[] } {
    return { spots: this.spots.map((s) => s.name), lamps: this.lamps.map((l) => l.index) };
  }

  /**
   * The light views of this frame: one per headlight (the first `maxSpotShadows` spotlights, the
   * player's car first), five per chosen lamp. `spots` and `points` are the frame's world-space lists
   * (`FrameLights.list`): the lamps are the first point lights, as the light texture holds them.
   */
  views(
    settings: Settings,
    camera: CameraMatrices,
    spots: readonly SpotLight[],
    points: readonly PointLight[],
  ): ViewDefinition[] {
    this.cameraView = mat4.clone(camera.view as mat4);
    this.spots = settings.headlightShadows ? spots.slice(0, maxSpotShadows) : [];
    const lamps = points.filter((p) => p.name.startsWith('lamp.'));
    const chosen = closestLamps(lamps, eyeOf(camera.view), settings.lampShadows);
    const byKey = new Map(chosen.map((index) => [lampKey(index, lamps[index]), index]));
    // What the static casters depend on: the cache is drawn anew when one of these changes.
    const under = JSON.stringify([
      settings.treesAndLamps,
      settings.backFaceCulling,
      settings.shadowAlphaTest,
      settings.glassPanel,
      settings.instancing,
    ]);
    this.under = under;
    const rows = this.lampCache.place([...byKey.keys()], lampFaces.length, under);
    this.freshRows = rows.fresh;
    this.lamps = rows.keys.map((key) => {
      const index = byKey.get(key)!;
      return { index, lamp: lamps[index] };
    });
    // As the sun's maps (shadow-map-pass.ts): trees and lamps only when drawn, never the ghost car.
    const casts = (item: DrawItem) =>
      item.castsShadow !== false && (settings.treesAndLamps || item.group !== 'treesAndLamps');
    const views: ViewDefinition[] = this.spots.map((spot, i) => ({
      name: spotShadowViewName(i),
      camera: spotShadowCamera(spot),
      frustumCulling: settings.frustumCulling,
      instancing: settings.instancing,
      include: casts,
    }));
    // The lamp's head hangs over its light: left out of its own cube (and the other lamps'). The static
    // casters go into the cache (only in a row drawn anew), the moving ones (cars) into the atlas, each
    // frame, over the static depth.
    const lampCasts = (item: DrawItem) => casts(item) && item.mesh.name !== 'lamp.head';
    const staticCasts = (item: DrawItem) => lampCasts(item) && !item.dynamic;
    const movingCasts = (item: DrawItem) => lampCasts(item) && item.dynamic === true;
    let nth = 0;
    this.lamps.forEach(({ lamp }, k) => {
      const fresh = this.freshRows[k] ? nth++ : -1;
      for (const face of lampFaces) {
        const faceCamera = lampFaceCamera(lamp, face);
        views.push({
          name: lampShadowViewName(k, face),
          camera: faceCamera,
          frustumCulling: settings.frustumCulling,
          instancing: settings.instancing,
          include: movingCasts,
        });
        if (fresh >= 0)
          views.push({
            name: lampStaticViewName(fresh, face),
            camera: faceCamera,
            frustumCulling: settings.frustumCulling,
            instancing: settings.instancing,
            include: staticCasts,
          });
      }
    });
    return views;
  }

  setup(b: PassBuilder): LocalShadowResources {
    const spotRows = Math.ceil(this.spots.length / spotColumns);
    // Not cleared by the frame graph: a headlight's tile is cleared and drawn only when its view changed.
    const spots =
      this.spots.length > 0
        ? b.create(spotShadowTarget, atlasTarget(spotColumns, spotRows, spotShadowTexels))
        : null;
    // Neither lamp atlas is cleared: the pass keeps them from frame to frame (lamp-shadow-cache.ts).
    const lampAtlas = atlasTarget(lampColumns, this.lamps.length, lampFaceTexels);
    const lamps = this.lamps.length > 0 ? b.create(lampShadowTarget, lampAtlas) : null;
    const lampCache = this.lamps.length > 0 ? b.create(lampCacheTarget, lampAtlas) : null;
    return {
      spots,
      lamps,
      lampCache,
      spotViews: this.spots.map((_, i) => b.view(spotShadowViewName(i))),
      lampViews: this.lamps.map((_, k) => lampFaces.map((face) => b.view(lampShadowViewName(k, face)))),
      lampStaticViews: this.freshRows.map((fresh, k) => {
        if (!fresh) return null;
        const nth = this.freshRows.slice(0, k).filter(Boolean).length;
        return lampFaces.map((face) => b.view(lampStaticViewName(nth, face)));
      }),
    };
  }

  execute(frame: Frame, resources: LocalShadowResources): void {
    const { settings } = frame;
    const { state } = frame.context;
    const drawTile = (target: TargetRef, view: ViewRef, column: number, row: number, texels: number) => {
      target.target.bind();
      state.setViewport({ x: column * texels, y: row * texels, width: texels, height: texels });
      drawShadowCasters(
        frame,
        view.view.batches,
        view.view.camera.viewProjection as Float32Array,
        { PACKED: false, PACK_BASE: 255 },
        {
          depthTest: true,
          depthWrite: true,
          depthFunc: 'less',
          cullFace: settings.backFaceCulling ? 'back' : 'none',
          polygonOffset: drawOffset,
          stencil: null,
        },
      );
    };
    if (!this.listening) {
      // A lost context loses the textures' contents: everything is drawn anew after it.
      frame.context.onRestored(() => this.forget());
      this.listening = true;
    }
    if (resources.spots) {
      if (resources.spots.target !== this.spotStorage) for (const memo of this.spotMemos) memo.reset();
      this.spotStorage = resources.spots.target;
      resources.spotViews.forEach((view, i) => {
        const { camera, batches } = view.view;
        // A headlight whose car and the cars it sees stand as they stood keeps its map.
        if (this.spotMemos[i].unchanged(camera.viewProjection, batches, this.under)) return;
        const column = i % spotColumns;
        const row = Math.floor(i / spotColumns);
        clearTile(frame, resources.spots!, column, row, spotShadowTexels, 1);
        drawTile(resources.spots!, view, column, row, spotShadowTexels);
      });
    }

    if (resources.lamps && resources.lampCache) this.drawLamps(frame, resources, drawTile);
  }

  /**
   * The lamps' cube maps from the cache (lamp-shadow-cache.ts): a row drawn anew gets its static casters
   * drawn into the cache; then each face a car reaches, or a car left, gets the cached depth copied into
   * the atlas and the cars drawn over it. A face no car reaches keeps what it holds.
   */
  private drawLamps(
    frame: Frame,
    resources: LocalShadowResources,
    drawTile: (target: TargetRef, view: ViewRef, column: number, row: number, texels: number) => void,
  ): void {
    const { state } = frame.context;
    const atlas = resources.lamps!;
    const cache = resources.lampCache!;
    if (cache.target !== this.cacheStorage && this.freshRows.some((fresh) => !fresh)) {
      // Storage made again under rows thought cached: draw them all next frame.
      this.lampCache.reset();
    }
    this.cacheStorage = cache.target;
    const texels = lampFaceTexels;
    resources.lampStaticViews.forEach((faces, row) => {
      if (!faces) return;
      clearTile(frame, cache, 0, row, texels, lampColumns);
      faces.forEach((view, j) => {
        drawTile(cache, view, lampFaces[j], row, texels);
      });
    });
    const from = cache.target.framebuffer().framebuffer;
    const to = atlas.target.framebuffer().framebuffer;
    resources.lampViews.forEach((faces, row) => {
      const fresh = this.freshRows[row];
      faces.forEach((view, j) => {
        const { camera, batches } = view.view;
        const reach = batches.some((batch) => batch.count > 0);
        const memo = this.faceMemos[row * lampFaces.length + j];
        const still = memo.unchanged(camera.viewProjection, batches, this.under);
        const work = this.lampCache.faceWork(row, j, fresh, reach, still);
        const x = lampFaces[j] * texels;
        const y = row * texels;
        if (work.restore) state.blitDepthRegion(from, to, x, y, texels, texels);
        if (work.drawCars) drawTile(atlas, view, lampFaces[j], row, texels);
      });
    });
  }

  /** Forgets every map drawn (their pictures were lost): all drawn anew next frame. */
  private forget(): void {
    this.lampCache.reset();
    for (const memo of [...this.spotMemos, ...this.faceMemos]) memo.reset();
  }

  // THE RECEIVING HALF (ShadowSource), for the lit pass.

  declareReads(b: PassBuilder): LocalShadowReads {
    return {
      spots: this.spots.length > 0 ? b.read(`${spotShadowTarget}.depth`) : null,
      lamps: this.lamps.length > 0 ? b.read(`${lampShadowTarget}.depth`) : null,
    };
  }

  defines(): Record<string, boolean | number> {
    return { LOCAL_SHADOWS: true, MAX_SPOT_SHADOWS: maxSpotShadows, MAX_LAMP_SHADOWS: maxLampShadows };
  }

  bind(program: Program, frame: Frame, reads: unknown): void {
    const { spots, lamps } = reads as LocalShadowReads;
    const inverseView = mat4.invert(mat4.create(), this.cameraView);
    if (!inverseView) throw new Error("render: the camera's view matrix cannot be inverted");
    // View space → world → the light's clip space → [0, 1]³.
    const toUnit = mat4.fromValues(0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1);
    const m = mat4.create();
    this.spots.forEach((spot, i) => {
      mat4.multiply(m, spotShadowCamera(spot).viewProjection as mat4, inverseView);
      mat4.multiply(m, toUnit, m);
      this.spotMatrices.set(m, i * 16);
      this.spotShapes.set([Math.tan(spotShadowAngle(spot)), 0, 0, 0], i * 4);
    });
    const view = this.cameraView;
    this.lamps.forEach(({ index, lamp }, k) => {
      const [x, y, z] = lamp.position;
      this.lampFigures.set(
        [
          view[0] * x + view[4] * y + view[8] * z + view[12],
          view[1] * x + view[5] * y + view[9] * z + view[13],
          view[2] * x + view[6] * y + view[10] * z + view[14],
          index,
        ],
        k * 4,
      );
      this.lampRanges.set([lampShadowNear, lamp.range], k * 2);
    });
    // Both samplers are always bound (a sampler2DShadow must read a depth texture): an atlas not drawn
    // this frame is stood in for by the other.
    const spotTexture = (spots ?? lamps)!.target.depth!;
    const lampTexture = (lamps ?? spots)!.target.depth!;
    compareOn(frame, spotTexture, spotUnit);
    compareOn(frame, lampTexture, lampUnit);
    program.setInt('uSpotShadowAtlas', spotUnit);
    program.setInt('uLampShadowAtlas', lampUnit);
    program.setMat4Array('uSpotShadowMatrix', this.spotMatrices);
    program.setFloatArray('uSpotShadowShape', this.spotShapes, 4);
    program.setInt('uSpotShadowCount', this.spots.length);
    program.setFloatArray(
      'uSpotAtlasTiles',
      [spotColumns, Math.max(1, Math.ceil(this.spots.length / spotColumns))],
      2,
    );
    program.setFloatArray('uLampShadow', this.lampFigures, 4);
    program.setFloatArray('uLampShadowRange', this.lampRanges, 2);
    program.setInt('uLampShadowCount', this.lamps.length);
    program.setFloatArray('uLampAtlasTiles', [lampColumns, Math.max(1, this.lamps.length)], 2);
    program.setMat4('uLocalWorldFromView', inverseView as Float32Array);
    program.setMat4Array('uLampFaceRotation', this.rotations);
    program.setFloatArray('uLocalTexels', [spotShadowTexels, lampFaceTexels], 2);
  }

  release(frame: Frame, reads: unknown): void {
    const { spots, lamps } = reads as LocalShadowReads;
    const { gl } = frame.context;
    for (const [ref, unit] of [
      [spots, spotUnit],
      [lamps, lampUnit],
    ] as const) {
      if (!ref) continue;
      ref.target.depth!.bind(unit);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.NONE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    }
  }
}

/** A depth texture bound on `unit`, compared in hardware and filtered linearly (four tests blended). */
function compareOn(frame: Frame, texture: { bind(unit: number): void }, unit: number): void {
  const { gl } = frame.context;
  texture.bind(unit);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
}

/** Clears the depth of `columns` tiles from (column, row) of an atlas to 1 (the rest is kept). */
function clearTile(
  frame: Frame,
  atlas: TargetRef,
  column: number,
  row: number,
  texels: number,
  columns: number,
): void {
  const { gl, state } = frame.context;
  atlas.target.bind();
  state.prepareClear();
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(column * texels, row * texels, columns * texels, texels);
  gl.clearDepth(1);
  gl.clear(gl.DEPTH_BUFFER_BIT);
  gl.disable(gl.SCISSOR_TEST);
}
