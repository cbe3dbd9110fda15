import type { Race, Vec3 } from '@nvmc/core';
import type { ClientApp } from '../app';
import type { RadiosityFigures } from '../client-state';
import type { GLContext } from '../gl/context';
import { photoLighting } from '../photo/photo-job';
import type { DrawItem } from '../render/frame';
import { GpuMesh } from '../render/gpu-mesh';
import { skyAtHour } from '../render/lighting/time-of-day';
import { raceSurfaceMaps } from '../render/texturing/race-surface-maps';
import { loadRaceTextureImage, type RaceTextureName, raceTextures } from '../render/texturing/race-textures';
import type { Settings } from '../settings/settings';
import type { LogPanel } from '../ui/log-panel';
import { type BakedPart, type BakeRequest, readBakeReply } from './bake-protocol';
import { surfaceAlbedos } from './texture-albedo';

/** What a bake is of: the race, the hour (its sun and sky) and the patch size. */
export interface BakeInput {
  race: Race;
  timeOfDay: number;
  maxPatchArea: number;
  /** Chapter 7's textures on: the bake is of the textured surfaces (the façades) and their albedos. */
  textures: boolean;
}

/**
 * The textured surfaces' reflectances for the bake: each colour map the race uses, fetched and decoded
 * as the textured pass decodes it, and averaged in linear light (texture-albedo.ts).
 */
async function textureAlbedos(race: Race): Promise<BakeRequest['albedos']> {
  const maps = raceSurfaceMaps(race);
  const names = [...new Set(Object.values(maps).flatMap((m) => (m.baseColor ? [m.baseColor] : [])))];
  for (const name of names)
    if (!(name in raceTextures)) throw new Error(`radiosity bake: no race texture "${name}"`);
  const images = await Promise.all(names.map((name) => loadRaceTextureImage(name as RaceTextureName)));
  return surfaceAlbedos(maps, Object.fromEntries(names.map((name, i) => [name, images[i]])));
}

/**
 * The game's radiosity bake (issue 17, item 6; book chapter 11, "Radiosity"), loaded only with the
 * `radiosity` setting: solves the race's static scene in a Web Worker (bake-worker.ts) while the game
 * runs on, reports its progress (`figures`, shown in the developer HUD and `state().render.radiosity`),
 * and once ready gives the race's static draw items its meshes, cut on the patch grid, with the bake as
 * vertex colours: the baked irradiance, or B/π for the radiosity view.
 */
export class RadiosityBake {
  readonly input: BakeInput;
  private readonly worker: Worker;
  private readonly context: GLContext;
  private readonly startedAt = performance.now();
  private parts: BakedPart[] | null = null;
  private readonly meshes = new Map<string, GpuMesh>();
  private state: RadiosityFigures = { status: 'baking', patches: 0, iterations: 0, residual: 0, ms: 0 };
  error: string | null = null;

  constructor(context: GLContext, input: BakeInput, onReady: () => void, onError: (message: string) => void) {
    this.context = context;
    this.input = input;
    const weather = input.race.environment.weather;
    const sky = skyAtHour(input.timeOfDay, weather.sunLightDirection as Vec3, weather.cloudDensity);
    const lighting = photoLighting(sky, input.race.materials[input.race.groundSurface].color as Vec3);
    this.worker = new Worker(new URL('./bake-worker.ts', import.meta.url), { type: 'module' });
    const failed = (message: string) => {
      this.error = message;
      this.worker.terminate();
      onError(message);
    };
    this.worker.onmessage = (event: MessageEvent<unknown>) => {
      try {
        const reply = readBakeReply(event.data);
        if (reply.kind === 'error') return failed(`radiosity bake: ${reply.message}`);
        const { patches, iterations, residual } = reply;
        const ms = reply.kind === 'ready' ? reply.ms : performance.now() - this.startedAt;
        this.state = {
          status: reply.kind === 'ready' ? 'ready' : 'baking',
          patches,
          iterations,
          residual,
          ms,
        };
        if (reply.kind === 'ready') {
          this.parts = reply.parts;
          this.worker.terminate();
          onReady();
        }
      } catch (error) {
        failed((error as Error).message);
      }
    };
    this.worker.onerror = (event) => failed(event.message || 'radiosity bake: the worker failed to start');
    const albedos = input.textures ? textureAlbedos(input.race) : Promise.resolve(null);
    albedos.then(
      (albedos) =>
        this.worker.postMessage({
          kind: 'bake',
          race: input.race,
          ...lighting,
          maxPatchArea: input.maxPatchArea,
          albedos,
        } satisfies BakeRequest),
      (error: Error) => failed(`radiosity bake: the textures' albedos: ${error.message}`),
    );
  }

  /** Where the bake stands (for the HUD and `state().render.radiosity`). */
  get figures(): RadiosityFigures {
    return {
      ...this.state,
      ms: this.state.status === 'baking' ? performance.now() - this.startedAt : this.state.ms,
    };
  }

  /** True for a bake of this race, hour and patch size. */
  matches(input: BakeInput): boolean {
    return (
      this.input.race === input.race &&
      this.input.timeOfDay === input.timeOfDay &&
      this.input.maxPatchArea === input.maxPatchArea &&
      this.input.textures === input.textures
    );
  }

  /**
   * The race's draw items with the baked meshes in place of the static ones (by name), or the items as
   * they are until the bake is ready. `view`: colours for the radiosity view (B/π) rather than the
   * baked irradiance.
   */
  apply(items: readonly DrawItem[], view: boolean): DrawItem[] {
    const parts = this.parts;
    if (!parts) return [...items];
    return items.map((item) => {
      const part = parts.find((p) => p.name === item.mesh.name);
      return part ? { ...item, mesh: this.mesh(part, view) } : item;
    });
  }

  private mesh(part: BakedPart, view: boolean): GpuMesh {
    const key = `${part.name}.${view ? 'radiance' : 'irradiance'}`;
    let mesh = this.meshes.get(key);
    if (!mesh) {
      mesh = new GpuMesh(this.context, part.name, {
        positions: part.positions,
        normals: part.normals,
        ...(part.uvs ? { uvs: part.uvs } : {}),
        ...(part.tangents ? { tangents: part.tangents } : {}),
        indices: part.indices,
        colors: view ? part.radiance : part.colors,
      });
      this.meshes.set(key, mesh);
    }
    return mesh;
  }

  /** Stops a bake still running (the setting went off, or a new bake replaces this one). */
  stop(): void {
    this.worker.terminate();
  }
}

const off: RadiosityFigures = { status: 'off', patches: 0, iterations: 0, residual: 0, ms: 0 };

/**
 * The page's bake as the settings ask (main.ts calls `follow` when `radiosity`, the patch area, the hour,
 * the textures or the race change): starts, restarts or stops it, and gives the race its baked items when it is ready.
 */
export class RadiosityFollower {
  private bake: RadiosityBake | null = null;

  constructor(
    private readonly context: GLContext,
    private readonly app: Pick<ClientApp, 'replaceRaceItems' | 'radiosity'>,
    private readonly log: Pick<LogPanel, 'log'>,
    /** The race's items as they are drawn now (with the bake applied by `apply`). */
    private readonly raceItems: () => DrawItem[],
  ) {
    app.radiosity = () => this.bake?.figures ?? off;
  }

  /** The items with the bake's meshes once it is ready (for this race, with the radiosity on). */
  apply(race: Race, items: DrawItem[], settings: Settings): DrawItem[] {
    const bake = this.bake;
    return bake && settings.radiosity && bake.input.race === race
      ? bake.apply(items, settings.radiosityView)
      : items;
  }

  follow(race: Race, settings: Settings): void {
    const input = {
      race,
      timeOfDay: settings.timeOfDay,
      maxPatchArea: settings.radiosityPatchArea,
      textures: settings.textures,
    };
    const bake = this.bake;
    if (bake && settings.radiosity && bake.matches(input) && !bake.error) return;
    bake?.stop();
    this.bake = null;
    if (bake) this.app.replaceRaceItems(this.raceItems());
    if (!settings.radiosity) return;
    const started: RadiosityBake = new RadiosityBake(
      this.context,
      input,
      () => {
        if (this.bake !== started) return;
        const f = started.figures;
        this.log.log(
          `radiosity: ${f.patches} patches baked in ${(f.ms / 1000).toFixed(1)} s (${f.iterations} sweeps)`,
        );
        this.app.replaceRaceItems(this.raceItems());
      },
      (message) => this.log.log(message, 'error'),
    );
    this.bake = started;
    this.log.log(
      `radiosity: baking the race's static scene in a worker (patches ≤ ${input.maxPatchArea} m²)`,
    );
  }
}
