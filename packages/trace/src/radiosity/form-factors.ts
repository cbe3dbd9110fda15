import { Hit, offsetOrigin, Ray } from '../geometry/ray';
import { Frame } from '../sampling/frame';
import { sampleCosineHemisphere } from '../sampling/hemisphere';
import { RandomStream } from '../sampling/random-stream';
import type { TraceScene } from '../scene/trace-scene';
import { type Patches, patchAt, samplePatch } from './patches';

/**
 * Form factors (book §11.2.2, equation 11.19): F_{i→j}, the fraction of the light leaving patch i
 * that reaches patch j — purely geometric, with A_i F_{i→j} = A_j F_{j→i} (reciprocity). A row
 * F_{i→·} is computed only when a solver asks for it and kept: Jacobi and Gauss–Seidel ask for every
 * row, progressive shooting only for the rows of the patches it shoots from (the book's point about
 * shooting: only the shooter's form factors are needed). Rows are sparse: the patches seen from i.
 */
export interface FormFactorRow {
  patches: Int32Array;
  values: Float64Array;
}

export type FormFactorMethod = 'mc' | 'hemicube';
export const formFactorMethods: readonly FormFactorMethod[] = ['mc', 'hemicube'];

export interface FormFactorOptions {
  method: FormFactorMethod;
  /** Monte Carlo: rays cast from each patch. */
  samples?: number;
  /** Hemicube: cells along the top face's side (even); the side faces are resolution × resolution/2. */
  resolution?: number;
  seed?: number;
}

/** The rows of F, computed on demand by Monte Carlo ray casting or by a ray-cast hemicube. */
export class FormFactors {
  readonly method: FormFactorMethod;
  readonly samples: number;
  readonly resolution: number;
  readonly seed: number;
  /** Rays cast and rows computed so far (informative). */
  rays = 0;
  rowsComputed = 0;
  private readonly rows: (FormFactorRow | undefined)[];
  private readonly hemicube: HemicubeCells | null;
  private readonly scratch: Float64Array;
  private readonly touched: Int32Array;
  private readonly ray = new Ray();
  private readonly hit = new Hit();
  private readonly frame = new Frame();
  private readonly random = new RandomStream();
  private readonly point = new Float64Array(3);
  private readonly origin = new Float64Array(3);
  private readonly direction = new Float64Array(3);
  private readonly local = new Float64Array(3);

  constructor(
    private readonly scene: TraceScene,
    private readonly patches: Patches,
    { method, samples = 256, resolution = 32, seed = 1 }: FormFactorOptions,
  ) {
    if (!(Number.isInteger(samples) && samples >= 1))
      throw new Error(
        `radiosity: Monte Carlo form factors need a whole number of samples ≥ 1, got ${samples}`,
      );
    if (!(Number.isInteger(resolution) && resolution >= 2 && resolution % 2 === 0))
      throw new Error(
        `radiosity: the hemicube resolution must be an even whole number ≥ 2, got ${resolution}`,
      );
    this.method = method;
    this.samples = samples;
    this.resolution = resolution;
    this.seed = seed;
    this.rows = new Array(patches.count);
    this.hemicube = method === 'hemicube' ? hemicubeCells(resolution) : null;
    this.scratch = new Float64Array(patches.count);
    this.touched = new Int32Array(patches.count);
  }

  /** The row F_{i→·}. */
  row(i: number): FormFactorRow {
    let row = this.rows[i];
    if (!row) {
      row = this.hemicube ? this.hemicubeRow(i, this.hemicube) : this.monteCarloRow(i);
      this.rows[i] = row;
      this.rowsComputed++;
    }
    return row;
  }

  /** Adds `weight` to F_{i→j} for the patch j that the ray from `origin` along `direction` sees first. */
  private cast(weight: number, touchedCount: number): number {
    const { scene, patches, ray, hit, origin, direction } = this;
    ray.set(origin[0], origin[1], origin[2], direction[0], direction[1], direction[2]);
    hit.reset();
    this.rays++;
    if (!scene.accelerator.intersect(ray, hit)) return touchedCount;
    // Patches give off light from their front only: a hit on a triangle's back sees no patch.
    const fn = scene.faceNormals;
    const t = hit.triangle;
    if (fn[t * 3] * direction[0] + fn[t * 3 + 1] * direction[1] + fn[t * 3 + 2] * direction[2] >= 0)
      return touchedCount;
    const j = patchAt(patches, t, hit.b1, hit.b2);
    if (this.scratch[j] === 0) this.touched[touchedCount++] = j;
    this.scratch[j] += weight;
    return touchedCount;
  }

  private collect(touchedCount: number): FormFactorRow {
    const patches = Int32Array.from(this.touched.subarray(0, touchedCount)).sort();
    const values = new Float64Array(touchedCount);
    for (let k = 0; k < touchedCount; k++) {
      values[k] = this.scratch[patches[k]];
      this.scratch[patches[k]] = 0;
    }
    return { patches, values };
  }

  /**
   * Monte Carlo with ray-cast visibility: a point uniform on patch i and a direction in proportion
   * to cos θ_i (Listing 11.12's sampler) reach patch j with probability F_{i→j} (the inner integral
   * of 11.19 over the hemisphere is ∫ cos θ_i/π dω = 1), so F_{i→j} ≈ (rays that see j first)/N.
   * The visible patch is the nearest hit, so occlusion needs no separate shadow ray; rays that leave
   * the scene count for nothing (an open scene's rows sum to less than 1).
   */
  private monteCarloRow(i: number): FormFactorRow {
    const { patches, samples, random, point, frame, local, direction, origin } = this;
    random.reset(this.seed, i, 0x6666);
    const n = patches.normal;
    frame.set(n[i * 3], n[i * 3 + 1], n[i * 3 + 2]);
    let touched = 0;
    const weight = 1 / samples;
    for (let s = 0; s < samples; s++) {
      samplePatch(patches, i, random, point);
      sampleCosineHemisphere(random, local);
      frame.toWorld(local[0], local[1], local[2], direction);
      offsetOrigin(point, n.subarray(i * 3, i * 3 + 3), direction, origin);
      touched = this.cast(weight, touched);
    }
    return this.collect(touched);
  }

  /**
   * The hemicube at the patch's centre (book §11.2.2, "Hemisphere/hemicube form factors", 11.25–11.27):
   * every cell of the five faces is a direction; the patch seen through it (the nearest hit, as the
   * hemicube's z-buffer would find) gets the cell's delta form factor. Cast as rays, not rasterised.
   */
  private hemicubeRow(i: number, cells: HemicubeCells): FormFactorRow {
    const { patches, frame, direction, origin } = this;
    const n = patches.normal;
    frame.set(n[i * 3], n[i * 3 + 1], n[i * 3 + 2]);
    const centre = patches.centroid.subarray(i * 3, i * 3 + 3);
    const normal = n.subarray(i * 3, i * 3 + 3);
    let touched = 0;
    const d = cells.directions;
    for (let k = 0; k < cells.count; k++) {
      frame.toWorld(d[k * 3], d[k * 3 + 1], d[k * 3 + 2], direction);
      offsetOrigin(centre, normal, direction, origin);
      touched = this.cast(cells.delta[k], touched);
    }
    return this.collect(touched);
  }
}

/** The hemicube's cells: a direction (local frame, z the normal) and a delta form factor each. */
export interface HemicubeCells {
  count: number;
  directions: Float64Array;
  delta: Float64Array;
}

/**
 * The delta form factors of a hemicube of half-side 1 (book §11.2.2): a top-face cell (x, y, 1) of
 * area ΔA has ΔF = ΔA/(π(x² + y² + 1)²); a side-face cell (±1, y, z) or (x, ±1, z) has
 * ΔF = z·ΔA/(π(1 + y² + z²)²) (resp. x² for y²) — cos θ₁ cos θ₂/(π r²) at the cell's centre. They sum
 * to 1 (0.5541 on the top, 0.4459 on the four half sides) up to the cells' discretisation.
 */
export function hemicubeCells(resolution: number): HemicubeCells {
  const r = resolution;
  const half = r / 2;
  const count = r * r + 4 * r * half;
  const directions = new Float64Array(count * 3);
  const delta = new Float64Array(count);
  const cellArea = (2 / r) ** 2;
  let k = 0;
  const put = (x: number, y: number, z: number, value: number) => {
    directions[k * 3] = x;
    directions[k * 3 + 1] = y;
    directions[k * 3 + 2] = z;
    delta[k++] = value;
  };
  for (let a = 0; a < r; a++)
    for (let b = 0; b < r; b++) {
      const x = -1 + ((a + 0.5) * 2) / r;
      const y = -1 + ((b + 0.5) * 2) / r;
      put(x, y, 1, cellArea / (Math.PI * (x * x + y * y + 1) ** 2));
    }
  for (let a = 0; a < r; a++)
    for (let b = 0; b < half; b++) {
      const s = -1 + ((a + 0.5) * 2) / r;
      const z = ((b + 0.5) * 2) / r;
      const value = (z * cellArea) / (Math.PI * (1 + s * s + z * z) ** 2);
      put(1, s, z, value);
      put(-1, s, z, value);
      put(s, 1, z, value);
      put(s, -1, z, value);
    }
  return { count, directions, delta };
}

/**
 * The book's Listing 11.13, the Monte Carlo estimate of 11.19 for one pair of patches: N pairs of
 * points, uniform on patch i and on patch j; each adds cos θ_i cos θ_j V/(π R²). **Printed slips
 * fixed**: the listing takes the first cosine with n_j (it is n_i), and with points uniform on both
 * patches the estimate needs the factor A_j: F_{i→j} ≈ (A_j/N) Σ cos θ_i cos θ_j V/(π R²).
 * Visibility is a shadow ray from p_i to p_j (the book's `inShadow`).
 */
export function pairFormFactor(
  scene: TraceScene,
  patches: Patches,
  i: number,
  j: number,
  samples: number,
  random: RandomStream,
): number {
  const pi = new Float64Array(3);
  const pj = new Float64Array(3);
  const d = new Float64Array(3);
  const origin = new Float64Array(3);
  const ray = new Ray();
  const n = patches.normal;
  let sum = 0;
  for (let s = 0; s < samples; s++) {
    samplePatch(patches, i, random, pi);
    samplePatch(patches, j, random, pj);
    for (let a = 0; a < 3; a++) d[a] = pj[a] - pi[a];
    const R2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (R2 === 0) continue;
    const R = Math.sqrt(R2);
    const cosI = (d[0] * n[i * 3] + d[1] * n[i * 3 + 1] + d[2] * n[i * 3 + 2]) / R;
    const cosJ = -(d[0] * n[j * 3] + d[1] * n[j * 3 + 1] + d[2] * n[j * 3 + 2]) / R;
    if (cosI <= 0 || cosJ <= 0) continue;
    offsetOrigin(pi, n.subarray(i * 3, i * 3 + 3), d, origin);
    ray.set(origin[0], origin[1], origin[2], pj[0] - origin[0], pj[1] - origin[1], pj[2] - origin[2]);
    // The book's inShadow: something hit at 0 < t < 1 on the unnormalised segment to p_j.
    if (scene.accelerator.occluded(ray, 1 - 1e-6)) continue;
    sum += (cosI * cosJ) / (Math.PI * R2);
  }
  return (patches.area[j] * sum) / samples;
}
