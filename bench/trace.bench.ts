/**
 * `npm run bench:trace`: the ray tracer's acceleration structures on the race's triangles (issue 17,
 * Benchmark), one thread and all threads. Prints JSON lines:
 *
 *   {"bench":"trace.build","structure":"bvh","triangles":…,"ms":…,"msPerMillionTriangles":…,"nodes":…}
 *   {"bench":"trace.rays","structure":"bvh","rays":"coherent","threads":1,"triangles":…,"raysPerSec":…,"hitFraction":…}
 *
 * Scenes: the race alone (~11.6k triangles) and the race tiled `--tiles` × `--tiles` times side by side
 * (so the build figure per million triangles comes from a build of a size where it means something).
 * Rays: coherent = the primary rays of the photographer camera at 640×360 (pixel centres); incoherent =
 * one cosine-distributed diffuse bounce from each primary hit, from a fixed seed. Each ray set is cast
 * `--repeat` times after one untimed pass (the JIT), the best pass reported (others on the VM add noise).
 *
 * The same run measures three-mesh-bvh (a pinned dev dependency, used only here) on the same triangles
 * and rays: its build (SAH strategy, as ours) as `threeMeshBvhMs`, its `raycastFirst` (double-sided,
 * as our triangle test) as `threeMeshBvhRaysPerSec`, and `ratio` = ours ÷ theirs.
 *
 * All threads: the incoherent rays split evenly over --threads worker_threads (default: the available
 * cores), each with its own BVH over the same triangles; a pass (every thread casting its share
 * `rounds` = 4 times, so a pass is long beside the messages) is timed from starting every thread to the
 * last one finishing, best of --repeat after two untimed. The same harness on one worker gives
 * `oneWorkerRaysPerSec`, and `speedup` = all threads ÷ one worker.
 *
 * Options: --race=city, --tiles=4, --repeat=3, --threads=N, --grid (also time the uniform grid).
 */
import { readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { parseRace } from '@nvmc/core';
import { type Mesh, transformMesh } from '@nvmc/scene';
import {
  type Accelerator,
  Bvh,
  Frame,
  Hit,
  offsetOrigin,
  PinholeCamera,
  RandomStream,
  Ray,
  raceCameras,
  raceParts,
  sampleCosineHemisphere,
  triangleSet,
  UniformGrid,
} from '@nvmc/trace';
import { BufferAttribute, BufferGeometry, DoubleSide, Ray as ThreeRay, Vector3 } from 'three';
import { MeshBVH, SAH } from 'three-mesh-bvh';

function option(name: string, fallback: string): string {
  const prefix = `--${name}=`;
  return process.argv.find((arg) => arg.startsWith(prefix))?.slice(prefix.length) ?? fallback;
}
function positiveInteger(name: string, fallback: number): number {
  const value = Number(option(name, String(fallback)));
  if (!(Number.isInteger(value) && value > 0))
    throw new Error(`bench:trace: --${name} must be a positive integer`);
  return value;
}

const raceName = option('race', 'city');
const tiles = positiveInteger('tiles', 4);
const repeat = positiveInteger('repeat', 3);
const threads = positiveInteger('threads', availableParallelism());
const withGrid = process.argv.includes('--grid');
const root = fileURLToPath(new URL('../', import.meta.url));
const raceFile = join(root, 'races', `${raceName}.json`);
const race = parseRace(readFileSync(raceFile), { fileName: raceName }).race;
const meshes: Mesh[] = raceParts(race).map((p) => p.mesh);
const raceSet = triangleSet(meshes);

const [x0, , z0, x1, , z1] = race.bbox;
const tiled: Mesh[] = [];
for (let i = 0; i < tiles; i++)
  for (let j = 0; j < tiles; j++) {
    const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, i * (x1 - x0), 0, j * (z1 - z0), 1];
    for (const mesh of meshes) tiled.push(transformMesh(mesh, m));
  }
const tiledSet = triangleSet(tiled);

const print = (line: object) => process.stdout.write(`${JSON.stringify(line)}\n`);

for (const [label, set] of [
  ['race', raceSet],
  [`race×${tiles * tiles}`, tiledSet],
] as const) {
  const bvh = new Bvh(set);
  const ms = Number(bvh.stats.buildMs);
  const theirs = buildThreeMeshBvh(set.positions);
  print({
    bench: 'trace.build',
    structure: 'bvh',
    scene: label,
    triangles: set.count,
    ms: round(ms),
    msPerMillionTriangles: round((ms * 1e6) / set.count),
    nodes: bvh.stats.nodes,
    leaves: bvh.stats.leaves,
    maxDepth: bvh.stats.maxDepth,
    threeMeshBvhMs: round(theirs.ms),
    ratio: round(theirs.ms / ms),
  });
  if (withGrid) {
    const grid = new UniformGrid(set);
    print({
      bench: 'trace.build',
      structure: 'uniform-grid',
      scene: label,
      triangles: set.count,
      ms: round(Number(grid.stats.buildMs)),
      resolution: grid.stats.resolution,
      references: grid.stats.references,
    });
  }
}

// Ray sets on the race alone.
const bvh = new Bvh(raceSet);
const pose = raceCameras(race).find((c) => c.name === 'photographer');
if (!pose) throw new Error('bench:trace: the race has no photographer camera');
const camera = new PinholeCamera(pose, 640, 360);
const coherent: Ray[] = [];
for (let y = 0; y < 360; y++)
  for (let x = 0; x < 640; x++) coherent.push(camera.primaryRay(x, y, 0.5, 0.5, new Ray()));
const incoherent: Ray[] = [];
const random = new RandomStream(1, 0, 0);
const frame = new Frame();
const local = [0, 0, 0];
const world = [0, 0, 0];
const hit = new Hit();
for (const ray of coherent) {
  if (!bvh.intersect(ray, hit.reset())) continue;
  const p = ray.at(hit.t);
  const b = hit.triangle * 9;
  const q = raceSet.positions;
  const e1 = [q[b + 3] - q[b], q[b + 4] - q[b + 1], q[b + 5] - q[b + 2]];
  const e2 = [q[b + 6] - q[b], q[b + 7] - q[b + 1], q[b + 8] - q[b + 2]];
  const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
  const length = Math.hypot(n[0], n[1], n[2]);
  const d = ray.direction;
  const facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2] < 0 ? 1 : -1;
  frame.set((facing * n[0]) / length, (facing * n[1]) / length, (facing * n[2]) / length);
  sampleCosineHemisphere(random, local);
  frame.toWorld(local[0], local[1], local[2], world);
  incoherent.push(new Ray(offsetOrigin(p, [frame.nx, frame.ny, frame.nz], world), world));
}

/** three-mesh-bvh over the same triangles (float32 positions, as three.js stores them), and its build time. */
function buildThreeMeshBvh(positions: Float64Array): { bvh: MeshBVH; ms: number } {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(Float32Array.from(positions), 3));
  const started = performance.now();
  const bvh = new MeshBVH(geometry, { strategy: SAH });
  return { bvh, ms: performance.now() - started };
}

function timeThreeMeshBvh(bvh: MeshBVH, rays: Ray[]): { raysPerSec: number; hitFraction: number } {
  const threeRays = rays.map(
    (r) =>
      new ThreeRay(
        new Vector3(r.origin[0], r.origin[1], r.origin[2]),
        new Vector3(r.direction[0], r.direction[1], r.direction[2]).normalize(),
      ),
  );
  let best = Infinity;
  let hits = 0;
  for (let pass = 0; pass <= repeat; pass++) {
    hits = 0;
    const started = performance.now();
    for (const ray of threeRays) if (bvh.raycastFirst(ray, DoubleSide)) hits++;
    const ms = performance.now() - started;
    if (pass > 0) best = Math.min(best, ms);
  }
  return { raysPerSec: Math.round((rays.length * 1000) / best), hitFraction: round(hits / rays.length) };
}

function time(structure: Accelerator, rays: Ray[]): { raysPerSec: number; hitFraction: number } {
  let best = Infinity;
  let hits = 0;
  for (let pass = 0; pass <= repeat; pass++) {
    hits = 0;
    const started = performance.now();
    for (const ray of rays) if (structure.intersect(ray, hit.reset())) hits++;
    const ms = performance.now() - started;
    if (pass > 0) best = Math.min(best, ms);
  }
  return { raysPerSec: Math.round((rays.length * 1000) / best), hitFraction: round(hits / rays.length) };
}

const structures: [string, Accelerator][] = [['bvh', bvh]];
if (withGrid) structures.push(['uniform-grid', new UniformGrid(raceSet)]);
const threeMeshBvh = buildThreeMeshBvh(raceSet.positions).bvh;
for (const [kind, rays] of [
  ['coherent', coherent],
  ['incoherent', incoherent],
] as const) {
  const ours = time(bvh, rays);
  const theirs = timeThreeMeshBvh(threeMeshBvh, rays);
  print({
    bench: 'trace.rays',
    structure: 'bvh',
    rays: kind,
    threads: 1,
    triangles: raceSet.count,
    count: rays.length,
    ...ours,
    threeMeshBvhRaysPerSec: theirs.raysPerSec,
    threeMeshBvhHitFraction: theirs.hitFraction,
    ratio: round(ours.raysPerSec / theirs.raysPerSec),
  });
}
for (const [name, structure] of structures.slice(1)) {
  for (const [kind, rays] of [
    ['coherent', coherent],
    ['incoherent', incoherent],
  ] as const) {
    print({
      bench: 'trace.rays',
      structure: name,
      rays: kind,
      threads: 1,
      triangles: raceSet.count,
      count: rays.length,
      ...time(structure, rays),
    });
  }
}

/** The rays on `count` worker threads (an even split, one BVH each): best pass, all threads together. */
async function timeOnThreads(
  rays: Ray[],
  count: number,
): Promise<{ raysPerSec: number; hitFraction: number }> {
  const rounds = 4;
  const shared = new Float64Array(new SharedArrayBuffer(rays.length * 6 * 8));
  rays.forEach((r, i) => {
    shared.set(r.origin, i * 6);
    shared.set(r.direction, i * 6 + 3);
  });
  const url = new URL('./trace-rays.worker.js', import.meta.url);
  const workers = Array.from({ length: count }, (_, i) => {
    const from = Math.floor((rays.length * i) / count);
    const to = Math.floor((rays.length * (i + 1)) / count);
    return new Worker(url, {
      workerData: { raceFile, raceName, rays: shared.buffer, from, to },
      execArgv: [],
    });
  });
  const answers = () =>
    Promise.all(
      workers.map(
        (w) =>
          new Promise<unknown>((resolve, reject) => {
            w.once('message', resolve);
            w.once('error', reject);
          }),
      ),
    );
  try {
    await answers(); // every thread has built its BVH and its rays
    let best = Infinity;
    let hits = 0;
    for (let pass = -1; pass <= repeat; pass++) {
      const started = performance.now();
      const done = answers();
      for (const w of workers) w.postMessage(rounds);
      hits = ((await done) as number[]).reduce((a, b) => a + b, 0);
      const ms = performance.now() - started;
      if (pass > 0) best = Math.min(best, ms);
    }
    return {
      raysPerSec: Math.round((rays.length * rounds * 1000) / best),
      hitFraction: round(hits / rays.length),
    };
  } finally {
    await Promise.all(workers.map((w) => w.terminate()));
  }
}

const onOneWorker = await timeOnThreads(incoherent, 1);
const onThreads = await timeOnThreads(incoherent, threads);
print({
  bench: 'trace.rays',
  structure: 'bvh',
  rays: 'incoherent',
  threads,
  triangles: raceSet.count,
  count: incoherent.length,
  ...onThreads,
  oneWorkerRaysPerSec: onOneWorker.raysPerSec,
  speedup: round(onThreads.raysPerSec / onOneWorker.raysPerSec),
});

function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}
