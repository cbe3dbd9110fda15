import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import {
  type AcceleratorKind,
  type CameraPose,
  cutIntoTiles,
  defaultTileSize,
  type Picture,
  placeTile,
  type RenderOptions,
  type SceneDescription,
  type Tile,
  TileQueue,
} from '@nvmc/trace';

/**
 * `nvmc render --threads N` (issue 17, Parallel; Node only, so it lives here and not in @nvmc/trace):
 * N worker_threads, each with its own copy of the scene, take tiles from one TileQueue as they
 * finish the last one. Every pixel draws from its own keyed random streams (seed, pixel, sample) and
 * runs the same RegionRenderer code as one thread, so the picture is the same bytes for any N.
 */

/** What every worker gets in workerData (structured-cloned: plain data, no functions). */
export interface RenderJob {
  description: SceneDescription;
  accelerator: AcceleratorKind;
  pose: CameraPose;
  options: Omit<RenderOptions, 'onProgress'>;
}

export interface ParallelOptions {
  threads: number;
  tileSize?: number;
  /** Called after each finished tile with (tiles done, tiles). */
  onProgress?: (done: number, total: number) => void;
}

/** Cores this process may use: the default for --threads. */
export function defaultThreadCount(): number {
  return availableParallelism();
}

// The worker is TypeScript: its entry render-worker.js registers tsx, as packages/cli/bin/nvmc.js does.
const workerUrl = new URL('./render-worker.js', import.meta.url);

export function renderInWorkers(job: RenderJob, parallel: ParallelOptions): Promise<Picture> {
  const { width, height } = job.options;
  const { threads, tileSize = defaultTileSize, onProgress } = parallel;
  if (!(Number.isInteger(threads) && threads >= 1))
    throw new Error(`render: threads must be a positive integer, got ${threads}`);
  const queue = new TileQueue(cutIntoTiles(width, height, tileSize));
  const picture: Picture = { width, height, pixels: new Float32Array(width * height * 3) };
  const workers: Worker[] = [];
  return new Promise<Picture>((resolve, reject) => {
    let settled = false;
    const stop = (error?: Error) => {
      if (settled) return;
      settled = true;
      for (const worker of workers) void worker.terminate();
      if (error) reject(error);
      else resolve(picture);
    };
    const count = Math.min(threads, queue.tiles.length);
    for (let i = 0; i < count; i++) {
      // execArgv []: not the parent's flags (V8 heap flags such as the bin's --max-semi-space-size are
      // refused in a worker's execArgv, and under Vitest the parent's are Vitest's own).
      const worker = new Worker(workerUrl, { workerData: job, execArgv: [] });
      workers.push(worker);
      const handOut = () => {
        const tile = queue.take();
        if (tile) worker.postMessage(tile);
      };
      worker.on('message', (message: 'ready' | { tile: Tile; pixels: Float32Array }) => {
        if (message === 'ready') return handOut();
        placeTile(picture, message.tile, message.pixels);
        const last = queue.finish();
        onProgress?.(queue.done, queue.tiles.length);
        if (last) stop();
        else handOut();
      });
      worker.on('error', (error) => stop(new Error(`render: worker ${i} failed: ${error.message}`)));
      worker.on('exit', (code) => {
        if (!settled)
          stop(new Error(`render: worker ${i} exited (code ${code}) before the picture was done`));
      });
    }
  });
}
