/// <reference lib="webworker" />
// One Web Worker of the photo mode (issue 17, item 7: workers in the browser, tiles — here rows — handed
// out, results identical to one thread). It builds the frozen frame's scene from the job, then
// path-traces its rows one sample per pixel per pass, for ever, posting each pass; the page terminates
// it when the photo closes. Pass p uses seed p + 1: the keyed streams make a pixel's samples the same
// whichever worker renders it.
import { buildTraceScene, RegionRenderer, raceScene } from '@nvmc/trace';
import type { PhotoJob } from './photo-job';

export interface PhotoWorkerStart {
  job: PhotoJob;
  rows: number[];
}

export type PhotoWorkerMessage =
  | { kind: 'ready'; triangles: number; buildMs: number }
  | { kind: 'pass'; pass: number; rows: number[]; pixels: Float32Array }
  | { kind: 'error'; message: string };

const worker = self as unknown as DedicatedWorkerGlobalScope;

worker.onmessage = (event: MessageEvent<PhotoWorkerStart>) => {
  try {
    start(event.data);
  } catch (error) {
    worker.postMessage({ kind: 'error', message: (error as Error).message } satisfies PhotoWorkerMessage);
  }
};

function start({ job, rows }: PhotoWorkerStart): void {
  const built = performance.now();
  const description = raceScene(job.race, {
    carModel: job.carModel,
    cars: job.cars,
    sun: job.sun,
    sky: job.sky,
  });
  const scene = buildTraceScene(description, 'bvh');
  worker.postMessage({
    kind: 'ready',
    triangles: scene.triangles.count,
    buildMs: performance.now() - built,
  } satisfies PhotoWorkerMessage);
  const rowFloats = job.width * 3;
  let pass = 0;
  const runPass = () => {
    const renderer = new RegionRenderer(scene, job.pose, {
      width: job.width,
      height: job.height,
      samplesPerPixel: 1,
      seed: pass + 1,
      method: 'path',
      jitter: true,
    });
    const pixels = new Float32Array(rows.length * rowFloats);
    rows.forEach((y, k) => {
      renderer.render(0, y, job.width, 1, pixels.subarray(k * rowFloats, (k + 1) * rowFloats));
    });
    worker.postMessage({ kind: 'pass', pass, rows, pixels } satisfies PhotoWorkerMessage, [pixels.buffer]);
    pass++;
    // Yield between passes so a terminate() or a message is not held up by the next pass.
    setTimeout(runPass, 0);
  };
  runPass();
}
