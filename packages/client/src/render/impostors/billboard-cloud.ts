/**
 * Billboard clouds (book chapter 9, 9.2 Billboarding, "even better trees", client 9.3, Figures 9.10 and
 * 9.11, after Décoret et al.): a model replaced by a small set of planes, each textured with the part of
 * the model projected onto it. The planes are chosen greedily as Décoret et al. do: a plane is *valid*
 * for a triangle when all three of its vertices lie within ε of it; among candidate planes (every
 * triangle's own plane and a fixed set of directions, each at the offset that the most triangles accept)
 * take the one whose valid, not yet covered triangles have the largest area, give it those triangles,
 * and repeat until every triangle has a plane. A triangle's own plane is always valid for it, so the
 * loop ends, and every vertex of the model stays within ε of the plane that stands for it.
 */

export type Vec3 = [number, number, number];

/** One plane of the cloud: n·p = offset, with the triangles (indices into the model) it stands for. */
export interface CloudPlane {
  normal: Vec3;
  offset: number;
  triangles: number[];
}

/** The model as the cloud sees it: positions (x, y, z triples) and three vertex indices a triangle. */
export interface CloudModel {
  positions: ArrayLike<number>;
  indices: ArrayLike<number>;
}

/** Candidate directions besides the triangles' own normals: round the vertical and tilted up, both ways. */
function sampledDirections(): Vec3[] {
  const directions: Vec3[] = [[0, 1, 0]];
  for (const elevation of [0, 30, 60])
    for (let azimuth = 0; azimuth < 180; azimuth += 22.5) {
      const e = (elevation * Math.PI) / 180;
      const a = (azimuth * Math.PI) / 180;
      directions.push([Math.cos(e) * Math.cos(a), Math.sin(e), Math.cos(e) * Math.sin(a)]);
    }
  return directions;
}

function triangleVertex(model: CloudModel, t: number, k: number): Vec3 {
  const v = model.indices[3 * t + k];
  return [model.positions[3 * v], model.positions[3 * v + 1], model.positions[3 * v + 2]];
}

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** A triangle's unit normal and area (null normal for a degenerate one). */
function triangleNormal(model: CloudModel, t: number): { normal: Vec3 | null; area: number } {
  const a = triangleVertex(model, t, 0);
  const n = cross(sub(triangleVertex(model, t, 1), a), sub(triangleVertex(model, t, 2), a));
  const length = Math.hypot(n[0], n[1], n[2]);
  return { normal: length > 1e-12 ? [n[0] / length, n[1] / length, n[2] / length] : null, area: length / 2 };
}

/**
 * For one direction, the offset d that the largest area of `open` triangles accepts: triangle t accepts
 * every d in [max_t − ε, min_t + ε] (min/max of n·v over its vertices), an empty interval when its
 * vertices spread more than 2ε along n. A sweep over the intervals' ends finds the best d.
 */
function bestOffset(
  model: CloudModel,
  normal: Vec3,
  open: readonly number[],
  areas: Float64Array,
  epsilon: number,
): { offset: number; area: number } {
  const events: { at: number; delta: number }[] = [];
  for (const t of open) {
    let lo = Number.POSITIVE_INFINITY;
    let hi = Number.NEGATIVE_INFINITY;
    for (let k = 0; k < 3; k++) {
      const d = dot(normal, triangleVertex(model, t, k));
      lo = Math.min(lo, d);
      hi = Math.max(hi, d);
    }
    if (hi - lo > 2 * epsilon) continue;
    // A little weight for every triangle, so zero-area ones are still placed.
    const weight = areas[t] + 1e-9;
    events.push({ at: hi - epsilon, delta: weight }, { at: lo + epsilon, delta: -weight });
  }
  // Openings before closings at the same place: a triangle accepting exactly one d still counts.
  events.sort((a, b) => a.at - b.at || b.delta - a.delta);
  let best = { offset: 0, area: 0 };
  let area = 0;
  for (const event of events) {
    area += event.delta;
    if (area > best.area + 1e-12) best = { offset: event.at, area };
  }
  return best;
}

/** True when every vertex of triangle t lies within ε of the plane (the validity rule). */
export function planeAccepts(
  model: CloudModel,
  plane: { normal: Vec3; offset: number },
  t: number,
  epsilon: number,
): boolean {
  for (let k = 0; k < 3; k++)
    if (Math.abs(dot(plane.normal, triangleVertex(model, t, k)) - plane.offset) > epsilon + 1e-9)
      return false;
  return true;
}

/**
 * The billboard cloud of `model` within `epsilon` (the model's units): planes in the order they were
 * chosen, every triangle in exactly one plane's list, every vertex of it within ε of that plane.
 */
export function buildBillboardCloud(model: CloudModel, epsilon: number): CloudPlane[] {
  if (!(epsilon >= 0)) throw new Error(`billboard cloud: epsilon must be ≥ 0, got ${epsilon}`);
  if (model.indices.length % 3 !== 0)
    throw new Error(`billboard cloud: indices length ${model.indices.length} is not a multiple of 3`);
  const count = model.indices.length / 3;
  for (let i = 0; i < model.indices.length; i++)
    if (!(model.indices[i] >= 0 && 3 * model.indices[i] + 2 < model.positions.length))
      throw new Error(`billboard cloud: index ${model.indices[i]} at ${i} is outside the positions`);
  const areas = new Float64Array(count);
  const candidates: Vec3[] = sampledDirections();
  for (let t = 0; t < count; t++) {
    const { normal, area } = triangleNormal(model, t);
    areas[t] = area;
    // n and −n are the same plane: keep one of each pair (first non-zero component positive).
    if (normal) {
      const flip = normal[0] < -1e-9 || (Math.abs(normal[0]) <= 1e-9 && normal[1] < 0) ? -1 : 1;
      candidates.push([normal[0] * flip, normal[1] * flip, normal[2] * flip]);
    }
  }
  let open = Array.from({ length: count }, (_, t) => t);
  const planes: CloudPlane[] = [];
  while (open.length > 0) {
    let best: { normal: Vec3; offset: number; area: number } | null = null;
    for (const normal of candidates) {
      const found = bestOffset(model, normal, open, areas, epsilon);
      if (found.area > 0 && (!best || found.area > best.area + 1e-12)) best = { normal, ...found };
    }
    if (!best) {
      // Only degenerate triangles are left (their vertices on one line or one point): a plane through
      // that line holds all three, so each gets its own.
      const t = open[0];
      const a = triangleVertex(model, t, 0);
      const edge = [1, 2]
        .map((k) => sub(triangleVertex(model, t, k), a))
        .sort((e, f) => Math.hypot(...f) - Math.hypot(...e))[0];
      const across = cross(edge, Math.abs(edge[0]) > Math.abs(edge[1]) ? [0, 1, 0] : [1, 0, 0]);
      const length = Math.hypot(...across);
      const normal: Vec3 =
        length > 1e-12 ? [across[0] / length, across[1] / length, across[2] / length] : [0, 1, 0];
      planes.push({ normal, offset: dot(normal, a), triangles: [t] });
      open = open.slice(1);
      continue;
    }
    const plane = { normal: best.normal, offset: best.offset };
    const taken = open.filter((t) => planeAccepts(model, plane, t, epsilon));
    if (taken.length === 0) throw new Error('billboard cloud: the chosen plane accepts no triangle (a bug)');
    planes.push({ ...plane, triangles: taken });
    const takenSet = new Set(taken);
    open = open.filter((t) => !takenSet.has(t));
  }
  return planes;
}
