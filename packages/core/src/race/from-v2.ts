import { checkBBox, checkStrip } from './checks';
import { defaultGroundSurface, defaultTrackSurface } from './defaults';
import { checkCheckpointIndices } from './derived';
import type { Race, Tunnel } from './model';
import type { IssueCollector } from './race-error';
import { placeRace } from './race-placement';
import { areaLights, buildings, environment, materials, standingObjects } from './scenery';
import { toPoints } from './schema/common';
import type { ParsedV2File } from './schema/v2-schema';
import { trackFromCurbs, trackFromSpline, tunnelOverRange } from './track';

/**
 * A race from an `nvmc-race/2` file (already through the schema): the track from its centreline
 * spline or its curbs, tunnels over centreline ranges or with curbs of their own, and whatever the
 * file leaves out from the defaults; `extensions` as extensions.ts gathered them. Returns undefined
 * when an error was collected.
 */
export function raceFromV2(
  c: IssueCollector,
  file: ParsedV2File,
  extensions: Record<string, unknown> | undefined,
): Race | undefined {
  const bbox = checkBBox(c, 'bbox', file.bbox) ? file.bbox : undefined;
  const surface = file.track.surface ?? defaultTrackSurface;
  const track = file.track.centerline
    ? trackFromSpline(c, 'track.centerline', file.track.centerline, surface)
    : trackFromCurbs(
        c,
        'track',
        toPoints(file.track.leftCurb ?? []),
        toPoints(file.track.rightCurb ?? []),
        surface,
      );

  const tunnels: Tunnel[] = [];
  (file.tunnels ?? []).forEach((tunnel, i) => {
    const path = `tunnels[${i}]`;
    if (tunnel.from !== undefined && tunnel.to !== undefined) {
      if (!track) return;
      const covered = tunnelOverRange(c, path, track, {
        from: tunnel.from,
        to: tunnel.to,
        height: tunnel.height,
      });
      if (covered) tunnels.push(covered);
      return;
    }
    const leftCurb = toPoints(tunnel.leftCurb ?? []);
    const rightCurb = toPoints(tunnel.rightCurb ?? []);
    if (checkStrip(c, path, leftCurb, rightCurb, { closed: false }))
      tunnels.push({ height: tunnel.height, leftCurb, rightCurb });
  });
  if (track && file.checkpoints)
    checkCheckpointIndices(c, 'checkpoints', file.checkpoints, track.centerline.length);

  const scenery = {
    areaLights: areaLights(file.areaLights),
    lamps: standingObjects(c, 'lamps', bbox, file.lamps),
    trees: standingObjects(c, 'trees', bbox, file.trees),
    buildings: buildings(c, 'buildings', bbox, file.buildings),
  };
  const env = environment(c, 'environment.weather', file.environment?.weather, file.environment);
  if (!track || c.errors.length > 0) return undefined;

  const placement = placeRace(c, {
    track,
    tunnels,
    bbox,
    startPosition: file.startPosition,
    photoPosition: file.photoPosition,
    startHeading: file.startHeading,
    checkpointIndices: file.checkpoints,
    startGrid: file.startGrid,
    tunnelPath: (i) => (tunnels[i].range ? undefined : `tunnels[${i}]`),
  });
  return {
    id: file.id,
    name: file.name,
    author: file.author,
    ...(file.description !== undefined ? { description: file.description } : {}),
    ...(file.seed !== undefined ? { seed: file.seed } : {}),
    sourceFormat: 'nvmc-race/2',
    bbox: file.bbox,
    startPosition: file.startPosition,
    photoPosition: file.photoPosition,
    observerPosition: file.observerPosition,
    track,
    tunnels,
    ...scenery,
    ...placement,
    groundSurface: file.groundSurface ?? defaultGroundSurface,
    materials: materials(file.materials),
    environment: env,
    ...(extensions ? { extensions } : {}),
  };
}
