import type { FormFactors } from './form-factors';
import type { Patches } from './patches';

/**
 * Solvers of the radiosity transport equation (book §11.2.2, 11.24), one per patch and channel:
 *   B_i = Bᵉ_i + ρ_i Σ_j F_{i→j} B_j.
 * Jacobi and Gauss–Seidel gather (every patch reads the others through its row of F); progressive
 * shooting (11.28) sends one patch's unshot radiosity at a time to everything it sees.
 */
export type RadiositySolver = 'jacobi' | 'gauss-seidel' | 'shooting';
export const radiositySolvers: readonly RadiositySolver[] = ['jacobi', 'gauss-seidel', 'shooting'];

export interface SolveOptions {
  solver: RadiositySolver;
  /** Stop when the measure of convergence falls below tolerance × the largest emitted radiosity. */
  tolerance?: number;
  /** Most iterations (sweeps for Jacobi and Gauss–Seidel, shots for shooting). */
  maxIterations?: number;
  /** Called after every iteration with its number (from 1) and its measure of convergence. */
  onIteration?: (iteration: number, residual: number) => void;
}

export interface RadiositySolution {
  /** 3 per patch: radiosity B (exitance; the radiance a diffuse patch shows is B/π). */
  radiosity: Float64Array;
  iterations: number;
  /**
   * Per iteration: Jacobi and Gauss–Seidel, the residual max |Bᵉ + ρFB − B| after it; shooting, the
   * largest unshot radiosity left, max over patches of ΔB_i·A_i/A_max (what is still to be sent).
   */
  residuals: number[];
  converged: boolean;
}

/** Bᵉ + ρ F B for patch i into out (3 channels). */
function gather(
  patches: Patches,
  formFactors: FormFactors,
  emitted: Float64Array,
  B: Float64Array,
  i: number,
  out: Float64Array,
): void {
  const { patches: js, values } = formFactors.row(i);
  let r = 0;
  let g = 0;
  let b = 0;
  for (let k = 0; k < js.length; k++) {
    const j = js[k] * 3;
    const f = values[k];
    r += f * B[j];
    g += f * B[j + 1];
    b += f * B[j + 2];
  }
  const rho = patches.reflectance;
  out[0] = emitted[i * 3] + rho[i * 3] * r;
  out[1] = emitted[i * 3 + 1] + rho[i * 3 + 1] * g;
  out[2] = emitted[i * 3 + 2] + rho[i * 3 + 2] * b;
}

/** max_i |Bᵉ + ρFB − B|: how far B is from solving the system. */
export function radiosityResidual(
  patches: Patches,
  formFactors: FormFactors,
  emitted: Float64Array,
  B: Float64Array,
): number {
  const next = new Float64Array(3);
  let worst = 0;
  for (let i = 0; i < patches.count; i++) {
    gather(patches, formFactors, emitted, B, i, next);
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(next[c] - B[i * 3 + c]));
  }
  return worst;
}

/**
 * Solves for B given the emitted radiosity Bᵉ (3 per patch: self-emission plus, in an open scene,
 * ρ times the direct light of the sun, sky and lamps, which are not patches).
 */
export function solveRadiosity(
  patches: Patches,
  formFactors: FormFactors,
  emitted: Float64Array,
  { solver, tolerance = 1e-4, maxIterations, onIteration }: SolveOptions,
): RadiositySolution {
  if (emitted.length !== patches.count * 3)
    throw new Error(`radiosity: ${emitted.length / 3} emitted values for ${patches.count} patches`);
  let largest = 0;
  for (const e of emitted) largest = Math.max(largest, e);
  const threshold = tolerance * largest;
  const residuals: number[] = [];
  const report = (residual: number) => {
    residuals.push(residual);
    onIteration?.(residuals.length, residual);
    return residual <= threshold;
  };
  if (solver === 'shooting') {
    const shot = shoot(patches, formFactors, emitted, maxIterations ?? 50 * patches.count, report);
    return { radiosity: shot.radiosity, iterations: residuals.length, residuals, converged: shot.converged };
  }
  const sweeps = maxIterations ?? 500;
  // Start from B = Bᵉ (the light before any bounce).
  let B = Float64Array.from(emitted);
  let next = new Float64Array(B.length);
  const value = new Float64Array(3);
  let converged = largest === 0;
  for (let k = 0; k < sweeps && !converged; k++) {
    if (solver === 'jacobi') {
      // Jacobi: every patch gathers from the previous sweep's B (B^{k+1} = Bᵉ + ρ F B^k).
      for (let i = 0; i < patches.count; i++) {
        gather(patches, formFactors, emitted, B, i, value);
        next.set(value, i * 3);
      }
      [B, next] = [next, B];
    } else if (solver === 'gauss-seidel') {
      // Gauss–Seidel: each patch gathers from B as it is now, values updated earlier in this sweep included.
      for (let i = 0; i < patches.count; i++) {
        gather(patches, formFactors, emitted, B, i, value);
        B.set(value, i * 3);
      }
    } else throw new Error(`radiosity: unknown solver "${solver}"`);
    converged = report(radiosityResidual(patches, formFactors, emitted, B));
  }
  return { radiosity: B, iterations: residuals.length, residuals, converged };
}

/**
 * Progressive refinement by shooting (book 11.28): the patch j with the most unshot power
 * ΔB_j·A_j sends it to every patch i it sees, ΔB_i += ρ_i ΔB_j F_{j→i} A_j/A_i (F_{i→j} by
 * reciprocity, but from j's own row: only the shooter's form factors are ever computed).
 */
function shoot(
  patches: Patches,
  formFactors: FormFactors,
  emitted: Float64Array,
  maxShots: number,
  report: (residual: number) => boolean,
): { radiosity: Float64Array; converged: boolean } {
  const { count, area, reflectance: rho } = patches;
  const B = Float64Array.from(emitted);
  const unshot = Float64Array.from(emitted);
  let largestArea = 0;
  for (let i = 0; i < count; i++) largestArea = Math.max(largestArea, area[i]);
  let converged = false;
  for (let shot = 0; shot < maxShots; shot++) {
    let j = -1;
    let most = 0;
    for (let i = 0; i < count; i++) {
      const power = (unshot[i * 3] + unshot[i * 3 + 1] + unshot[i * 3 + 2]) * area[i];
      if (power > most) {
        most = power;
        j = i;
      }
    }
    if (j < 0) {
      converged = true;
      break;
    }
    const { patches: receivers, values } = formFactors.row(j);
    const sent = [unshot[j * 3], unshot[j * 3 + 1], unshot[j * 3 + 2]];
    unshot[j * 3] = unshot[j * 3 + 1] = unshot[j * 3 + 2] = 0;
    for (let k = 0; k < receivers.length; k++) {
      const i = receivers[k];
      const scale = (values[k] * area[j]) / area[i];
      for (let c = 0; c < 3; c++) {
        const delta = rho[i * 3 + c] * sent[c] * scale;
        B[i * 3 + c] += delta;
        unshot[i * 3 + c] += delta;
      }
    }
    let left = 0;
    for (let i = 0; i < count; i++)
      for (let c = 0; c < 3; c++) left = Math.max(left, (unshot[i * 3 + c] * area[i]) / largestArea);
    if (report(left)) {
      converged = true;
      break;
    }
  }
  return { radiosity: B, converged };
}
