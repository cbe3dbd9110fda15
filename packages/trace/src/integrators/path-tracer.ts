import { Hit, offsetOrigin, Ray } from '../geometry/ray';
import { BsdfSample, bsdfPdf, evaluateBsdf, sampleBsdf } from '../materials/bsdf';
import { irradianceEstimate, type PhotonMap, PhotonNeighbours } from '../photons/photon-map';
import { Frame } from '../sampling/frame';
import type { HemisphereSampler } from '../sampling/hemisphere';
import { sampleCosineHemisphere } from '../sampling/hemisphere';
import type { RandomStream } from '../sampling/random-stream';
import { lampEmission, skyRadiance } from '../scene/lights';
import { isEmissive, isSpecular, type Rgb } from '../scene/materials';
import type { TraceScene } from '../scene/trace-scene';
import type { Integrator } from './integrator';
import { Surface } from './surface';

export interface PathTracerOptions {
  /** How bounce directions are drawn (book Listings 11.10–11.12, or the material's lobe). */
  sampler?: HemisphereSampler;
  /** Next-event estimation: light sampled at every vertex, weighted against the bounce by MIS. */
  nextEvent?: boolean;
  /** Longest path, in bounces. */
  maxDepth?: number;
  /** Bounces before Russian roulette may end a path. */
  rouletteDepth?: number;
  /**
   * A caustic photon map (`--method photons`): at every diffuse vertex the light that arrived through
   * mirrors and glass is read from the map, and the path tracer's own estimate of that light (a
   * bounce from a diffuse surface through specular surfaces onto an emitter) is dropped, so no light
   * is counted twice.
   */
  caustics?: CausticGather;
}

/** The caustic photon map and how it is gathered: the k nearest photons within maxRadius. */
export interface CausticGather {
  map: PhotonMap;
  k: number;
  maxRadius: number;
}

/** Power heuristic (β = 2) weight of a strategy with density a against one with density b. */
function powerHeuristic(a: number, b: number): number {
  const a2 = a * a;
  const b2 = b * b;
  return a2 + b2 > 0 ? a2 / (a2 + b2) : 0;
}

/**
 * Monte Carlo path tracing (book §11.2.1, Listing 11.9 `getPathColor`): at every hit the light
 * arriving directly from the lights is added through shadow rays, then one bounce direction is
 * sampled and the path goes on. Beyond the listing, which only stops on a miss: a depth cap, Russian
 * roulette (a path survives with probability q and is divided by q, so the estimate stays unbiased),
 * and multiple importance sampling (Veach's power heuristic) between light sampling and the bounce
 * for the lights a bounce can also hit (the sky, emissive triangles), so they are not counted twice.
 * The sun and the point lamps are reached by light sampling only.
 */
export class PathTracer implements Integrator {
  readonly name = 'path';
  readonly sampler: HemisphereSampler;
  readonly nextEvent: boolean;
  readonly maxDepth: number;
  readonly rouletteDepth: number;
  readonly caustics: CausticGather | null;
  private readonly neighbours: PhotonNeighbours | null;
  private readonly causticIrradiance = new Float64Array(3);
  private readonly ray = new Ray();
  private readonly shadow = new Ray();
  private readonly hit = new Hit();
  private readonly surface = new Surface();
  private readonly frame = new Frame();
  private readonly sample = new BsdfSample();
  private readonly wo = new Float64Array(3);
  private readonly wi = new Float64Array(3);
  private readonly local = new Float64Array(3);
  private readonly origin = new Float64Array(3);
  private readonly f: Rgb = [0, 0, 0];
  private readonly light: Rgb = [0, 0, 0];

  constructor(
    private readonly scene: TraceScene,
    { sampler = 'brdf', nextEvent = true, maxDepth = 8, rouletteDepth = 3, caustics }: PathTracerOptions = {},
  ) {
    this.caustics = caustics ?? null;
    this.neighbours = caustics ? new PhotonNeighbours(caustics.k) : null;
    this.sampler = sampler;
    this.nextEvent = nextEvent;
    this.maxDepth = maxDepth;
    this.rouletteDepth = rouletteDepth;
  }

  radiance(cameraRay: Ray, random: RandomStream, out: Rgb): Rgb {
    const { scene, hit, surface, frame, sample, wo, light } = this;
    const ray = this.ray.set(
      cameraRay.origin[0],
      cameraRay.origin[1],
      cameraRay.origin[2],
      cameraRay.direction[0],
      cameraRay.direction[1],
      cameraRay.direction[2],
    );
    out[0] = out[1] = out[2] = 0;
    let t0 = 1;
    let t1 = 1;
    let t2 = 1;
    // How the ray now being traced was chosen: its density and the normal it left, for MIS.
    let previousPdf = 0;
    let previousDelta = true;
    // Whether the last non-specular vertex was diffuse (where the caustic map is read).
    let afterDiffuse = false;
    const previousNormal = new Float64Array(3);
    for (let depth = 0; ; depth++) {
      hit.reset();
      const d = ray.direction;
      if (!scene.accelerator.intersect(ray, hit)) {
        if (scene.sky) {
          const length = Math.hypot(d[0], d[1], d[2]);
          skyRadiance(scene.sky, d[0] / length, d[1] / length, d[2] / length, light);
          let w = 1;
          if (this.nextEvent && !previousDelta) {
            const cos =
              (previousNormal[0] * d[0] + previousNormal[1] * d[1] + previousNormal[2] * d[2]) / length;
            w = powerHeuristic(previousPdf, cos > 0 ? cos / Math.PI : 0);
          }
          out[0] += t0 * light[0] * w;
          out[1] += t1 * light[1] * w;
          out[2] += t2 * light[2] * w;
        }
        break;
      }
      surface.set(scene, ray, hit);
      const material = scene.materials[scene.materialOf[hit.triangle]];
      // Emission seen by this ray: all of it from the camera or a mirror, MIS-weighted after a bounce.
      const causticCounted = this.caustics !== null && afterDiffuse && previousDelta;
      if (surface.front && isEmissive(material) && !causticCounted) {
        const e = material.emission as Rgb;
        let w = 1;
        if (this.nextEvent && !previousDelta) {
          const dl = Math.hypot(d[0], d[1], d[2]);
          const distance2 = (hit.t * dl) ** 2;
          const cosLight = Math.abs(surface.ng[0] * d[0] + surface.ng[1] * d[1] + surface.ng[2] * d[2]) / dl;
          w = powerHeuristic(previousPdf, this.emitterPdf(hit.triangle, distance2, cosLight));
        }
        out[0] += t0 * e[0] * w;
        out[1] += t1 * e[1] * w;
        out[2] += t2 * e[2] * w;
      }
      if (depth >= this.maxDepth) break;
      const ns = surface.ns;
      frame.set(ns[0], ns[1], ns[2]);
      const length = Math.hypot(d[0], d[1], d[2]);
      frame.toLocal(-d[0] / length, -d[1] / length, -d[2] / length, wo);
      if (wo[2] <= 0) wo[2] = 1e-9; // a shading normal that faces away from the ray: graze, do not drop
      const specular = isSpecular(material);
      if (this.nextEvent && !specular) {
        this.directLight(material, random, light);
        out[0] += t0 * light[0];
        out[1] += t1 * light[1];
        out[2] += t2 * light[2];
      }
      if (!specular) afterDiffuse = material.kind === 'diffuse';
      if (this.caustics && this.neighbours && material.kind === 'diffuse') {
        // Caustic radiance: (ρ/π)·E_caustic, E from the photons' density (the map's photons arrived
        // on the front of the geometric normal of the side this ray sees).
        const { map, maxRadius } = this.caustics;
        const E = irradianceEstimate(
          map,
          this.neighbours,
          surface.p,
          surface.ng,
          maxRadius,
          this.causticIrradiance,
        );
        out[0] += (t0 * material.albedo[0] * E[0]) / Math.PI;
        out[1] += (t1 * material.albedo[1] * E[1]) / Math.PI;
        out[2] += (t2 * material.albedo[2] * E[2]) / Math.PI;
      }
      // The bounce (book: `(newRay, factor) = sampleHemisphere(...)`, color += factor · getPathColor).
      if (!sampleBsdf(material, wo, surface.front, this.sampler, random, sample)) break;
      t0 *= sample.weight[0];
      t1 *= sample.weight[1];
      t2 *= sample.weight[2];
      if (depth + 1 >= this.rouletteDepth) {
        const q = Math.min(0.95, Math.max(t0, t1, t2));
        if (!(random.float() < q)) break;
        t0 /= q;
        t1 /= q;
        t2 /= q;
      }
      const wi = this.wi;
      frame.toWorld(sample.wi[0], sample.wi[1], sample.wi[2], wi);
      // Leaving through the geometric surface the wrong way (shading normals): no light that way.
      const side = wi[0] * surface.ng[0] + wi[1] * surface.ng[1] + wi[2] * surface.ng[2];
      if (sample.transmitted ? side >= 0 : side <= 0) break;
      offsetOrigin(surface.p, surface.ng, wi, this.origin);
      ray.set(this.origin[0], this.origin[1], this.origin[2], wi[0], wi[1], wi[2]);
      previousPdf = sample.pdf;
      previousDelta = sample.delta;
      previousNormal.set(ns);
    }
    return out;
  }

  /** Density per solid angle with which `directLight` picks a point on emitter `triangle`. */
  private emitterPdf(triangle: number, distance2: number, cosLight: number): number {
    const { scene } = this;
    if (scene.emitterTotal === 0 || cosLight <= 0) return 0;
    const e = scene.materials[scene.materialOf[triangle]].emission as Rgb;
    // Picked with probability area·power/total, then uniformly on its area: pdf_A = power/total.
    const pdfArea = (e[0] + e[1] + e[2]) / scene.emitterTotal;
    return (pdfArea * distance2) / cosLight;
  }

  /** Light arriving at the surface straight from the lights, times f·cos (next-event estimation). */
  private directLight(material: TraceScene['materials'][number], random: RandomStream, out: Rgb): Rgb {
    const { scene, surface, frame, wo, local, f, shadow, origin } = this;
    out[0] = out[1] = out[2] = 0;
    const p = surface.p;
    const ng = surface.ng;
    const wi = [0, 0, 0];
    const radiance: Rgb = [0, 0, 0];
    /** Adds f·cos·L·weight for a world direction wi, if unoccluded up to tMax; returns f's pdf. */
    const add = (L: Rgb, scale: number, tMax: number, mis: number | null) => {
      frame.toLocal(wi[0], wi[1], wi[2], local);
      if (local[2] <= 0 || wi[0] * ng[0] + wi[1] * ng[1] + wi[2] * ng[2] <= 0) return;
      evaluateBsdf(material, wo, local, f);
      if (f[0] === 0 && f[1] === 0 && f[2] === 0) return;
      offsetOrigin(p, ng, wi, origin);
      shadow.set(origin[0], origin[1], origin[2], wi[0], wi[1], wi[2]);
      if (scene.accelerator.occluded(shadow, tMax)) return;
      let w = 1;
      if (mis !== null) w = powerHeuristic(mis, bsdfPdf(material, wo, local, this.sampler));
      const k = local[2] * scale * w;
      out[0] += f[0] * L[0] * k;
      out[1] += f[1] * L[1] * k;
      out[2] += f[2] * L[2] * k;
    };
    // The sun: a direction in its disc (soft shadows); E·f·cos since the disc's pdf cancels its radiance.
    const sun = scene.sun;
    if (sun) {
      const cosMax = Math.cos(sun.angularRadius);
      const cosT = 1 - random.float() * (1 - cosMax);
      const sinT = Math.sqrt(Math.max(0, 1 - cosT * cosT));
      const phi = 2 * Math.PI * random.float();
      const sunFrame = new Frame().set(sun.direction[0], sun.direction[1], sun.direction[2]);
      sunFrame.toWorld(sinT * Math.cos(phi), sinT * Math.sin(phi), cosT, wi);
      add(sun.irradiance, 1, Infinity, null);
    }
    // One lamp, picked uniformly (its estimate times the lamp count). Book: the shadow ray runs to the
    // light, unnormalised, and the point is in shadow when something is hit at 0 < t < 1.
    if (scene.lamps.length > 0) {
      const lamp =
        scene.lamps[Math.min(scene.lamps.length - 1, Math.floor(random.float() * scene.lamps.length))];
      const dx = lamp.position[0] - p[0];
      const dy = lamp.position[1] - p[1];
      const dz = lamp.position[2] - p[2];
      const distance2 = dx * dx + dy * dy + dz * dz;
      const distance = Math.sqrt(distance2);
      wi[0] = dx / distance;
      wi[1] = dy / distance;
      wi[2] = dz / distance;
      const share = lampEmission(lamp, -wi[0], -wi[1], -wi[2]);
      if (share > 0)
        add(lamp.intensity, (share * scene.lamps.length) / distance2, distance * (1 - 1e-6), null);
    }
    // The sky: a cosine-distributed direction round the shading normal, MIS against the bounce.
    if (scene.sky) {
      sampleCosineHemisphere(random, local);
      const pdf = local[2] / Math.PI;
      frame.toWorld(local[0], local[1], local[2], wi);
      skyRadiance(scene.sky, wi[0], wi[1], wi[2], radiance);
      if (pdf > 0) add(radiance, 1 / pdf, Infinity, pdf);
    }
    // Emissive triangles: one, picked by area · power, a uniform point on it, MIS against the bounce.
    if (scene.emitterTotal > 0) {
      const pick = random.float() * scene.emitterTotal;
      const cdf = scene.emitterCdf;
      let lo = 0;
      let hi = cdf.length - 1;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (cdf[mid] <= pick) lo = mid + 1;
        else hi = mid;
      }
      const triangle = scene.emitters[lo];
      const q = scene.triangles.positions;
      const b = triangle * 9;
      const r1 = Math.sqrt(random.float());
      const r2 = random.float();
      const u = 1 - r1;
      const v = r1 * (1 - r2);
      const w = r1 * r2;
      const dx = u * q[b] + v * q[b + 3] + w * q[b + 6] - p[0];
      const dy = u * q[b + 1] + v * q[b + 4] + w * q[b + 7] - p[1];
      const dz = u * q[b + 2] + v * q[b + 5] + w * q[b + 8] - p[2];
      const distance2 = dx * dx + dy * dy + dz * dz;
      const distance = Math.sqrt(distance2);
      wi[0] = dx / distance;
      wi[1] = dy / distance;
      wi[2] = dz / distance;
      const fn = scene.faceNormals;
      // Emitters shine from their front: the direction back to p must be on the front.
      const cosLight = -(
        wi[0] * fn[triangle * 3] +
        wi[1] * fn[triangle * 3 + 1] +
        wi[2] * fn[triangle * 3 + 2]
      );
      if (cosLight > 0) {
        const pdf = this.emitterPdf(triangle, distance2, cosLight);
        const e = scene.materials[scene.materialOf[triangle]].emission as Rgb;
        add(e, 1 / pdf, distance * (1 - 1e-6), pdf);
      }
    }
    return out;
  }
}
