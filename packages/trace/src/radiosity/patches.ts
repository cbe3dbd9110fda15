import type { RandomStream } from '../sampling/random-stream';
import type { Material, Rgb } from '../scene/materials';
import type { TraceScene } from '../scene/trace-scene';

/**
 * The scene cut into radiosity patches (book §11.2.2 Radiosity, assumption 1: surfaces split into
 * flat patches of uniform radiosity). Each triangle of the scene is cut into n × n equal triangles
 * on a barycentric grid, n the smallest whole number that makes every piece's area ≤ `maxPatchArea`;
 * a ray hit (triangle, b1, b2) finds its patch with arithmetic, no search. Patches are one-sided: a
 * patch leaves light and gathers it on the side of its triangle's normal (the front).
 */
export interface Patches {
  count: number;
  /** Per scene triangle: the grid's divisions n, and the index of its first patch. */
  divisions: Int32Array;
  firstPatch: Int32Array;
  /** Per patch: the scene triangle it is cut from. */
  triangleOf: Int32Array;
  /** Per patch: 9 numbers, its corners. */
  corners: Float64Array;
  area: Float64Array;
  centroid: Float64Array;
  /** Per patch: unit normal (its triangle's front). */
  normal: Float64Array;
  /** Per patch, 3 channels: diffuse reflectance ρ, and the radiosity it emits itself, Bᵉ = π·Lₑ. */
  reflectance: Float64Array;
  emission: Float64Array;
}

export interface PatchOptions {
  /** Largest area of one patch, in the scene's units squared. */
  maxPatchArea: number;
}

/** The reflectance a radiosity patch gets from a material (radiosity assumption 2: flat, diffuse). */
export function diffuseReflectance(m: Material, out: Rgb): Rgb {
  if (m.kind === 'diffuse') for (let c = 0; c < 3; c++) out[c] = m.albedo[c];
  // A metal reflects about f0 of what falls on it; glass lets light through, which radiosity cannot
  // carry: it is counted as a dark diffuse surface.
  else if (m.kind === 'conductor') for (let c = 0; c < 3; c++) out[c] = m.f0[c];
  else for (let c = 0; c < 3; c++) out[c] = 0.04;
  return out;
}

/** Grid vertex (i, j) of triangle t (i steps along v0→v1, j along v0→v2, i + j ≤ n) into out at k. */
function gridPoint(
  p: Float64Array,
  t: number,
  n: number,
  i: number,
  j: number,
  out: Float64Array,
  k: number,
) {
  const b = t * 9;
  const u = i / n;
  const v = j / n;
  for (let a = 0; a < 3; a++)
    out[k + a] = p[b + a] + u * (p[b + 3 + a] - p[b + a]) + v * (p[b + 6 + a] - p[b + a]);
}

/**
 * Local index of a grid triangle: row i holds n − i "up" triangles (i, j), (i+1, j), (i, j+1) and
 * n − i − 1 "down" ones (i+1, j), (i+1, j+1), (i, j+1), interleaved; rows before i hold 2ni − i².
 */
export function gridTriangleIndex(n: number, i: number, j: number, down: boolean): number {
  return 2 * n * i - i * i + 2 * j + (down ? 1 : 0);
}

/** The grid coordinates (i, j, down) of the grid triangle that holds barycentrics (b1, b2). */
export function gridTriangleAt(
  n: number,
  b1: number,
  b2: number,
  out: { i: number; j: number; down: boolean; u: number; v: number },
) {
  const u = b1 * n;
  const v = b2 * n;
  const i = Math.max(0, Math.min(n - 1, Math.floor(u)));
  const j = Math.max(0, Math.min(n - 1 - i, Math.floor(v)));
  out.i = i;
  out.j = j;
  out.u = u - i;
  out.v = v - j;
  out.down = out.u + out.v > 1 && i + j <= n - 2;
  return out;
}

export function cutIntoPatches(scene: TraceScene, { maxPatchArea }: PatchOptions): Patches {
  if (!(maxPatchArea > 0 && Number.isFinite(maxPatchArea)))
    throw new Error(`radiosity: the largest patch area must be a positive number, got ${maxPatchArea}`);
  const triangles = scene.triangles.count;
  const divisions = new Int32Array(triangles);
  const firstPatch = new Int32Array(triangles);
  let count = 0;
  for (let t = 0; t < triangles; t++) {
    const n = Math.max(1, Math.ceil(Math.sqrt(scene.areas[t] / maxPatchArea) - 1e-9));
    divisions[t] = n;
    firstPatch[t] = count;
    count += n * n;
  }
  if (count > 4_000_000)
    throw new Error(
      `radiosity: ${count} patches at a largest patch area of ${maxPatchArea}: too many, give a larger one`,
    );
  const triangleOf = new Int32Array(count);
  const corners = new Float64Array(count * 9);
  const area = new Float64Array(count);
  const centroid = new Float64Array(count * 3);
  const normal = new Float64Array(count * 3);
  const reflectance = new Float64Array(count * 3);
  const emission = new Float64Array(count * 3);
  const p = scene.triangles.positions;
  const rho: Rgb = [0, 0, 0];
  for (let t = 0; t < triangles; t++) {
    const n = divisions[t];
    const material = scene.materials[scene.materialOf[t]];
    diffuseReflectance(material, rho);
    const e = material.emission;
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n - i; j++)
        for (const down of [false, true]) {
          if (down && i + j > n - 2) continue;
          const patch = firstPatch[t] + gridTriangleIndex(n, i, j, down);
          const k = patch * 9;
          if (down) {
            gridPoint(p, t, n, i + 1, j, corners, k);
            gridPoint(p, t, n, i + 1, j + 1, corners, k + 3);
            gridPoint(p, t, n, i, j + 1, corners, k + 6);
          } else {
            gridPoint(p, t, n, i, j, corners, k);
            gridPoint(p, t, n, i + 1, j, corners, k + 3);
            gridPoint(p, t, n, i, j + 1, corners, k + 6);
          }
          triangleOf[patch] = t;
          area[patch] = scene.areas[t] / (n * n);
          for (let a = 0; a < 3; a++) {
            centroid[patch * 3 + a] = (corners[k + a] + corners[k + 3 + a] + corners[k + 6 + a]) / 3;
            normal[patch * 3 + a] = scene.faceNormals[t * 3 + a];
            reflectance[patch * 3 + a] = rho[a];
            // Radiance Lₑ leaving a diffuse emitter is its radiosity over π (book: L = Φ/(πA)).
            emission[patch * 3 + a] = e ? Math.PI * e[a] : 0;
          }
        }
  }
  return { count, divisions, firstPatch, triangleOf, corners, area, centroid, normal, reflectance, emission };
}

const cell = { i: 0, j: 0, down: false, u: 0, v: 0 };

/** The patch a hit on triangle t at barycentrics (b1, b2) lands on. */
export function patchAt(patches: Patches, t: number, b1: number, b2: number): number {
  const n = patches.divisions[t];
  gridTriangleAt(n, b1, b2, cell);
  return patches.firstPatch[t] + gridTriangleIndex(n, cell.i, cell.j, cell.down);
}

/** A point uniformly distributed on patch `patch`, into out. */
export function samplePatch(
  patches: Patches,
  patch: number,
  random: RandomStream,
  out: Float64Array,
): Float64Array {
  const r1 = Math.sqrt(random.float());
  const r2 = random.float();
  const u = 1 - r1;
  const v = r1 * (1 - r2);
  const w = r1 * r2;
  const c = patches.corners;
  const k = patch * 9;
  for (let a = 0; a < 3; a++) out[a] = u * c[k + a] + v * c[k + 3 + a] + w * c[k + 6 + a];
  return out;
}
