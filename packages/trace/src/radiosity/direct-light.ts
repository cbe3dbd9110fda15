import { offsetOrigin, Ray } from '../geometry/ray';
import { Frame } from '../sampling/frame';
import { sampleCosineHemisphere } from '../sampling/hemisphere';
import { RandomStream } from '../sampling/random-stream';
import { lampEmission, skyRadiance } from '../scene/lights';
import type { Rgb } from '../scene/materials';
import type { TraceScene } from '../scene/trace-scene';
import { type Patches, samplePatch } from './patches';

export interface DirectLightOptions {
  /** Points (and light directions) per patch. */
  samples?: number;
  seed?: number;
}

/**
 * The radiosity each patch reflects straight from the lights, ρ·H, H the irradiance from the
 * emissive triangles, the sun (a disc), the sky and the point lamps, averaged over points of the
 * patch with a shadow ray each (light sampling, as the path tracer's next-event estimation).
 *
 * Why not leave the emitters to the form factors, as 11.24 does with Bᵉ = π·Lₑ? Because the first
 * bounce is where the light is most uneven: a small light (the Cornell box's is 2.4 % of its
 * ceiling) is hit by few of a patch's form-factor rays, so ρ F Bᵉ is noisy patch to patch. The
 * system is the same, rewritten for the light after the first bounce: with B = Bᵉ + B′,
 * B′ = ρ F Bᵉ + ρ F B′, and ρ F Bᵉ is what this function computes better (`computeRadiosity`).
 * The sun, the sky and the lamps are not patches and have no other way in.
 */
export function directRadiosity(
  scene: TraceScene,
  patches: Patches,
  { samples = 16, seed = 1 }: DirectLightOptions = {},
): Float64Array {
  const emitted = new Float64Array(patches.count * 3);
  const { sun, sky, lamps } = scene;
  if (!sun && !sky && lamps.length === 0 && scene.emitterTotal === 0) return emitted;
  const random = new RandomStream();
  const frame = new Frame();
  const sunFrame = sun ? new Frame().set(sun.direction[0], sun.direction[1], sun.direction[2]) : null;
  const ray = new Ray();
  const point = new Float64Array(3);
  const origin = new Float64Array(3);
  const wi = new Float64Array(3);
  const local = new Float64Array(3);
  const L: Rgb = [0, 0, 0];
  const H = [0, 0, 0];
  const n = patches.normal;
  const shadowed = (tMax: number) => {
    offsetOrigin(point, normal, wi, origin);
    ray.set(origin[0], origin[1], origin[2], wi[0], wi[1], wi[2]);
    return scene.accelerator.occluded(ray, tMax);
  };
  let normal = n.subarray(0, 3);
  for (let i = 0; i < patches.count; i++) {
    normal = n.subarray(i * 3, i * 3 + 3);
    frame.set(normal[0], normal[1], normal[2]);
    random.reset(seed, i, 0x1d1d);
    H[0] = H[1] = H[2] = 0;
    for (let s = 0; s < samples; s++) {
      samplePatch(patches, i, random, point);
      if (sun && sunFrame) {
        const cosMax = Math.cos(sun.angularRadius);
        const cosT = 1 - random.float() * (1 - cosMax);
        const sinT = Math.sqrt(Math.max(0, 1 - cosT * cosT));
        const phi = 2 * Math.PI * random.float();
        sunFrame.toWorld(sinT * Math.cos(phi), sinT * Math.sin(phi), cosT, wi);
        const cos = wi[0] * normal[0] + wi[1] * normal[1] + wi[2] * normal[2];
        if (cos > 0 && !shadowed(Infinity)) for (let c = 0; c < 3; c++) H[c] += sun.irradiance[c] * cos;
      }
      if (sky) {
        // Cosine-distributed directions: H = π · mean(L) over those that reach the sky.
        sampleCosineHemisphere(random, local);
        frame.toWorld(local[0], local[1], local[2], wi);
        if (!shadowed(Infinity)) {
          skyRadiance(sky, wi[0], wi[1], wi[2], L);
          for (let c = 0; c < 3; c++) H[c] += Math.PI * L[c];
        }
      }
      if (lamps.length > 0) {
        // One lamp a sample, picked uniformly, its share times the number of lamps.
        const lamp = lamps[Math.min(lamps.length - 1, Math.floor(random.float() * lamps.length))];
        for (let a = 0; a < 3; a++) wi[a] = lamp.position[a] - point[a];
        const r2 = wi[0] * wi[0] + wi[1] * wi[1] + wi[2] * wi[2];
        const r = Math.sqrt(r2);
        for (let a = 0; a < 3; a++) wi[a] /= r;
        const cos = wi[0] * normal[0] + wi[1] * normal[1] + wi[2] * normal[2];
        const share = lampEmission(lamp, -wi[0], -wi[1], -wi[2]);
        if (cos > 0 && share > 0 && !shadowed(r * (1 - 1e-6)))
          for (let c = 0; c < 3; c++) H[c] += (share * lamp.intensity[c] * cos * lamps.length) / r2;
      }
      if (scene.emitterTotal > 0) {
        // One emissive triangle by area × power (density per area power/total), a uniform point on it.
        const pick = random.float() * scene.emitterTotal;
        let lo = 0;
        let hi = scene.emitterCdf.length - 1;
        while (lo < hi) {
          const mid = (lo + hi) >> 1;
          if (scene.emitterCdf[mid] <= pick) lo = mid + 1;
          else hi = mid;
        }
        const t = scene.emitters[lo];
        const q = scene.triangles.positions;
        const r1 = Math.sqrt(random.float());
        const r2 = random.float();
        for (let a = 0; a < 3; a++)
          wi[a] =
            (1 - r1) * q[t * 9 + a] +
            r1 * (1 - r2) * q[t * 9 + 3 + a] +
            r1 * r2 * q[t * 9 + 6 + a] -
            point[a];
        const r2d = wi[0] * wi[0] + wi[1] * wi[1] + wi[2] * wi[2];
        const r = Math.sqrt(r2d);
        for (let a = 0; a < 3; a++) wi[a] /= r;
        const fn = scene.faceNormals;
        const cosLight = -(wi[0] * fn[t * 3] + wi[1] * fn[t * 3 + 1] + wi[2] * fn[t * 3 + 2]);
        const cos = wi[0] * normal[0] + wi[1] * normal[1] + wi[2] * normal[2];
        if (cosLight > 0 && cos > 0 && !shadowed(r * (1 - 1e-6))) {
          const e = scene.materials[scene.materialOf[t]].emission as Rgb;
          const pdfArea = (e[0] + e[1] + e[2]) / scene.emitterTotal;
          for (let c = 0; c < 3; c++) H[c] += (e[c] * cos * cosLight) / (r2d * pdfArea);
        }
      }
    }
    for (let c = 0; c < 3; c++) emitted[i * 3 + c] = (patches.reflectance[i * 3 + c] * H[c]) / samples;
  }
  return emitted;
}
