import type { BookRaceFile } from './book-document';
import { checkBBox, checkStrip } from './checks';
import { defaultGroundSurface, defaultTrackSurface } from './defaults';
import type { Race, Tunnel } from './model';
import type { IssueCollector } from './race-error';
import { fnv1a32, nameFromFileName } from './race-id';
import { placeRace } from './race-placement';
import { areaLights, buildings, environment, materials, standingObjects } from './scenery';
import { toPoints } from './schema/common';
import { raceToBookFile } from './to-book';
import { trackFromCurbs } from './track';

/**
 * A race from the book's file (already through the schema). The book gives curbs only: the
 * centreline is their midpoints; checkpoints, grid, surfaces and sky take the defaults. The id is a
 * hash of the race as the book would write it, so converting and converting back keeps it.
 * Extensions are the file's top-level keys the book does not know (extensions.ts).
 * Returns undefined when an error was collected.
 */
export function raceFromBook(
  c: IssueCollector,
  file: BookRaceFile,
  extensions: Record<string, unknown> | undefined,
  fileName?: string,
): Race | undefined {
  const bbox = checkBBox(c, 'bbox', file.bbox) ? file.bbox : undefined;
  const track = trackFromCurbs(
    c,
    'track',
    toPoints(file.track.leftCurb),
    toPoints(file.track.rightCurb),
    defaultTrackSurface,
  );
  const tunnels: Tunnel[] = [];
  (file.tunnels ?? []).forEach((tunnel, i) => {
    const leftCurb = toPoints(tunnel.leftCurb);
    const rightCurb = toPoints(tunnel.rightCurb);
    if (checkStrip(c, `tunnels[${i}]`, leftCurb, rightCurb, { closed: false })) {
      tunnels.push({ height: tunnel.height, leftCurb, rightCurb });
    }
  });
  const scenery = {
    areaLights: areaLights(file.arealigths),
    lamps: standingObjects(c, 'lamps', bbox, file.lamps),
    trees: standingObjects(c, 'trees', bbox, file.trees),
    buildings: buildings(c, 'buildings', bbox, file.buildings),
  };
  const env = environment(c, 'weather', file.weather);
  if (!track || c.errors.length > 0) return undefined;

  const placement = placeRace(c, {
    track,
    tunnels,
    bbox,
    startPosition: file.startPosition,
    photoPosition: file.photoPosition,
    tunnelPath: (i) => `tunnels[${i}]`,
  });
  const race: Race = {
    id: '',
    name: nameFromFileName(fileName, 'Book race'),
    author: 'unknown',
    sourceFormat: 'book',
    bbox: file.bbox,
    startPosition: file.startPosition,
    photoPosition: file.photoPosition,
    observerPosition: file.observerPosition,
    track,
    tunnels,
    ...scenery,
    ...placement,
    groundSurface: defaultGroundSurface,
    materials: materials(),
    environment: env,
    ...(extensions ? { extensions } : {}),
  };
  race.id = `book-${fnv1a32(JSON.stringify(raceToBookFile(race)))
    .toString(16)
    .padStart(8, '0')}`;
  return race;
}
