import type { Rgb } from '../scene/materials';
import { gridTriangleAt, gridTriangleIndex, type Patches } from './patches';

/**
 * A radiosity solution as the camera sees it (book §11.2.2, rendering a precomputed solution): the
 * patches' radiosities averaged at the patch corners — weighted by area, over the patches that share
 * the corner and face the same way, so light does not bleed round a box's edge — and interpolated
 * across each patch (Gouraud, book ch. 6). Plain data (typed arrays), so it can be handed to worker
 * threads and written out for the game (`radiosityExport`).
 */
export interface RadiosityMap {
  /** Per scene triangle: grid divisions n (as `Patches`) and the first of its (n+1)(n+2)/2 grid vertices. */
  divisions: Int32Array;
  firstGridVertex: Int32Array;
  /** Per grid vertex: the welded vertex it is. */
  vertexOfGrid: Int32Array;
  /** Per welded vertex: position, unit normal and radiance B/π (3 each). */
  positions: Float32Array;
  normals: Float32Array;
  radiance: Float32Array;
  /** Per patch: its three welded corners. */
  patchCorners: Int32Array;
}

/** Local index of grid vertex (i, j), i + j ≤ n: rows before i hold Σ_{k<i} (n + 1 − k) vertices. */
function gridVertexIndex(n: number, i: number, j: number): number {
  return i * (n + 1) - (i * (i - 1)) / 2 + j;
}

/** Builds the map from the patches and their radiosity (3 per patch). */
export function radiosityMap(patches: Patches, radiosity: Float64Array): RadiosityMap {
  const triangles = patches.divisions.length;
  const firstGridVertex = new Int32Array(triangles);
  let grid = 0;
  for (let t = 0; t < triangles; t++) {
    firstGridVertex[t] = grid;
    const n = patches.divisions[t];
    grid += ((n + 1) * (n + 2)) / 2;
  }
  const vertexOfGrid = new Int32Array(grid).fill(-1);
  const weld = new Map<string, number>();
  const positions: number[] = [];
  const normals: number[] = [];
  const sums: number[] = [];
  // Welding tolerance relative to the scene's extent.
  let extent = 0;
  for (const c of patches.corners) extent = Math.max(extent, Math.abs(c));
  const step = Math.max(extent, 1) * 1e-6;
  const patchCorners = new Int32Array(patches.count * 3);
  const corner = (t: number, n: number, i: number, j: number, patch: number, slot: number) => {
    const g = firstGridVertex[t] + gridVertexIndex(n, i, j);
    if (vertexOfGrid[g] < 0) {
      const k = patch * 9 + slot * 3;
      const c = patches.corners;
      const nx = patches.normal[patch * 3];
      const ny = patches.normal[patch * 3 + 1];
      const nz = patches.normal[patch * 3 + 2];
      const key = `${Math.round(c[k] / step)},${Math.round(c[k + 1] / step)},${Math.round(c[k + 2] / step)},${Math.round(nx * 100)},${Math.round(ny * 100)},${Math.round(nz * 100)}`;
      let v = weld.get(key);
      if (v === undefined) {
        v = positions.length / 3;
        weld.set(key, v);
        positions.push(c[k], c[k + 1], c[k + 2]);
        normals.push(nx, ny, nz);
        sums.push(0, 0, 0, 0);
      }
      vertexOfGrid[g] = v;
    }
    return vertexOfGrid[g];
  };
  for (let t = 0; t < triangles; t++) {
    const n = patches.divisions[t];
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n - i; j++)
        for (const down of [false, true]) {
          if (down && i + j > n - 2) continue;
          const patch = patches.firstPatch[t] + gridTriangleIndex(n, i, j, down);
          // The corners in the order `cutIntoPatches` stored them.
          const ids = down
            ? [
                corner(t, n, i + 1, j, patch, 0),
                corner(t, n, i + 1, j + 1, patch, 1),
                corner(t, n, i, j + 1, patch, 2),
              ]
            : [
                corner(t, n, i, j, patch, 0),
                corner(t, n, i + 1, j, patch, 1),
                corner(t, n, i, j + 1, patch, 2),
              ];
          const a = patches.area[patch];
          for (let s = 0; s < 3; s++) {
            patchCorners[patch * 3 + s] = ids[s];
            const v = ids[s] * 4;
            for (let c = 0; c < 3; c++) sums[v + c] += a * radiosity[patch * 3 + c];
            sums[v + 3] += a;
          }
        }
  }
  const count = positions.length / 3;
  const radiance = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) {
    const w = sums[v * 4 + 3];
    for (let c = 0; c < 3; c++) radiance[v * 3 + c] = w > 0 ? sums[v * 4 + c] / w / Math.PI : 0;
  }
  return {
    divisions: patches.divisions,
    firstGridVertex,
    vertexOfGrid,
    positions: Float32Array.from(positions),
    normals: Float32Array.from(normals),
    radiance,
    patchCorners,
  };
}

const cell = { i: 0, j: 0, down: false, u: 0, v: 0 };

/** The Gouraud-interpolated radiance at barycentrics (b1, b2) of scene triangle t, into out. */
export function radianceAt(map: RadiosityMap, t: number, b1: number, b2: number, out: Rgb): Rgb {
  const n = map.divisions[t];
  gridTriangleAt(n, b1, b2, cell);
  const { i, j, u, v } = cell;
  const base = map.firstGridVertex[t];
  let a: number;
  let b: number;
  let c: number;
  let wa: number;
  let wb: number;
  let wc: number;
  if (cell.down) {
    // Corners (i+1, j), (i+1, j+1), (i, j+1); the point (i + u, j + v) with u + v > 1.
    a = gridVertexIndex(n, i + 1, j);
    b = gridVertexIndex(n, i + 1, j + 1);
    c = gridVertexIndex(n, i, j + 1);
    wa = 1 - v;
    wb = u + v - 1;
    wc = 1 - u;
  } else {
    a = gridVertexIndex(n, i, j);
    b = gridVertexIndex(n, i + 1, j);
    c = gridVertexIndex(n, i, j + 1);
    wa = 1 - u - v;
    wb = u;
    wc = v;
  }
  const r = map.radiance;
  const va = map.vertexOfGrid[base + a] * 3;
  const vb = map.vertexOfGrid[base + b] * 3;
  const vc = map.vertexOfGrid[base + c] * 3;
  for (let k = 0; k < 3; k++) out[k] = wa * r[va + k] + wb * r[vb + k] + wc * r[vc + k];
  return out;
}

/**
 * The solution as a mesh with vertex colours, for the game to draw later as baked light
 * (`?radiosity=1`): every patch a triangle of welded vertices, colours linear radiance (B/π, RGB).
 */
export interface RadiosityExport {
  format: 'nvmc-radiosity';
  version: 1;
  /** What the colours are. */
  colours: 'linear radiance B/π, RGB, the scene’s light units';
  vertexCount: number;
  triangleCount: number;
  positions: number[];
  normals: number[];
  radiance: number[];
  indices: number[];
}

export function radiosityExport(map: RadiosityMap): RadiosityExport {
  const round = (x: number) => Math.round(x * 1e6) / 1e6;
  return {
    format: 'nvmc-radiosity',
    version: 1,
    colours: 'linear radiance B/π, RGB, the scene’s light units',
    vertexCount: map.positions.length / 3,
    triangleCount: map.patchCorners.length / 3,
    positions: Array.from(map.positions, round),
    normals: Array.from(map.normals, round),
    radiance: Array.from(map.radiance, round),
    indices: Array.from(map.patchCorners),
  };
}
