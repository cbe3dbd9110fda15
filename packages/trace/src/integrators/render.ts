import type { Accelerator } from '../accel/accelerator';
import { PinholeCamera } from '../camera/pinhole-camera';
import { Ray } from '../geometry/ray';
import type { RadiosityMap } from '../radiosity/vertex-radiosity';
import type { HemisphereSampler } from '../sampling/hemisphere';
import { RandomStream } from '../sampling/random-stream';
import type { Rgb } from '../scene/materials';
import type { CameraPose, TraceScene } from '../scene/trace-scene';
import type { Integrator } from './integrator';
import { type CausticGather, PathTracer, type PathTracerOptions } from './path-tracer';
import { RadiosityView } from './radiosity-view';
import { WhittedTracer } from './whitted';

export type RenderMethod = 'path' | 'whitted' | 'photons' | 'radiosity';
export const renderMethods: readonly RenderMethod[] = ['path', 'whitted', 'photons', 'radiosity'];

export interface RenderOptions {
  width: number;
  height: number;
  samplesPerPixel?: number;
  seed?: number;
  method?: RenderMethod;
  sampler?: HemisphereSampler;
  path?: PathTracerOptions;
  /** `photons`: the caustic photon map (built once with `tracePhotons`) and its gather. */
  caustics?: CausticGather;
  /** `radiosity`: the solution to show (`computeRadiosity(...).map`). */
  radiosity?: RadiosityMap;
  /**
   * Jitter each sample's ray inside its pixel (antialiasing). Default: when there is more than one
   * sample a pixel; a progressive renderer that adds one-sample passes (the game's photo mode) sets it.
   */
  jitter?: boolean;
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
  radiosity?: RadiosityMap,
): Integrator {
  if (method === 'path') return new PathTracer(scene, { ...options, caustics: undefined });
  if (method === 'whitted') return new WhittedTracer(scene);
  if (method === 'photons') {
    if (!options.caustics)
      throw new Error('trace: method "photons" needs a caustic photon map (tracePhotons)');
    return new PathTracer(scene, options);
  }
  if (method === 'radiosity') {
    if (!radiosity)
      throw new Error('trace: method "radiosity" needs a radiosity solution (computeRadiosity)');
    return new RadiosityView(scene, radiosity);
  }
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
  const { width, height, onProgress } = options;
  const renderer = new RegionRenderer(scene, pose, options);
  const pixels = new Float32Array(width * height * 3);
  for (let y = 0; y < height; y++) {
    renderer.render(0, y, width, 1, pixels.subarray(y * width * 3, (y + 1) * width * 3));
    onProgress?.(y + 1, height);
  }
  return { width, height, pixels };
}

/**
 * Renders rectangles of one picture: the per-pixel loop that `renderPicture` runs row by row and a
 * worker runs tile by tile. The same code for both, so a pixel gets the same float operations in the
 * same order wherever it is rendered — which, with the keyed streams, makes the bytes identical.
 */
export class RegionRenderer {
  private readonly width: number;
  private readonly samplesPerPixel: number;
  private readonly seed: number;
  private readonly jitter: boolean;
  private readonly camera: PinholeCamera;
  private readonly integrator: Integrator;
  private readonly ray = new Ray();
  private readonly random = new RandomStream();
  private readonly estimate: Rgb = [0, 0, 0];

  constructor(scene: TraceScene, pose: CameraPose, options: RenderOptions) {
    const { width, height, samplesPerPixel = 16, seed = 1, method = 'path' } = options;
    this.width = width;
    this.samplesPerPixel = samplesPerPixel;
    this.seed = seed;
    this.jitter = options.jitter ?? samplesPerPixel > 1;
    this.camera = new PinholeCamera(pose, width, height);
    this.integrator = createIntegrator(
      scene,
      method,
      { sampler: options.sampler, ...options.path, caustics: options.caustics },
      options.radiosity,
    );
  }

  /** The w × h pixels from (x0, y0) into `out` (3 floats a pixel, rows of w from the top). */
  render(x0: number, y0: number, w: number, h: number, out: Float32Array): void {
    const { samplesPerPixel, seed, jitter, camera, integrator, ray, random, estimate } = this;
    for (let y = y0; y < y0 + h; y++) {
      for (let x = x0; x < x0 + w; x++) {
        const pixel = y * this.width + x;
        let r = 0;
        let g = 0;
        let b = 0;
        for (let s = 0; s < samplesPerPixel; s++) {
          random.reset(seed, pixel, s);
          // Whitted: one ray through the pixel centre for a single sample, jittered for more (antialiasing).
          const u = jitter ? random.float() : 0.5;
          const v = jitter ? random.float() : 0.5;
          camera.primaryRay(x, y, u, v, ray);
          integrator.radiance(ray, random, estimate);
          r += estimate[0];
          g += estimate[1];
          b += estimate[2];
        }
        const k = ((y - y0) * w + (x - x0)) * 3;
        out[k] = r / samplesPerPixel;
        out[k + 1] = g / samplesPerPixel;
        out[k + 2] = b / samplesPerPixel;
      }
    }
  }
}

/** The accelerator's stats, one line (for progress output). */
export function describeAccelerator(accelerator: Accelerator): string {
  return Object.entries(accelerator.stats)
    .map(([k, v]) => `${k} ${typeof v === 'number' && !Number.isInteger(v) ? v.toFixed(1) : v}`)
    .join(', ');
}
