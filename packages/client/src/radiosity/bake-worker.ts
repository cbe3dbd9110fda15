/// <reference lib="webworker" />
// The radiosity bake's Web Worker (issue 17, item 6; book chapter 11, Global Illumination, "Radiosity"):
// the race's static scene cut into patches, lit by the hour's sun, sky and lamps, solved by Gauss–Seidel
// on Monte Carlo form factors, and the solution written onto the race's static meshes as vertex colours.
// It builds the trace scene from the race as the photo mode's workers do (bakeScene: raceScene,
// buildTraceScene), without the cars (they move: their light cannot be baked), and with the textured
// game's façades and texture albedos when the request has them. One request, progress after every
// sweep, one answer; the game terminates it when a new bake replaces it.
import {
  buildTraceScene,
  cutIntoPatches,
  directRadiosity,
  FormFactors,
  radiosityMap,
  solveRadiosity,
} from '@nvmc/trace';
import { type BakedPart, type BakeReply, type BakeRequest, readBakeRequest } from './bake-protocol';
import { bakeScene } from './bake-surfaces';
import { ambientIrradiance, bakedMesh, vertexMeans } from './baked-light';

const worker = self as unknown as DedicatedWorkerGlobalScope;

/** Monte Carlo rays per patch for its form factors, and points per patch for its direct light. */
const formFactorSamples = 64;
const directSamples = 8;

worker.onmessage = (event: MessageEvent<unknown>) => {
  try {
    bake(readBakeRequest(event.data));
  } catch (error) {
    worker.postMessage({ kind: 'error', message: (error as Error).message } satisfies BakeReply);
  }
};

function bake({ race, sun, sky, maxPatchArea, albedos }: BakeRequest): void {
  const started = performance.now();
  // The scene is the surfaces' meshes one after the other, then the tunnels' area lights (bakeScene).
  // Its materials are linear reflectances (sRGB colours decoded, or the textures' mean albedos), as the
  // raster frame lights them.
  const { description, surfaces } = bakeScene(race, { sun, sky }, albedos);
  const scene = buildTraceScene(description, 'bvh');
  const patches = cutIntoPatches(scene, { maxPatchArea });
  worker.postMessage({
    kind: 'progress',
    patches: patches.count,
    iterations: 0,
    residual: 0,
  } satisfies BakeReply);
  // B = Bᵉ + B′, B′ = ρ·H_direct + ρFB′ (trace/radiosity/radiosity.ts); the sky alone again for the
  // ambient term the bake replaces.
  const direct = directRadiosity(scene, patches, { samples: directSamples });
  const skyDirect = directRadiosity({ ...scene, sun: null, lamps: [], emitterTotal: 0 }, patches, {
    samples: directSamples,
  });
  const formFactors = new FormFactors(scene, patches, { method: 'mc', samples: formFactorSamples });
  const solution = solveRadiosity(patches, formFactors, direct, {
    solver: 'gauss-seidel',
    tolerance: 1e-3,
    maxIterations: 50,
    onIteration: (iterations, residual) =>
      worker.postMessage({
        kind: 'progress',
        patches: patches.count,
        iterations,
        residual,
      } satisfies BakeReply),
  });
  const B = solution.radiosity;
  for (let k = 0; k < B.length; k++) B[k] += patches.emission[k];
  const map = radiosityMap(patches, B);
  const vertices = map.positions.length / 3;
  const irradiance = vertexMeans(
    map.patchCorners,
    vertices,
    patches.area,
    ambientIrradiance(patches, formFactors, B, skyDirect),
  );
  const radiance = vertexMeans(
    map.patchCorners,
    vertices,
    patches.area,
    B.map((x) => x / Math.PI),
  );
  const parts: BakedPart[] = [];
  let first = 0;
  for (const { name, mesh } of surfaces) {
    const baked = bakedMesh(mesh, first, map, irradiance);
    parts.push({ name, ...baked, radiance: bakedMesh(mesh, first, map, radiance).colors });
    first += mesh.indices.length / 3;
  }
  const transfer = parts.flatMap((p) =>
    [p.positions, p.normals, p.uvs, p.tangents, p.indices, p.colors, p.radiance].flatMap((a) =>
      a ? [a.buffer] : [],
    ),
  );
  worker.postMessage(
    {
      kind: 'ready',
      patches: patches.count,
      iterations: solution.iterations,
      residual: solution.residuals.at(-1) ?? 0,
      ms: performance.now() - started,
      parts,
    } satisfies BakeReply,
    transfer,
  );
}
