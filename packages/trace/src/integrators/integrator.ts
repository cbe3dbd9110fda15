import type { Ray } from '../geometry/ray';
import type { RandomStream } from '../sampling/random-stream';
import type { Rgb } from '../scene/materials';

/** Radiance arriving along a camera ray, one estimate (book Listing 11.7: `getColor(ray, scene)`). */
export interface Integrator {
  readonly name: string;
  radiance(ray: Ray, random: RandomStream, out: Rgb): Rgb;
}
