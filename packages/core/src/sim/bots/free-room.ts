import type { Race } from '../../race/model';
import { staticShapesOfRace } from '../physics/static-fixtures';
import { emptyLocation, type TrackIndex } from '../physics/surface';

/**
 * How far sideways a bot may move off its racing line to pass, at each centreline point: the band
 * of lateral positions (from the centreline, > 0 left) where a car's centre clears the curbs' far
 * side, the lamp poles and trees beside the road, and the walls. Where a wall lines the road (a
 * tunnel, a building on the kerb) or the road is too narrow for two cars abreast, the band is the
 * line itself: no passing there. A path shifted to pass checks this band at every point ahead
 * (bot-driver.ts), so it is back on the line before a tunnel's mouth, not inside it.
 */
export interface FreeRoom {
  /** Most a car's centre may go left of the centreline at each point, metres (≥ the line's offset). */
  left: Float64Array;
  /** Most it may go right, metres, as a positive distance (≥ −the line's offset). */
  right: Float64Array;
}

export interface FreeRoomOptions {
  /** How far past the road's edge a car's centre may stray when nothing stands there, metres (< 0: inside). */
  shoulder?: number;
  /** Distance a car's centre keeps from a pole or a trunk, metres (half a car's width and a margin). */
  poleClearance?: number;
  /** Distance a car's centre keeps from a wall, metres (half a car's width and a margin). */
  wallClearance?: number;
  /** A band narrower than this (across) has no room for two cars abreast, metres. */
  narrowest?: number;
  /** Metres between the points sampled along a wall. */
  wallStep?: number;
}

/** The band each point of the line leaves for passing. `offset` is the racing line's offset per point. */
export function computeFreeRoom(
  race: Race,
  track: TrackIndex,
  offset: Float64Array,
  {
    shoulder = -0.7,
    poleClearance = 1.6,
    wallClearance = 2,
    narrowest = 5,
    wallStep = 0.5,
  }: FreeRoomOptions = {},
): FreeRoom {
  const widths = race.track.widths;
  const n = widths.length;
  const left = new Float64Array(n);
  const right = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    left[i] = widths[i] / 2 + shoulder;
    right[i] = widths[i] / 2 + shoulder;
  }
  const where = emptyLocation();
  // An obstacle located on segment i (between points i and i + 1) constrains both ends.
  const constrain = (segment: number, lateral: number, reach: number) => {
    for (const i of [segment, (segment + 1) % n]) {
      if (lateral >= 0) left[i] = Math.min(left[i], lateral - reach);
      else right[i] = Math.min(right[i], -lateral - reach);
    }
  };
  let hint = 0;
  for (const shape of staticShapesOfRace(race)) {
    if (shape.obstacle === 'bbox') continue;
    if (shape.kind === 'circle') {
      track.locate(shape.x, shape.z, hint, where);
      hint = where.segment;
      if (Math.abs(where.lateral) < where.halfWidth + poleClearance + shape.radius)
        constrain(where.segment, where.lateral, poleClearance + shape.radius);
      continue;
    }
    // Walls (tunnel sides, building faces): sampled along their length.
    const length = Math.hypot(shape.x2 - shape.x1, shape.z2 - shape.z1);
    const samples = Math.max(1, Math.ceil(length / wallStep));
    for (let k = 0; k <= samples; k++) {
      const f = k / samples;
      track.locate(shape.x1 + (shape.x2 - shape.x1) * f, shape.z1 + (shape.z2 - shape.z1) * f, hint, where);
      hint = where.segment;
      if (Math.abs(where.lateral) < where.halfWidth + wallClearance)
        constrain(where.segment, where.lateral, wallClearance);
    }
  }
  for (let i = 0; i < n; i++) {
    // Keep the line itself inside the band (it was laid inside the road's limits), and close the
    // band where there is a wall or no room for two abreast.
    if (left[i] + right[i] < narrowest) {
      left[i] = offset[i];
      right[i] = -offset[i];
    } else {
      left[i] = Math.max(left[i], offset[i]);
      right[i] = Math.max(right[i], -offset[i]);
    }
  }
  return { left, right };
}
