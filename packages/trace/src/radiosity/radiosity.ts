import type { TraceScene } from '../scene/trace-scene';
import { directRadiosity } from './direct-light';
import { type FormFactorMethod, FormFactors } from './form-factors';
import { cutIntoPatches, type Patches } from './patches';
import { type RadiositySolution, type RadiositySolver, solveRadiosity } from './solvers';
import { type RadiosityMap, radiosityMap } from './vertex-radiosity';

export interface RadiosityOptions {
  /** Largest patch area (scene units²). */
  maxPatchArea: number;
  formFactors?: FormFactorMethod;
  solver?: RadiositySolver;
  /** Monte Carlo form factors: rays per patch. */
  samples?: number;
  /** Hemicube cells along the top face. */
  resolution?: number;
  /** Points per patch for the direct light of the sun, sky and lamps. */
  directSamples?: number;
  tolerance?: number;
  maxIterations?: number;
  seed?: number;
  onIteration?: (iteration: number, residual: number) => void;
}

export interface RadiosityResult {
  patches: Patches;
  solution: RadiositySolution;
  map: RadiosityMap;
  /** Form-factor rows computed and rays cast for them. */
  rows: number;
  rays: number;
}

/**
 * Radiosity from start to end (book §11.2.2): patches, their emitted radiosity (with the direct light
 * of the non-patch lights), form factors on demand, the solver, and the vertex map the camera sees.
 */
export function computeRadiosity(scene: TraceScene, options: RadiosityOptions): RadiosityResult {
  const {
    maxPatchArea,
    formFactors: method = 'mc',
    solver = 'gauss-seidel',
    samples,
    resolution,
    directSamples,
    tolerance,
    maxIterations,
    seed = 1,
    onIteration,
  } = options;
  const patches = cutIntoPatches(scene, { maxPatchArea });
  // B = Bᵉ + B′ with B′ = ρ·H_direct + ρ F B′ (see directRadiosity): the solver finds the light
  // after the first bounce, and the emitters' own radiosity is added back at the end.
  const direct = directRadiosity(scene, patches, { samples: directSamples, seed });
  const formFactors = new FormFactors(scene, patches, { method, samples, resolution, seed });
  const solution = solveRadiosity(patches, formFactors, direct, {
    solver,
    tolerance,
    maxIterations,
    onIteration,
  });
  for (let k = 0; k < solution.radiosity.length; k++) solution.radiosity[k] += patches.emission[k];
  return {
    patches,
    solution,
    map: radiosityMap(patches, solution.radiosity),
    rows: formFactors.rowsComputed,
    rays: formFactors.rays,
  };
}
