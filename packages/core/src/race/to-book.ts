import type { BookRaceFile } from './book-document';
import { withClosingPoint } from './closed-curbs';
import type { Building, Race, Vec3 } from './model';

/**
 * A race as the book's file (shared/formats/book-race-format.md), for the book's own client. The book
 * has no spline, surfaces, sky, checkpoints or grid: the curbs are written as sampled, tunnels over a
 * stretch of track as their own curbs. Values the loader normalised (outline winding, sun direction
 * length) are written as the original file had them.
 */

function flatOutline(building: Building): number[] {
  const corners = building.listedClockwise ? [...building.outline].reverse() : building.outline;
  return corners.flatMap((k) => [k.x, k.y, k.z, k.h]);
}

const flat = (points: readonly Vec3[]): number[] => points.flat();

/**
 * The book's file for a race. The track's curbs close their loop explicitly, the first point
 * repeated at the end, as the book's published races do, so the book's own clients read a file we
 * write the way they read theirs. Extensions (keys the book does not know) come back at the top level.
 */
export function raceToBookFile(race: Race): BookRaceFile & Record<string, unknown> {
  const { weather } = race.environment;
  return {
    startPosition: [...race.startPosition],
    photoPosition: [...race.photoPosition],
    observerPosition: [...race.observerPosition],
    bbox: [...race.bbox],
    track: {
      leftCurb: flat(withClosingPoint(race.track.leftCurb)),
      rightCurb: flat(withClosingPoint(race.track.rightCurb)),
    },
    tunnels: race.tunnels.map((t) => ({
      height: t.height,
      leftCurb: flat(t.leftCurb),
      rightCurb: flat(t.rightCurb),
    })),
    arealigths: race.areaLights.map((l) => ({ frame: [...l.frame], size: [...l.size], color: [...l.color] })),
    lamps: race.lamps.map((l) => ({ position: [...l.position], height: l.height })),
    trees: race.trees.map((t) => ({ position: [...t.position], height: t.height })),
    buildings: race.buildings.map((b) => ({ outline: flatOutline(b) })),
    weather: {
      sunLightDirection: [...(weather.sunLightDirectionAsWritten ?? weather.sunLightDirection)],
      cloudDensity: weather.cloudDensity,
      rainStrength: weather.rainStrength,
    },
    ...race.extensions,
  };
}
