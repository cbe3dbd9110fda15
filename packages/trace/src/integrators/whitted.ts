import { Hit, offsetOrigin, Ray } from '../geometry/ray';
import { fresnelDielectric, fresnelSchlick } from '../materials/fresnel';
import type { RandomStream } from '../sampling/random-stream';
import { lampEmission, skyRadiance } from '../scene/lights';
import { isEmissive, type Material, type Rgb } from '../scene/materials';
import type { TraceScene } from '../scene/trace-scene';
import type { Integrator } from './integrator';
import { Surface } from './surface';

export interface WhittedOptions {
  /** Deepest reflection/refraction recursion (book: "often set at 5"). */
  maxDepth?: number;
  /** Fraction of the sky's zenith radiance added as ambient light on diffuse surfaces (no indirect light). */
  ambient?: number;
}

/**
 * Classical ray tracing (book §11.2.1, Listing 11.8 `getColor`): at the nearest hit, for every light a
 * shadow ray decides whether its direct light counts (hard shadows: the sun's centre, each lamp, the
 * centre of each emissive triangle); a mirror adds its Fresnel-weighted reflection, glass its
 * reflection and refraction weighted by F and 1 − F, recursing up to `maxDepth`. The listing's
 * `inShadow(t, ray, scene)` tests the primary ray; here, as its text says, the shadow ray.
 * Rough metals reflect as mirrors here (Whitted has no glossy lobe). Deterministic: `random` unused.
 */
export class WhittedTracer implements Integrator {
  readonly name = 'whitted';
  readonly maxDepth: number;
  readonly ambient: number;
  private readonly shadow = new Ray();

  constructor(
    private readonly scene: TraceScene,
    { maxDepth = 5, ambient = 0.3 }: WhittedOptions = {},
  ) {
    this.maxDepth = maxDepth;
    this.ambient = ambient;
  }

  radiance(ray: Ray, _random: RandomStream, out: Rgb): Rgb {
    const c = this.trace(ray, 0);
    out[0] = c[0];
    out[1] = c[1];
    out[2] = c[2];
    return out;
  }

  private trace(ray: Ray, depth: number): Rgb {
    const { scene } = this;
    const hit = new Hit();
    const color: Rgb = [0, 0, 0];
    const d = ray.direction;
    const length = Math.hypot(d[0], d[1], d[2]);
    const dx = d[0] / length;
    const dy = d[1] / length;
    const dz = d[2] / length;
    if (!scene.accelerator.intersect(ray, hit)) {
      return scene.sky ? skyRadiance(scene.sky, dx, dy, dz, color) : color;
    }
    const surface = new Surface().set(scene, ray, hit);
    const material = scene.materials[scene.materialOf[hit.triangle]];
    if (surface.front && isEmissive(material)) {
      const e = material.emission as Rgb;
      color[0] += e[0];
      color[1] += e[1];
      color[2] += e[2];
    }
    const n = surface.ns;
    const cosI = -(dx * n[0] + dy * n[1] + dz * n[2]);
    if (material.kind === 'diffuse') this.directLight(surface, material.albedo, color);
    if (depth >= this.maxDepth) return color;
    const reflected = [dx + 2 * cosI * n[0], dy + 2 * cosI * n[1], dz + 2 * cosI * n[2]];
    if (material.kind === 'conductor') {
      const r = this.secondary(surface, reflected, depth);
      for (let k = 0; k < 3; k++) color[k] += fresnelSchlick(cosI, material.f0[k]) * r[k];
    } else if (material.kind === 'dielectric') {
      this.glass(surface, material, [dx, dy, dz], cosI, reflected, depth, color);
    }
    return color;
  }

  private secondary(surface: Surface, direction: number[], depth: number): Rgb {
    const origin = offsetOrigin(surface.p, surface.ng, direction);
    return this.trace(new Ray(origin, direction), depth + 1);
  }

  private glass(
    surface: Surface,
    material: Extract<Material, { kind: 'dielectric' }>,
    d: number[],
    cosI: number,
    reflected: number[],
    depth: number,
    color: Rgb,
  ): void {
    const eta = surface.front ? material.ior : 1 / material.ior;
    const reflectance = fresnelDielectric(Math.max(0, cosI), eta);
    const r = this.secondary(surface, reflected, depth);
    for (let k = 0; k < 3; k++) color[k] += reflectance * r[k];
    if (reflectance >= 1) return;
    // Snell (book eq. 6.7): t = d/η + (cos i/η − cos t)·n.
    const n = surface.ns;
    const cosT = Math.sqrt(Math.max(0, 1 - (1 - cosI * cosI) / (eta * eta)));
    const k = cosI / eta - cosT;
    const refracted = [d[0] / eta + k * n[0], d[1] / eta + k * n[1], d[2] / eta + k * n[2]];
    const t = this.secondary(surface, refracted, depth);
    for (let c = 0; c < 3; c++) color[c] += (1 - reflectance) * (material.tint ? material.tint[c] : 1) * t[c];
  }

  /** Lambertian direct light from the sun's centre, the lamps and the emitters' centres, with hard shadows. */
  private directLight(surface: Surface, albedo: Rgb, color: Rgb): void {
    const { scene } = this;
    const p = surface.p;
    const n = surface.ns;
    const add = (dx: number, dy: number, dz: number, tMax: number, light: Rgb, scale: number) => {
      const distance = Math.hypot(dx, dy, dz);
      const cos = (dx * n[0] + dy * n[1] + dz * n[2]) / distance;
      if (cos <= 0) return;
      const origin = offsetOrigin(p, surface.ng, [dx, dy, dz]);
      // Book: direction = light − origin, unnormalised: in shadow iff a hit with 0 < t < 1.
      this.shadow.set(origin[0], origin[1], origin[2], dx, dy, dz);
      if (scene.accelerator.occluded(this.shadow, tMax)) return;
      for (let k = 0; k < 3; k++) color[k] += (albedo[k] / Math.PI) * light[k] * cos * scale;
    };
    if (scene.sun) {
      const s = scene.sun.direction;
      add(s[0], s[1], s[2], Infinity, scene.sun.irradiance, 1);
    }
    for (const lamp of scene.lamps) {
      const l = lamp.position;
      const dx = l[0] - p[0];
      const dy = l[1] - p[1];
      const dz = l[2] - p[2];
      const distance2 = dx * dx + dy * dy + dz * dz;
      const r = Math.sqrt(distance2);
      const share = lampEmission(lamp, -dx / r, -dy / r, -dz / r);
      if (share > 0) add(dx, dy, dz, 1 - 1e-6, lamp.intensity, share / distance2);
    }
    // Each emitter as a point light at its centre with intensity L·A·cos (hard shadows, as the book's
    // area lights shot at patch centres).
    const q = scene.triangles.positions;
    const fn = scene.faceNormals;
    for (const t of scene.emitters) {
      const b = t * 9;
      const dx = (q[b] + q[b + 3] + q[b + 6]) / 3 - p[0];
      const dy = (q[b + 1] + q[b + 4] + q[b + 7]) / 3 - p[1];
      const dz = (q[b + 2] + q[b + 5] + q[b + 8]) / 3 - p[2];
      const distance2 = dx * dx + dy * dy + dz * dz;
      const cosLight = -(dx * fn[t * 3] + dy * fn[t * 3 + 1] + dz * fn[t * 3 + 2]) / Math.sqrt(distance2);
      if (cosLight <= 0) continue;
      const e = scene.materials[scene.materialOf[t]].emission as Rgb;
      add(dx, dy, dz, 1 - 1e-6, e, (scene.areas[t] * cosLight) / distance2);
    }
    if (scene.sky && this.ambient > 0) {
      const sky: Rgb = [0, 0, 0];
      skyRadiance(scene.sky, 0, 1, 0, sky);
      for (let k = 0; k < 3; k++) color[k] += albedo[k] * sky[k] * this.ambient;
    }
  }
}
