import type { NetStatsFigures, RaceStatus } from '@nvmc/core';
import type { HudFigures } from './hud';

/** What the HUD reads of the session (the `Session` of session/session.ts fits). */
export interface HudSessionSource {
  readonly playerCarId: number;
  readonly playerCar: { speed: number };
  readonly laps: number;
  raceStatus(): RaceStatus;
  stats(): NetStatsFigures | null;
}

/** What the HUD reads of the renderer's last frame (the app's `renderFigures()` fits). */
export interface HudRenderSource {
  drawCalls: number;
  triangles: number;
  objectsDrawn: number;
  objectsCulled: number;
  camera: string;
  postTapsPerPixel?: number;
  impostors?: {
    meshes: number;
    clouds: number;
    billboards: number;
    cars?: number;
    refreshedThisFrame?: number;
  };
  radiosity?: {
    status: 'off' | 'baking' | 'ready';
    patches: number;
    iterations: number;
    residual: number;
    ms: number;
  };
}

/**
 * Fills the HUD's figures from the session and the last frame: speed (‖v‖ · 3.6, the book's
 * speedometer), lap (the one being driven, 1-based) and place from the standings, netcode figures.
 */
export function fillHudFigures(
  figures: HudFigures,
  session: HudSessionSource,
  render: HudRenderSource,
): void {
  figures.drawCalls = render.drawCalls;
  figures.triangles = render.triangles;
  figures.objectsDrawn = render.objectsDrawn;
  figures.objectsCulled = render.objectsCulled;
  figures.camera = render.camera;
  figures.postTaps = render.postTapsPerPixel ?? 0;
  figures.trees = render.impostors
    ? {
        meshes: render.impostors.meshes,
        clouds: render.impostors.clouds,
        billboards: render.impostors.billboards,
        cars: render.impostors.cars ?? 0,
        refreshed: render.impostors.refreshedThisFrame ?? 0,
      }
    : null;
  figures.radiosity = radiosityLine(render.radiosity);
  figures.speedKmh = session.playerCar.speed * 3.6;
  const status = session.raceStatus();
  const own = status.standings.find((standing) => standing.carId === session.playerCarId);
  figures.laps = session.laps;
  figures.lap = own ? Math.min(own.lap + 1, session.laps) : null;
  figures.position = own ? own.rank : null;
  figures.cars = own ? status.standings.length : null;
  figures.net = session.stats();
}

/** The radiosity bake's HUD line (chapter 11): baking with its sweeps so far, or ready; null when off. */
export function radiosityLine(bake: HudRenderSource['radiosity']): string | null {
  if (!bake || bake.status === 'off') return null;
  const sweeps = `${bake.iterations} sweep${bake.iterations === 1 ? '' : 's'}`;
  const residual = bake.iterations > 0 ? ` · residual ${bake.residual.toExponential(1)}` : '';
  return `${bake.status} · ${bake.patches.toLocaleString('en')} patches · ${sweeps}${residual} · ${(bake.ms / 1000).toFixed(1)} s`;
}
