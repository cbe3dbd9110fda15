// One render thread of `nvmc render --threads N` (Node worker_threads; loaded with tsx like the CLI).
// It builds its own copy of the scene from the description in workerData, then renders each tile the
// host posts and posts its pixels back (transferred, not copied), until the host terminates it.
import { parentPort, workerData } from 'node:worker_threads';
import { buildTraceScene, RegionRenderer, type Tile } from '@nvmc/trace';
import type { RenderJob } from './render-in-workers';

if (!parentPort) throw new Error('render-worker.ts runs as a worker thread of nvmc render');
const port = parentPort;
const job = workerData as RenderJob;
const scene = buildTraceScene(job.description, job.accelerator);
const renderer = new RegionRenderer(scene, job.pose, job.options);

port.on('message', (tile: Tile) => {
  const pixels = new Float32Array(tile.width * tile.height * 3);
  renderer.render(tile.x, tile.y, tile.width, tile.height, pixels);
  port.postMessage({ tile, pixels }, [pixels.buffer]);
});
port.postMessage('ready');
