import { Hit, type Ray } from '../geometry/ray';
import { type RadiosityMap, radianceAt } from '../radiosity/vertex-radiosity';
import type { RandomStream } from '../sampling/random-stream';
import { skyRadiance } from '../scene/lights';
import type { Rgb } from '../scene/materials';
import type { TraceScene } from '../scene/trace-scene';
import type { Integrator } from './integrator';

/**
 * Shows a radiosity solution from the camera (book §11.2.2, rendering with a precomputed solution):
 * the first surface a camera ray meets shows its Gouraud-interpolated radiance B/π — the solution is
 * view-independent, so nothing is traced beyond the first hit. The back of a patch shows black; rays
 * that leave the scene show the sky.
 */
export class RadiosityView implements Integrator {
  readonly name = 'radiosity';
  private readonly hit = new Hit();

  constructor(
    private readonly scene: TraceScene,
    private readonly map: RadiosityMap,
  ) {
    if (map.divisions.length !== scene.triangles.count)
      throw new Error(
        `trace: the radiosity solution has ${map.divisions.length} triangles, the scene ${scene.triangles.count}`,
      );
  }

  radiance(ray: Ray, _random: RandomStream, out: Rgb): Rgb {
    const { scene, hit } = this;
    hit.reset();
    const d = ray.direction;
    if (!scene.accelerator.intersect(ray, hit)) {
      if (!scene.sky) {
        out[0] = out[1] = out[2] = 0;
        return out;
      }
      const length = Math.hypot(d[0], d[1], d[2]);
      return skyRadiance(scene.sky, d[0] / length, d[1] / length, d[2] / length, out);
    }
    const t = hit.triangle;
    const fn = scene.faceNormals;
    if (fn[t * 3] * d[0] + fn[t * 3 + 1] * d[1] + fn[t * 3 + 2] * d[2] >= 0) {
      out[0] = out[1] = out[2] = 0;
      return out;
    }
    return radianceAt(this.map, t, hit.b1, hit.b2, out);
  }
}
