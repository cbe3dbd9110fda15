import { defaultMaterials } from './defaults';
import type { Building, Race, SurfaceMaterial, SurfaceMaterialName, Vec3 } from './model';
import type { RaceFileV2, TrackV2, TunnelV2 } from './v2-document';

/**
 * A race as an `nvmc-race/2` file. Everything the race holds is written explicitly (start heading,
 * checkpoints, grid, environment), so reading the file back gives the same race; materials are
 * written only where they differ from `defaultMaterials`. A book race keeps its curbs (the
 * `leftCurb`/`rightCurb` form of the track) and its tunnels' own curbs.
 */

const flat = (points: readonly Vec3[]): number[] => points.flat();

function flatOutline(building: Building): number[] {
  const corners = building.listedClockwise ? [...building.outline].reverse() : building.outline;
  return corners.flatMap((k) => [k.x, k.y, k.z, k.h]);
}

function sameVec(a: readonly number[], b: readonly number[]): boolean {
  return a.length === b.length && a.every((v, i) => v === b[i]);
}

function materialOverrides(race: Race): RaceFileV2['materials'] | undefined {
  const overrides: NonNullable<RaceFileV2['materials']> = {};
  for (const name of Object.keys(defaultMaterials) as SurfaceMaterialName[]) {
    const base = defaultMaterials[name];
    const material = race.materials[name];
    const changed: Partial<SurfaceMaterial> = {};
    if (material.grip !== base.grip) changed.grip = material.grip;
    if (material.rollingDrag !== base.rollingDrag) changed.rollingDrag = material.rollingDrag;
    if (!sameVec(material.color, base.color)) changed.color = [...material.color];
    if (Object.keys(changed).length > 0) overrides[name] = changed;
  }
  return Object.keys(overrides).length > 0 ? overrides : undefined;
}

function trackV2(race: Race): TrackV2 {
  const { track } = race;
  if (!track.spline)
    return { leftCurb: flat(track.leftCurb), rightCurb: flat(track.rightCurb), surface: track.surface };
  const { controlPoints, widths, samplesPerSegment } = track.spline;
  return {
    centerline: {
      controlPoints: controlPoints.map((p): Vec3 => [...p]),
      widths: widths.every((w) => w === widths[0]) ? widths[0] : [...widths],
      samplesPerSegment,
    },
    surface: track.surface,
  };
}

/** The v2 file for a race. */
export function raceToV2File(race: Race): RaceFileV2 {
  const { weather, sky } = race.environment;
  const materials = materialOverrides(race);
  return {
    format: 'nvmc-race/2',
    id: race.id,
    name: race.name,
    author: race.author,
    ...(race.description !== undefined ? { description: race.description } : {}),
    ...(race.seed !== undefined ? { seed: race.seed } : {}),
    bbox: [...race.bbox],
    startPosition: [...race.startPosition],
    startHeading: race.startHeading,
    photoPosition: [...race.photoPosition],
    observerPosition: [...race.observerPosition],
    track: trackV2(race),
    tunnels: race.tunnels.map(
      (t): TunnelV2 =>
        t.range
          ? { height: t.height, from: t.range[0], to: t.range[1] }
          : { height: t.height, leftCurb: flat(t.leftCurb), rightCurb: flat(t.rightCurb) },
    ),
    areaLights: race.areaLights.map((l) => ({ frame: [...l.frame], size: [...l.size], color: [...l.color] })),
    lamps: race.lamps.map((l) => ({ position: [...l.position], height: l.height })),
    trees: race.trees.map((t) => ({ position: [...t.position], height: t.height })),
    buildings: race.buildings.map((b) => ({ outline: flatOutline(b) })),
    checkpoints: race.checkpoints.map((k) => k.index),
    startGrid: { slots: race.startGrid.length, ...race.startGridLayout },
    groundSurface: race.groundSurface,
    ...(materials ? { materials } : {}),
    environment: {
      timeOfDay: race.environment.timeOfDay,
      sky: { zenithColor: [...sky.zenithColor], horizonColor: [...sky.horizonColor] },
      weather: {
        sunLightDirection: [...(weather.sunLightDirectionAsWritten ?? weather.sunLightDirection)],
        cloudDensity: weather.cloudDensity,
        rainStrength: weather.rainStrength,
      },
    },
    ...(race.extensions ? { extensions: { ...race.extensions } } : {}),
  };
}
