import { beckmann, geometricTerm } from '../brdf';
import { type LtcTable, ltcFloatsPerCell, ltcRowCosine } from './ltc-table';

/**
 * Fitting linearly transformed cosines (Heitz et al. 2016) to the specular lobe of our Cook–Torrance
 * model (brdf.ts; book chapter 6, the Cook–Torrance model: Beckmann's D, the geometric term with its
 * factor 2), Fresnel left out: f(L) = D G / (4 N·V) for L above the surface, a lobe in L for each view
 * angle θ_v and roughness. A clamped cosine D_o(ω) = max(0, z)/π pushed through a 3×3 matrix M is the
 * distribution D(ω) = D_o(M⁻¹ω / |M⁻¹ω|) · |det M⁻¹| / |M⁻¹ω|³; we look for the M whose D is nearest
 * to the lobe normalised to integrate to 1, as the paper does: M = [X Y Z] · [[m00, 0, m02], [0, m11, 0],
 * [0, 0, 1]] with Z the lobe's average direction, and the three numbers found by Nelder–Mead on
 * ∫ |D − lobe|³ dω, estimated with both distributions' samples (balance heuristic) on fixed stratified
 * grids: no random numbers, so the same code always writes the same table.
 */

type M3 = number[]; // row-major 3×3

/** The view direction of angle θ_v in the fit's frame (normal +z, eye in the xz plane towards +x). */
function viewOf(cosTheta: number): [number, number, number] {
  return [Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta)), 0, cosTheta];
}

/** The lobe f_r cos θ_i with Fresnel 1 and its sampling density, at a light direction L (unit). */
function lobeAt(
  V: readonly number[],
  lx: number,
  ly: number,
  lz: number,
  m: number,
  out: { value: number; pdf: number; fresnelWeight: number },
): void {
  let hx = V[0] + lx;
  let hy = V[1] + ly;
  let hz = V[2] + lz;
  const hl = Math.hypot(hx, hy, hz);
  if (hl < 1e-12) {
    out.value = 0;
    out.pdf = 0;
    out.fresnelWeight = 0;
    return;
  }
  hx /= hl;
  hy /= hl;
  hz /= hl;
  const nh = Math.max(hz, 1e-6);
  const vh = Math.max(V[0] * hx + V[1] * hy + V[2] * hz, 1e-6);
  const D = beckmann(nh, m);
  out.pdf = (D * nh) / (4 * vh);
  out.fresnelWeight = (1 - vh) ** 5;
  if (lz <= 0) {
    out.value = 0;
    return;
  }
  const nv = Math.max(V[2], 1e-4);
  out.value = (D * geometricTerm(nh, nv, lz, vh)) / (4 * nv);
}

/** A light direction drawn from the lobe (Beckmann half vectors, tan² θ_h = −m² ln(1 − u)), reflected about H. */
function sampleLobe(V: readonly number[], m: number, u1: number, u2: number, out: number[]): void {
  const tan2 = -m * m * Math.log(1 - u1);
  const cosH = 1 / Math.sqrt(1 + tan2);
  const sinH = Math.sqrt(Math.max(0, 1 - cosH * cosH));
  const phi = 2 * Math.PI * u2;
  const hx = sinH * Math.cos(phi);
  const hy = sinH * Math.sin(phi);
  const hz = cosH;
  const vh = V[0] * hx + V[1] * hy + V[2] * hz;
  out[0] = 2 * vh * hx - V[0];
  out[1] = 2 * vh * hy - V[1];
  out[2] = 2 * vh * hz - V[2];
}

function invert(a: M3): M3 {
  const [a00, a01, a02, a10, a11, a12, a20, a21, a22] = a;
  const c00 = a11 * a22 - a12 * a21;
  const c01 = a12 * a20 - a10 * a22;
  const c02 = a10 * a21 - a11 * a20;
  const det = a00 * c00 + a01 * c01 + a02 * c02;
  const k = 1 / det;
  return [
    c00 * k,
    (a02 * a21 - a01 * a22) * k,
    (a01 * a12 - a02 * a11) * k,
    c01 * k,
    (a00 * a22 - a02 * a20) * k,
    (a02 * a10 - a00 * a12) * k,
    c02 * k,
    (a01 * a20 - a00 * a21) * k,
    (a00 * a11 - a01 * a10) * k,
  ];
}

const determinant = (a: M3) =>
  a[0] * (a[4] * a[8] - a[5] * a[7]) -
  a[1] * (a[3] * a[8] - a[5] * a[6]) +
  a[2] * (a[3] * a[7] - a[4] * a[6]);

/** The LTC density of M⁻¹ at L (unit). */
export function ltcDensity(
  inverse: readonly number[],
  det: number,
  lx: number,
  ly: number,
  lz: number,
): number {
  const x = inverse[0] * lx + inverse[1] * ly + inverse[2] * lz;
  const y = inverse[3] * lx + inverse[4] * ly + inverse[5] * lz;
  const z = inverse[6] * lx + inverse[7] * ly + inverse[8] * lz;
  const l = Math.hypot(x, y, z);
  if (z <= 0) return 0;
  return ((z / l / Math.PI) * Math.abs(det)) / (l * l * l);
}

/** The transform of three parameters about the frame of average direction Z = (zx, 0, zz). */
function transformOf(p: readonly number[], zx: number, zz: number): M3 {
  const [m00, m11, m02] = p;
  // [X Y Z] with X = (zz, 0, −zx), Y = (0, 1, 0), times the scale-and-skew.
  return [zz * m00, 0, zz * m02 + zx, 0, m11, 0, -zx * m00, 0, -zx * m02 + zz];
}

/** Samples per side of each stratified grid the fit uses. */
const gridSide = 24;

interface Cell {
  V: [number, number, number];
  m: number;
  /** The lobe's integral with Fresnel 1 and with (1 − V·H)⁵. */
  norm: number;
  fresnel: number;
  /** The lobe's average direction in the xz plane. */
  zx: number;
  zz: number;
}

/** The lobe's integrals and average direction, by its own samples (a 64 × 64 grid). */
function measureLobe(cosTheta: number, m: number): Cell {
  const V = viewOf(cosTheta);
  const side = 64;
  const L = [0, 0, 0];
  const at = { value: 0, pdf: 0, fresnelWeight: 0 };
  let norm = 0;
  let fresnel = 0;
  let ax = 0;
  let az = 0;
  for (let i = 0; i < side; i++)
    for (let j = 0; j < side; j++) {
      sampleLobe(V, m, (i + 0.5) / side, (j + 0.5) / side, L);
      lobeAt(V, L[0], L[1], L[2], m, at);
      if (at.value <= 0 || at.pdf <= 0) continue;
      const w = at.value / at.pdf;
      norm += w;
      fresnel += w * at.fresnelWeight;
      ax += w * L[0];
      az += w * L[2];
    }
  const count = side * side;
  const al = Math.hypot(ax, az) || 1;
  return { V, m, norm: norm / count, fresnel: fresnel / count, zx: ax / al, zz: az / al };
}

/** ∫ |D_M − lobe/norm|³ dω, estimated with both distributions' samples. */
function fitError(cell: Cell, M: M3): number {
  const det = determinant(M);
  if (!(Math.abs(det) > 1e-12)) return Number.POSITIVE_INFINITY;
  const inverse = invert(M);
  const detInverse = 1 / det;
  const { V, m, norm } = cell;
  const at = { value: 0, pdf: 0, fresnelWeight: 0 };
  const L = [0, 0, 0];
  let error = 0;
  for (let i = 0; i < gridSide; i++)
    for (let j = 0; j < gridSide; j++) {
      const u1 = (i + 0.5) / gridSide;
      const u2 = (j + 0.5) / gridSide;
      // From the LTC: a cosine sample pushed through M.
      {
        const r = Math.sqrt(u1);
        const wx = r * Math.cos(2 * Math.PI * u2);
        const wy = r * Math.sin(2 * Math.PI * u2);
        const wz = Math.sqrt(Math.max(0, 1 - u1));
        let lx = M[0] * wx + M[1] * wy + M[2] * wz;
        let ly = M[3] * wx + M[4] * wy + M[5] * wz;
        let lz = M[6] * wx + M[7] * wy + M[8] * wz;
        const l = Math.hypot(lx, ly, lz);
        lx /= l;
        ly /= l;
        lz /= l;
        const q = ltcDensity(inverse, detInverse, lx, ly, lz);
        lobeAt(V, lx, ly, lz, m, at);
        const p = at.value / norm;
        const d = Math.abs(p - q);
        if (q + at.pdf > 0) error += (d * d * d) / (q + at.pdf);
      }
      // From the lobe.
      {
        sampleLobe(V, m, u1, u2, L);
        const q = ltcDensity(inverse, detInverse, L[0], L[1], L[2]);
        lobeAt(V, L[0], L[1], L[2], m, at);
        const p = at.value / norm;
        const d = Math.abs(p - q);
        if (q + at.pdf > 0) error += (d * d * d) / (q + at.pdf);
      }
    }
  return error / (gridSide * gridSide);
}

/** Nelder–Mead downhill simplex (deterministic), from `start` with steps `step`. */
export function nelderMead(
  f: (x: number[]) => number,
  start: readonly number[],
  step: number,
  iterations = 200,
  tolerance = 1e-7,
): number[] {
  const n = start.length;
  const points: number[][] = [[...start]];
  for (let k = 0; k < n; k++) {
    const p = [...start];
    p[k] += step;
    points.push(p);
  }
  const values = points.map(f);
  for (let it = 0; it < iterations; it++) {
    const order = values.map((_, i) => i).sort((a, b) => values[a] - values[b]);
    const sorted = order.map((i) => points[i]);
    const sortedValues = order.map((i) => values[i]);
    points.splice(0, points.length, ...sorted);
    values.splice(0, values.length, ...sortedValues);
    if (Math.abs(values[n] - values[0]) <= tolerance * (Math.abs(values[0]) + 1e-12)) break;
    const centroid = new Array(n).fill(0);
    for (let i = 0; i < n; i++) for (let k = 0; k < n; k++) centroid[k] += points[i][k] / n;
    const along = (t: number) => centroid.map((c, k) => c + t * (points[n][k] - c));
    const reflected = along(-1);
    const fr = f(reflected);
    if (fr < values[0]) {
      const expanded = along(-2);
      const fe = f(expanded);
      [points[n], values[n]] = fe < fr ? [expanded, fe] : [reflected, fr];
    } else if (fr < values[n - 1]) {
      [points[n], values[n]] = [reflected, fr];
    } else {
      const contracted = fr < values[n] ? along(-0.5) : along(0.5);
      const fc = f(contracted);
      if (fc < Math.min(fr, values[n])) [points[n], values[n]] = [contracted, fc];
      else {
        for (let i = 1; i <= n; i++) {
          points[i] = points[i].map((x, k) => points[0][k] + 0.5 * (x - points[0][k]));
          values[i] = f(points[i]);
        }
      }
    }
  }
  let best = 0;
  for (let i = 1; i <= n; i++) if (values[i] < values[best]) best = i;
  return points[best];
}

/** The shader's Beckmann m of a roughness (brdf.glsl: m = max(roughness², 0.03)). */
export const beckmannM = (roughness: number) => Math.max(roughness * roughness, 0.03);

export interface FittedCell {
  /** M⁻¹ scaled so its middle entry is 1: a, b, c, d of [[a, 0, b], [0, 1, 0], [c, 0, d]]. */
  inverse: [number, number, number, number];
  norm: number;
  fresnel: number;
  /** The fit's three parameters (the next cell starts from them). */
  parameters: number[];
}

/** Fits one cell (roughness, view cosine), starting from `start` (m00, m11, m02). */
export function fitLtcCell(roughness: number, cosTheta: number, start: readonly number[]): FittedCell {
  const cell = measureLobe(cosTheta, beckmannM(roughness));
  const isotropic = cosTheta > 0.9999;
  // Facing the eye the lobe is round: one parameter (m00 = m11, no skew).
  const parameters = isotropic
    ? (() => {
        const [x] = nelderMead(
          (p) => fitError(cell, transformOf([p[0], p[0], 0], cell.zx, cell.zz)),
          [start[0]],
          0.05 * Math.max(start[0], 0.05),
        );
        return [x, x, 0];
      })()
    : nelderMead(
        (p) => fitError(cell, transformOf(p, cell.zx, cell.zz)),
        start,
        0.05 * Math.max(start[0], 0.05),
      );
  const M = transformOf(parameters, cell.zx, cell.zz);
  const inverse = invert(M);
  const k = 1 / inverse[4];
  return {
    inverse: [inverse[0] * k, inverse[2] * k, inverse[6] * k, inverse[8] * k],
    norm: cell.norm,
    fresnel: cell.fresnel,
    parameters,
  };
}

/**
 * The whole table: from the roughest lobe facing the eye, towards smoother ones and grazing views, each
 * cell starting from its neighbour's fit (the paper's order: a smooth table, no cell stuck elsewhere).
 */
export function fitLtcTable(size: number, onRow?: (i: number) => void): LtcTable {
  const data = new Float32Array(size * size * ltcFloatsPerCell);
  let facing: number[] = [1, 1, 0];
  for (let i = size - 1; i >= 0; i--) {
    const roughness = i / (size - 1);
    let previous = facing;
    for (let j = 0; j < size; j++) {
      const fitted = fitLtcCell(roughness, ltcRowCosine(j, size), previous);
      previous = fitted.parameters;
      if (j === 0) facing = fitted.parameters;
      data.set([...fitted.inverse, fitted.norm, fitted.fresnel, 0, 0], (j * size + i) * ltcFloatsPerCell);
    }
    onRow?.(i);
  }
  return { size, data };
}
