import { describe, expect, it } from 'vitest';
import { fresnelDielectric } from '../src/materials/fresnel';
import { ggxD } from '../src/materials/ggx';
import {
  sampleCosineHemisphere,
  sampleRejectionHemisphere,
  sampleUniformHemisphere,
} from '../src/sampling/hemisphere';
import { RandomStream } from '../src/sampling/random-stream';

describe('hemisphere samplers (book Listings 11.10–11.12)', () => {
  const n = 20000;
  const moments = (draw: (r: RandomStream, out: number[]) => number) => {
    const random = new RandomStream(1, 2, 3);
    const d = [0, 0, 0];
    let cos = 0;
    let cos2 = 0;
    let below = 0;
    for (let i = 0; i < n; i++) {
      draw(random, d);
      if (d[2] <= 0) below++;
      cos += d[2];
      cos2 += d[2] * d[2];
      if (Math.abs(Math.hypot(d[0], d[1], d[2]) - 1) > 1e-12) below++;
    }
    return { cos: cos / n, cos2: cos2 / n, below }; // below: also counts non-unit directions
  };
  it('uniform: E[cos θ] = 1/2, E[cos² θ] = 1/3', () => {
    const m = moments(sampleUniformHemisphere);
    expect(m.below).toBe(0);
    expect(m.cos).toBeCloseTo(1 / 2, 2);
    expect(m.cos2).toBeCloseTo(1 / 3, 2);
  });
  it('rejection: returns on acceptance, same distribution as uniform', () => {
    const m = moments(sampleRejectionHemisphere);
    expect(m.below).toBe(0);
    expect(m.cos).toBeCloseTo(1 / 2, 2);
  });
  it('cosine: E[cos θ] = 2/3, E[cos² θ] = 1/2', () => {
    const m = moments(sampleCosineHemisphere);
    expect(m.cos).toBeCloseTo(2 / 3, 2);
    expect(m.cos2).toBeCloseTo(1 / 2, 2);
  });
});

describe('material terms', () => {
  it('Fresnel of glass (η = 1.5): 0.04 at normal incidence, 1 at grazing, total internal reflection inside', () => {
    expect(fresnelDielectric(1, 1.5)).toBeCloseTo(0.04, 10);
    expect(fresnelDielectric(1e-6, 1.5)).toBeGreaterThan(0.999);
    expect(fresnelDielectric(0.5, 1 / 1.5)).toBe(1);
  });
  it('GGX: ∫ D(h) cos θ_h dω = 1 for several roughnesses', () => {
    for (const alpha of [0.1, 0.4, 0.9]) {
      let sum = 0;
      const steps = 20000;
      for (let i = 0; i < steps; i++) {
        const theta = ((i + 0.5) / steps) * (Math.PI / 2);
        sum +=
          ggxD(Math.cos(theta), alpha) *
          Math.cos(theta) *
          Math.sin(theta) *
          2 *
          Math.PI *
          (Math.PI / 2 / steps);
      }
      expect(sum).toBeCloseTo(1, 3);
    }
  });
});

describe('keyed random streams', () => {
  it('a stream depends only on its key: same key, same numbers; neighbouring keys differ', () => {
    const a = new RandomStream(1, 10, 3);
    const b = new RandomStream(1, 10, 3);
    const c = new RandomStream(1, 11, 3);
    const d = new RandomStream(1, 10, 4);
    const take = (r: RandomStream) => Array.from({ length: 8 }, () => r.uint32());
    const first = take(a);
    expect(take(b)).toEqual(first);
    expect(take(c)).not.toEqual(first);
    expect(take(d)).not.toEqual(first);
  });
  it('floats are uniform in [0, 1)', () => {
    const r = new RandomStream(7, 0, 0);
    const bins = new Array(10).fill(0);
    let outside = 0;
    for (let i = 0; i < 100000; i++) {
      const x = r.float();
      if (!(x >= 0 && x < 1)) outside++;
      else bins[Math.floor(x * 10)]++;
    }
    expect(outside).toBe(0);
    for (const count of bins) expect(Math.abs(count - 10000)).toBeLessThan(500);
  });
});
