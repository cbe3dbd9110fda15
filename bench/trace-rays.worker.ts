// One thread of bench:trace's "all threads" line: builds its own BVH over the race's triangles, makes
// its slice [from, to) of the shared rays (6 float64s each: origin, direction), and on every 'go'
// casts them all `rounds` times (the number it is sent) and answers with its hit count per round. The host times the pass from 'go' to the last answer.
import { readFileSync } from 'node:fs';
import { parentPort, workerData } from 'node:worker_threads';
import { parseRace } from '@nvmc/core';
import { Bvh, Hit, Ray, raceParts, triangleSet } from '@nvmc/trace';

interface RaysJob {
  raceFile: string;
  raceName: string;
  rays: SharedArrayBuffer;
  from: number;
  to: number;
}

if (!parentPort) throw new Error('trace-rays.worker.ts runs as a worker thread of bench:trace');
const port = parentPort;
const job = workerData as RaysJob;
const race = parseRace(readFileSync(job.raceFile), { fileName: job.raceName }).race;
const bvh = new Bvh(triangleSet(raceParts(race).map((p) => p.mesh)));
const shared = new Float64Array(job.rays);
const rays: Ray[] = [];
for (let i = job.from; i < job.to; i++) {
  const k = i * 6;
  rays.push(
    new Ray().set(shared[k], shared[k + 1], shared[k + 2], shared[k + 3], shared[k + 4], shared[k + 5]),
  );
}
const hit = new Hit();
port.on('message', (rounds: number) => {
  let hits = 0;
  for (let round = 0; round < rounds; round++)
    for (const ray of rays) if (bvh.intersect(ray, hit.reset())) hits++;
  port.postMessage(hits / rounds);
});
port.postMessage('ready');
