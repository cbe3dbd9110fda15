import type { Accelerator } from '../accel/accelerator';
import { PinholeCamera } from '../camera/pinhole-camera';
import { Ray } from '../geometry/ray';
import type { HemisphereSampler } from '../sampling/hemisphere';
import { RandomStream } from '../sampling/random-stream';
import type { Rgb } from '../scene/materials';
import type { CameraPose, TraceScene } from '../scene/trace-scene';
import type { Integrator } from './integrator';
import { PathTracer, type PathTracerOptions } from './path-tracer';
import { WhittedTracer } from './whitted';

export type RenderMethod = 'path' | 'whitted';
export const renderMethods: readonly RenderMethod[] = ['path', 'whitted'];

export interface RenderOptions {
  width: number;
  height: number;
  samplesPerPixel?: number;
  seed?: number;
  method?: RenderMethod;
  sampler?: HemisphereSampler;
  path?: PathTracerOptions;
  /** Called after each finished row with (rows done, rows). */
  onProgress?: (done: number, total: number) => void;
}

/** A linear RGB picture: 3 float32s per pixel, rows from the top. */
export interface Picture {
  width: number;
  height: number;
  pixels: Float32Array;
}

export function createIntegrator(
  scene: TraceScene,
  method: RenderMethod,
  options: PathTracerOptions = {},
): Integrator {
  if (method === 'path') return new PathTracer(scene, options);
  if (method === 'whitted') return new WhittedTracer(scene);
  throw new Error(`trace: unknown method "${method}" (expected ${renderMethods.join(', ')})`);
}

/**
 * The ray-traced image (book §11.2, Listing 11.7 and, for N samples a pixel, Listing 11.9): every
 * pixel's colour is the sum of N estimates divided by N — the printed listing assigns
 * `getPathColor(ray, scene)/N` instead of adding it. Sample s of pixel i draws from the random
 * stream keyed (seed, i, s) and jitters its ray inside the pixel with it, so the picture is the same
 * whatever order (or worker) renders the pixels in.
 */
export function renderPicture(scene: TraceScene, pose: CameraPose, options: RenderOptions): Picture {
  const { width, height, samplesPerPixel = 16, seed = 1, method = 'path', onProgress } = options;
  const camera = new PinholeCamera(pose, width, height);
  const integrator = createIntegrator(scene, method, { sampler: options.sampler, ...options.path });
  const pixels = new Float32Array(width * height * 3);
  const ray = new Ray();
  const random = new RandomStream();
  const estimate: Rgb = [0, 0, 0];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const pixel = y * width + x;
      let r = 0;
      let g = 0;
      let b = 0;
      for (let s = 0; s < samplesPerPixel; s++) {
        random.reset(seed, pixel, s);
        // Whitted: one ray through the pixel centre for a single sample, jittered for more (antialiasing).
        const u = samplesPerPixel === 1 ? 0.5 : random.float();
        const v = samplesPerPixel === 1 ? 0.5 : random.float();
        camera.primaryRay(x, y, u, v, ray);
        integrator.radiance(ray, random, estimate);
        r += estimate[0];
        g += estimate[1];
        b += estimate[2];
      }
      pixels[pixel * 3] = r / samplesPerPixel;
      pixels[pixel * 3 + 1] = g / samplesPerPixel;
      pixels[pixel * 3 + 2] = b / samplesPerPixel;
    }
    onProgress?.(y + 1, height);
  }
  return { width, height, pixels };
}

/** The accelerator's stats, one line (for progress output). */
export function describeAccelerator(accelerator: Accelerator): string {
  return Object.entries(accelerator.stats)
    .map(([k, v]) => `${k} ${typeof v === 'number' && !Number.isInteger(v) ? v.toFixed(1) : v}`)
    .join(', ');
}
