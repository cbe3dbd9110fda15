import type { Building, Race, Vec3 } from '@nvmc/core';
import type { Mesh } from '../mesh';
import { indexArray } from '../mesh';

/** The panel's side, metres: the book's "2 × 2 meter glass panel" (8.6.2 Client Related, exercise 2). */
export const glassPanelSize = 2;

/** The panel's centre at most this far out of the building's wall, metres. */
const wallDistance = 3;

/**
 * Where the glass panel of exercise 8.6.2 #2 stands: upright on the ground in front of the wall of the
 * race's first building along the track (from the start position) that faces the road, at right angles
 * to that wall (a fin standing out of it), its face turned against the direction of the lap, so the cars
 * coming along the road light it with their headlights and the sun low along the street lights it too.
 * `corners` go round the quad: bottom-left, bottom-right, top-right, top-left seen from the side
 * `normal` points to, uv (0, 0), (1, 0), (1, 1), (0, 1).
 */
export interface GlassPanelPlacement {
  /** Index of the building it stands beside in `race.buildings`. */
  building: number;
  centre: Vec3;
  normal: Vec3;
  corners: [Vec3, Vec3, Vec3, Vec3];
}

/** The closest point to p on segment ab (horizontal plane), and its distance. */
function closestOnSegment(p: Vec3, a: Vec3, b: Vec3): { point: Vec3; distance: number } {
  const ex = b[0] - a[0];
  const ez = b[2] - a[2];
  const l2 = ex * ex + ez * ez;
  const t = l2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * ex + (p[2] - a[2]) * ez) / l2)) : 0;
  const point: Vec3 = [a[0] + ex * t, 0, a[2] + ez * t];
  return { point, distance: Math.hypot(p[0] - point[0], p[2] - point[2]) };
}

/** The wall of a building nearest the track's centreline: its ends and the centreline point it faces. */
function nearestWall(race: Race, building: Building) {
  const corners = building.outline.map((c): Vec3 => [c.x, 0, c.z]);
  let best = { distance: Infinity, wall: 0, point: [0, 0, 0] as Vec3, centreline: 0 };
  race.track.centerline.forEach((p, i) => {
    corners.forEach((a, k) => {
      const { point, distance } = closestOnSegment(p, a, corners[(k + 1) % corners.length]);
      if (distance < best.distance) best = { distance, wall: k, point, centreline: i };
    });
  });
  return { ...best, a: corners[best.wall], b: corners[(best.wall + 1) % corners.length] };
}

/**
 * The glass panel's place (exercise 8.6.2 #2), from the race alone, so every client puts it in the same
 * spot: the first building along the track from the start position (its nearest centreline point's
 * distance along the lap, counted from the start), the point of its outline nearest the centreline, and
 * the panel stood there at right angles to that wall, its centre half way to the road's edge (at least
 * 1.1 m out, so the 2 m panel clears the wall, and at most 3 m). Null for a race without buildings.
 */
export function glassPanelPlacement(race: Race): GlassPanelPlacement | null {
  const { track } = race;
  if (race.buildings.length === 0 || track.centerline.length === 0) return null;
  const start = nearestCentrelineIndex(race, race.startPosition);
  const alongFromStart = (i: number) =>
    (track.distances[i] - track.distances[start] + track.length) % track.length;
  const walls = race.buildings.map((b) => nearestWall(race, b));
  let first = 0;
  walls.forEach((w, i) => {
    if (alongFromStart(w.centreline) < alongFromStart(walls[first].centreline)) first = i;
  });
  const wall = walls[first];
  const n = track.centerline.length;
  const road = track.centerline[wall.centreline];
  const halfWidth = track.widths[wall.centreline] / 2;
  const along = [wall.b[0] - wall.a[0], wall.b[2] - wall.a[2]];
  const length = Math.hypot(along[0], along[1]);
  if (length === 0) throw new Error(`scene: glass panel: building ${first} has a wall of zero length`);
  const tangent: Vec3 = [along[0] / length, 0, along[1] / length];
  // Out of the wall towards the road, horizontal: the wall's normal on the road's side.
  let out: Vec3 = [-tangent[2], 0, tangent[0]];
  const toRoad = [road[0] - wall.point[0], road[2] - wall.point[2]];
  if (out[0] * toRoad[0] + out[2] * toRoad[1] < 0) out = [-out[0], 0, -out[2]];
  const gap = Math.max(0, wall.distance - halfWidth);
  const half = glassPanelSize / 2;
  const distance = Math.min(wallDistance, Math.max(half + 0.1, gap / 2));
  // The wall's point nearest the road, kept off the wall's ends.
  const t = Math.min(Math.max(0.5, tangentOffset(wall.a, wall.point, tangent)), Math.max(0.5, length - 0.5));
  const centre: Vec3 = [
    wall.a[0] + tangent[0] * t + out[0] * distance,
    half,
    wall.a[2] + tangent[2] * t + out[2] * distance,
  ];
  // Facing the cars that come along the lap: against the track's direction at that point.
  const next = track.centerline[(wall.centreline + 1) % n];
  const ahead = [next[0] - road[0], next[2] - road[2]];
  const normal: Vec3 =
    tangent[0] * ahead[0] + tangent[2] * ahead[1] > 0 ? [-tangent[0], 0, -tangent[2]] : tangent;
  // Seen from the side the normal points to (looking along −normal, y up), u runs to the viewer's
  // right: −normal × up.
  const right: Vec3 = [normal[2], 0, -normal[0]];
  const corner = (u: number, v: number): Vec3 => [
    centre[0] + right[0] * (u - 0.5) * glassPanelSize,
    v * glassPanelSize,
    centre[2] + right[2] * (u - 0.5) * glassPanelSize,
  ];
  return {
    building: first,
    centre,
    normal,
    corners: [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)],
  };
}

function tangentOffset(a: Vec3, p: Vec3, tangent: Vec3): number {
  return (p[0] - a[0]) * tangent[0] + (p[2] - a[2]) * tangent[2];
}

function nearestCentrelineIndex(race: Race, p: Vec3): number {
  let best = 0;
  race.track.centerline.forEach((c, i) => {
    const best2 = race.track.centerline[best];
    if (Math.hypot(c[0] - p[0], c[2] - p[2]) < Math.hypot(best2[0] - p[0], best2[2] - p[2])) best = i;
  });
  return best;
}

/**
 * The panel as a mesh in world space: one quad (two triangles), facing `normal` (counter-clockwise seen
 * from there), normals `normal`, uvs over the whole picture. One-sided: whoever draws it turns culling off
 * (a sheet has no back to keep).
 */
export function glassPanelMesh(placement: GlassPanelPlacement): Mesh {
  const positions = new Float32Array(placement.corners.flat());
  const normals = new Float32Array([0, 1, 2, 3].flatMap(() => placement.normal));
  const uvs = new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]);
  return { positions, normals, uvs, indices: indexArray([0, 1, 2, 0, 2, 3], 4), name: 'glassPanel' };
}
