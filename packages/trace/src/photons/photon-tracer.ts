import { Hit, offsetOrigin, Ray } from '../geometry/ray';
import { fresnelDielectric, fresnelSchlick } from '../materials/fresnel';
import { Frame } from '../sampling/frame';
import { sampleCosineHemisphere } from '../sampling/hemisphere';
import { RandomStream } from '../sampling/random-stream';
import { lampEmission } from '../scene/lights';
import { isSpecular } from '../scene/materials';
import type { TraceScene } from '../scene/trace-scene';
import { buildPhotonMap, PhotonList, type PhotonMap } from './photon-map';

export interface PhotonTracingOptions {
  /** Photons emitted from the lights. */
  photons: number;
  /**
   * `caustics`: keep only photons that reached a diffuse surface through mirrors and glass alone
   * (light–specular⁺–diffuse paths), the caustic map; `all`: every diffuse hit, bouncing on by
   * Russian roulette with the albedo (a global map, for tests of the density estimate).
   */
  store?: 'caustics' | 'all';
  maxDepth?: number;
  seed?: number;
}

/**
 * Photon tracing (book §11.2.1, "Photon tracing": light followed from the sources): each photon
 * leaves a light chosen in proportion to its power with 1/N of the total flux, and is reflected or
 * refracted by mirrors and glass (Fresnel decides which, so its power does not change, or the mirror
 * tints it), and stored where it meets a diffuse surface. Lights: the emissive triangles (a uniform
 * point, a cosine-distributed direction), the point lamps (uniform directions) and the sun (a disc
 * as wide as the scene, facing it). The sky sends none: it is left to the path tracer.
 */
export function tracePhotons(scene: TraceScene, options: PhotonTracingOptions): PhotonMap {
  const { photons, store = 'caustics', maxDepth = 12, seed = 1 } = options;
  if (!(Number.isInteger(photons) && photons >= 1))
    throw new Error(`photons: the photon count must be a whole number ≥ 1, got ${photons}`);
  const list = new PhotonList();
  const p = scene.triangles.positions;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], p[i]);
    hi[i % 3] = Math.max(hi[i % 3], p[i]);
  }
  const centre = [0, 1, 2].map((a) => (lo[a] + hi[a]) / 2);
  const radius = scene.size / 2;
  // Every light's flux Φ (RGB) and its share of the total (by the sum of channels).
  const sources: { kind: 'emitters' | 'lamp' | 'sun'; index: number; flux: number[] }[] = [];
  if (scene.emitterTotal > 0) sources.push({ kind: 'emitters', index: 0, flux: [] });
  scene.lamps.forEach((lamp, index) => {
    sources.push({ kind: 'lamp', index, flux: lamp.intensity.map((c) => 4 * Math.PI * c) });
  });
  if (scene.sun)
    sources.push({
      kind: 'sun',
      index: 0,
      flux: scene.sun.irradiance.map((c) => c * Math.PI * radius * radius),
    });
  const strength = (s: (typeof sources)[number]) =>
    s.kind === 'emitters' ? Math.PI * scene.emitterTotal : s.flux[0] + s.flux[1] + s.flux[2];
  const total = sources.reduce((sum, s) => sum + strength(s), 0);
  if (total === 0) return buildPhotonMap(list, photons);
  const cdf: number[] = [];
  let running = 0;
  for (const s of sources) cdf.push((running += strength(s)));

  const random = new RandomStream();
  const ray = new Ray();
  const hit = new Hit();
  const frame = new Frame();
  const origin = new Float64Array(3);
  const direction = new Float64Array(3);
  const local = new Float64Array(3);
  const point = new Float64Array(3);
  const normal = new Float64Array(3);
  const power = new Float64Array(3);
  const incoming = new Float64Array(3);
  for (let n = 0; n < photons; n++) {
    random.reset(seed, n, 0x9407);
    const pick = random.float() * total;
    let s = 0;
    while (s < cdf.length - 1 && cdf[s] <= pick) s++;
    const source = sources[s];
    const chance = strength(source) / total;
    if (source.kind === 'emitters') {
      // A triangle by area × power, a uniform point on it, a cosine direction from its front.
      const pickT = random.float() * scene.emitterTotal;
      let a = 0;
      let b = scene.emitterCdf.length - 1;
      while (a < b) {
        const m = (a + b) >> 1;
        if (scene.emitterCdf[m] <= pickT) a = m + 1;
        else b = m;
      }
      const t = scene.emitters[a];
      const e = scene.materials[scene.materialOf[t]].emission as number[];
      const share = (scene.areas[t] * (e[0] + e[1] + e[2])) / scene.emitterTotal;
      const r1 = Math.sqrt(random.float());
      const r2 = random.float();
      for (let k = 0; k < 3; k++)
        point[k] = (1 - r1) * p[t * 9 + k] + r1 * (1 - r2) * p[t * 9 + 3 + k] + r1 * r2 * p[t * 9 + 6 + k];
      for (let k = 0; k < 3; k++) normal[k] = scene.faceNormals[t * 3 + k];
      frame.set(normal[0], normal[1], normal[2]);
      sampleCosineHemisphere(random, local);
      frame.toWorld(local[0], local[1], local[2], direction);
      // Flux of the triangle: π·Lₑ·A, over N photons and the chance of picking it.
      for (let k = 0; k < 3; k++) power[k] = (Math.PI * e[k] * scene.areas[t]) / (photons * chance * share);
      offsetOrigin(point, normal, direction, origin);
    } else if (source.kind === 'lamp') {
      const lamp = scene.lamps[source.index];
      const z = 1 - 2 * random.float();
      const rxy = Math.sqrt(Math.max(0, 1 - z * z));
      const phi = 2 * Math.PI * random.float();
      direction[0] = rxy * Math.cos(phi);
      direction[1] = rxy * Math.sin(phi);
      direction[2] = z;
      // A spotlight sends uniform directions weighted by its cone (its flux is counted as a point
      // light's, so the weights average to its real share).
      const share = lampEmission(lamp, direction[0], direction[1], direction[2]);
      for (let k = 0; k < 3; k++) {
        origin[k] = lamp.position[k];
        power[k] = (share * source.flux[k]) / (photons * chance);
      }
    } else {
      const sun = scene.sun as NonNullable<TraceScene['sun']>;
      frame.set(sun.direction[0], sun.direction[1], sun.direction[2]);
      const r = radius * Math.sqrt(random.float());
      const phi = 2 * Math.PI * random.float();
      frame.toWorld(r * Math.cos(phi), r * Math.sin(phi), scene.size, origin);
      for (let k = 0; k < 3; k++) {
        origin[k] += centre[k];
        direction[k] = -sun.direction[k];
        power[k] = source.flux[k] / (photons * chance);
      }
    }
    let specularSoFar = false;
    for (let depth = 0; depth < maxDepth; depth++) {
      ray.set(origin[0], origin[1], origin[2], direction[0], direction[1], direction[2]);
      hit.reset();
      if (!scene.accelerator.intersect(ray, hit)) break;
      const t = hit.triangle;
      const material = scene.materials[scene.materialOf[t]];
      ray.at(hit.t, point);
      const length = Math.hypot(direction[0], direction[1], direction[2]);
      for (let k = 0; k < 3; k++) incoming[k] = direction[k] / length;
      const fn = scene.faceNormals;
      const front = fn[t * 3] * incoming[0] + fn[t * 3 + 1] * incoming[1] + fn[t * 3 + 2] * incoming[2] < 0;
      const side = front ? 1 : -1;
      for (let k = 0; k < 3; k++) normal[k] = side * fn[t * 3 + k];
      const cosI = -(incoming[0] * normal[0] + incoming[1] * normal[1] + incoming[2] * normal[2]);
      if (material.kind === 'diffuse') {
        if (store === 'all' || specularSoFar) list.add(point, power, incoming);
        if (store === 'caustics') break;
        // Global map: bounce on with probability max albedo, power × albedo / that probability.
        const q = Math.max(...material.albedo);
        if (!(random.float() < q)) break;
        for (let k = 0; k < 3; k++) power[k] *= material.albedo[k] / q;
        frame.set(normal[0], normal[1], normal[2]);
        sampleCosineHemisphere(random, local);
        frame.toWorld(local[0], local[1], local[2], direction);
        offsetOrigin(point, normal, direction, origin);
        specularSoFar = false;
        continue;
      }
      // Only mirrors and glass carry caustics; a rough metal ends the photon.
      if (!isSpecular(material)) break;
      specularSoFar = true;
      let reflect = true;
      if (material.kind === 'dielectric') {
        const eta = front ? material.ior : 1 / material.ior;
        const reflectance = fresnelDielectric(cosI, eta);
        if (random.float() >= reflectance) {
          // Snell refraction; a photon keeps its flux (radiance's 1/η² is about solid angle, not flux).
          reflect = false;
          const cosT = Math.sqrt(Math.max(0, 1 - (1 - cosI * cosI) / (eta * eta)));
          for (let k = 0; k < 3; k++) direction[k] = incoming[k] / eta + (cosI / eta - cosT) * normal[k];
          if (material.tint) for (let k = 0; k < 3; k++) power[k] *= material.tint[k];
        }
      } else if (material.kind === 'conductor') {
        for (let k = 0; k < 3; k++) power[k] *= fresnelSchlick(cosI, material.f0[k]);
      }
      if (reflect) for (let k = 0; k < 3; k++) direction[k] = incoming[k] + 2 * cosI * normal[k];
      offsetOrigin(point, normal, direction, origin);
    }
  }
  return buildPhotonMap(list, photons);
}
