import { type Mesh, sphere } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { PinholeCamera } from '../src/camera/pinhole-camera';
import { Ray } from '../src/geometry/ray';
import { PathTracer, type PathTracerOptions } from '../src/integrators/path-tracer';
import { RandomStream } from '../src/sampling/random-stream';
import type { Rgb } from '../src/scene/materials';
import { buildTraceScene, type CameraPose } from '../src/scene/trace-scene';

// Book §11.2.1 (chapters-6-11.md 11.G): the furnace tests. A convex Lambertian sphere of albedo ρ
// under a uniform sky of radiance 1 reflects ρ in every direction; from inside a closed sphere that
// emits E and reflects ρ, every wall shows E/(1 − ρ).

const albedo: Rgb = [0.2, 0.5, 0.8];

/** The unit sphere, flat-shaded (no vertex normals): convex, so no bounce can meet it again. */
function flatSphere(facingIn = false): Mesh {
  const { positions, indices } = sphere({ subdivisions: 3 });
  // Emitters shine from their front: an enclosure that lights its inside faces inwards.
  if (facingIn)
    for (let t = 0; t < indices.length; t += 3)
      [indices[t + 1], indices[t + 2]] = [indices[t + 2], indices[t + 1]];
  return { positions, indices };
}

const outside: CameraPose = { name: 'furnace', eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0], fovY: 0.15 };

/** Every sample of a w × h image (radiance per sample, not averaged), from streams keyed (seed, pixel, s). */
function samples(options: PathTracerOptions, emission?: Rgb, pose = outside, count = 8): Rgb[] {
  const scene = buildTraceScene({
    objects: [{ mesh: flatSphere(emission !== undefined), material: 0 }],
    materials: [{ kind: 'diffuse', albedo, emission }],
    sky: emission ? null : { kind: 'uniform', radiance: [1, 1, 1] },
  });
  const tracer = new PathTracer(scene, options);
  const camera = new PinholeCamera(pose, 8, 8);
  const random = new RandomStream();
  const ray = new Ray();
  const out: Rgb[] = [];
  for (let pixel = 0; pixel < 64; pixel++) {
    for (let s = 0; s < count; s++) {
      random.reset(5, pixel, s);
      camera.primaryRay(pixel % 8, Math.floor(pixel / 8), random.float(), random.float(), ray);
      out.push(tracer.radiance(ray, random, [0, 0, 0]));
    }
  }
  return out;
}

function meanAndSpread(values: Rgb[], channel: number) {
  const mean = values.reduce((s, v) => s + v[channel], 0) / values.length;
  const variance = values.reduce((s, v) => s + (v[channel] - mean) ** 2, 0) / (values.length - 1);
  return { mean, variance, error: Math.sqrt(variance / values.length) };
}

describe('furnace: a diffuse sphere of albedo ρ under a uniform sky renders ρ', () => {
  it('cosine sampling (Listing 11.12) without light sampling: every sample is exactly ρ (zero variance)', () => {
    for (const v of samples({ sampler: 'cosine', nextEvent: false }))
      for (let c = 0; c < 3; c++) expect(v[c]).toBe(albedo[c]);
  });

  it('cosine sampling with light sampling and MIS: still ρ for every sample, to rounding', () => {
    for (const v of samples({ sampler: 'cosine', nextEvent: true }))
      for (let c = 0; c < 3; c++) expect(Math.abs(v[c] - albedo[c])).toBeLessThan(1e-12);
  });

  for (const sampler of ['uniform', 'rejection'] as const) {
    it(`${sampler} sampling: mean ρ within 4 standard errors, variance > 0`, () => {
      const values = samples({ sampler, nextEvent: false }, undefined, outside, 64);
      for (let c = 0; c < 3; c++) {
        const { mean, variance, error } = meanAndSpread(values, c);
        expect(variance).toBeGreaterThan(0);
        expect(Math.abs(mean - albedo[c])).toBeLessThan(4 * error);
      }
    });
  }

  it('uniform sampling with MIS against the sky: mean ρ, less variance than without', () => {
    const plain = samples({ sampler: 'uniform', nextEvent: false }, undefined, outside, 64);
    const mis = samples({ sampler: 'uniform', nextEvent: true }, undefined, outside, 64);
    for (let c = 0; c < 3; c++) {
      const a = meanAndSpread(plain, c);
      const b = meanAndSpread(mis, c);
      expect(Math.abs(b.mean - albedo[c])).toBeLessThan(4 * b.error);
      expect(b.variance).toBeLessThan(a.variance);
    }
  });
});

describe('furnace: inside a closed sphere that emits E and reflects ρ, the walls show E/(1 − ρ)', () => {
  const inside: CameraPose = { name: 'inside', eye: [0, 0, 0], target: [0, 0, 1], up: [0, 1, 0], fovY: 1.5 };
  const emission: Rgb = [0.4, 0.25, 0.1];
  const expected = emission.map((e, c) => e / (1 - albedo[c]));
  for (const nextEvent of [false, true]) {
    it(`with Russian roulette${nextEvent ? ', light sampling and MIS' : ''}`, () => {
      const values = samples({ sampler: 'cosine', nextEvent, maxDepth: 200 }, emission, inside, 32);
      for (let c = 0; c < 3; c++) {
        const { mean, error } = meanAndSpread(values, c);
        expect(Math.abs(mean - expected[c])).toBeLessThan(4 * error + 1e-9);
      }
    });
  }
});

describe('a rough GGX conductor under a uniform sky: every sampler estimates the same reflectance', () => {
  // The integrand is the same whichever way directions are drawn; only the variance differs. If the
  // GGX sampler's pdf did not match the directions it draws, its mean would drift from uniform's.
  const estimate = (sampler: 'uniform' | 'cosine' | 'brdf') => {
    const scene = buildTraceScene({
      objects: [{ mesh: flatSphere(), material: 0 }],
      materials: [{ kind: 'conductor', f0: [0.9, 0.6, 0.3], roughness: 0.5 }],
      sky: { kind: 'uniform', radiance: [1, 1, 1] },
    });
    const tracer = new PathTracer(scene, { sampler, nextEvent: false });
    const camera = new PinholeCamera(outside, 4, 4);
    const random = new RandomStream();
    const ray = new Ray();
    const values: Rgb[] = [];
    for (let pixel = 0; pixel < 16; pixel++) {
      for (let s = 0; s < 600; s++) {
        random.reset(11, pixel, s);
        camera.primaryRay(pixel % 4, Math.floor(pixel / 4), random.float(), random.float(), ray);
        values.push(tracer.radiance(ray, random, [0, 0, 0]));
      }
    }
    return meanAndSpread(values, 0);
  };
  it('brdf (GGX half-vector) and cosine sampling agree with uniform sampling within their errors', () => {
    const uniform = estimate('uniform');
    const brdf = estimate('brdf');
    const cosine = estimate('cosine');
    expect(uniform.mean).toBeGreaterThan(0.5);
    expect(uniform.mean).toBeLessThan(0.9);
    expect(Math.abs(brdf.mean - uniform.mean)).toBeLessThan(4 * Math.hypot(brdf.error, uniform.error));
    expect(Math.abs(cosine.mean - uniform.mean)).toBeLessThan(4 * Math.hypot(cosine.error, uniform.error));
    expect(brdf.variance).toBeLessThan(uniform.variance);
  });
});
