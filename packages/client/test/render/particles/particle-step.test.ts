import { describe, expect, it } from 'vitest';
import { particleHash, particleRandom3 } from '../../../src/render/particles/particle-hash';
import {
  floatsPerParticle,
  gravity,
  kindMotion,
  particleKind,
  rainBox,
  rainDrop,
} from '../../../src/render/particles/particle-kinds';
import { placeDrop, type StepEnvironment, stepParticle } from '../../../src/render/particles/particle-step';

const env = (over: Partial<StepEnvironment> = {}): StepEnvironment => ({
  dt: 1 / 60,
  eye: [0, 2, 0],
  ground: 0,
  rainCount: 100,
  wind: [0, 0],
  ...over,
});

function particle(values: number[]): Float32Array {
  const p = new Float32Array(floatsPerParticle);
  p.set(values);
  return p;
}

/** A spark thrown up from high above the ground, stepped to `seconds` with steps of `dt`. */
function sparkAt(seconds: number, dt: number): number[] {
  let p = particle([0, 1000, 0, particleKind.spark, 3, 5, -2, 7, 0, 1000, 0.02, 0]);
  const steps = Math.round(seconds / dt);
  for (let i = 0; i < steps; i++) {
    const next = new Float32Array(floatsPerParticle);
    stepParticle(p, next, 0, env({ dt }));
    p = next;
  }
  return [p[0], p[1], p[2]];
}

describe('one step of the particles (the CPU reference of the transform-feedback shader)', () => {
  it('converges to the exact trajectory under gravity and drag with an error of order Δt', () => {
    // Linear drag k and constant acceleration a: v(t) = a/k + (v0 − a/k)e^(−kt), x(t) = x0 + (a/k)t + (v0 − a/k)(1 − e^(−kt))/k.
    const { drag: k, gravityScale } = kindMotion[particleKind.spark];
    const t = 1;
    const exact = (x0: number, v0: number, a: number) =>
      x0 + (a / k) * t + ((v0 - a / k) * (1 - Math.exp(-k * t))) / k;
    const truth = [exact(0, 3, 0), exact(1000, 5, -gravityScale * gravity), exact(0, -2, 0)];
    const error = (dt: number) => Math.hypot(...sparkAt(t, dt).map((x, i) => x - truth[i]));
    const coarse = error(1 / 30);
    const fine = error(1 / 60);
    const finer = error(1 / 120);
    expect(coarse).toBeGreaterThan(1e-3);
    // Halving the step halves the error (first order), within float32 rounding.
    expect(coarse / fine).toBeGreaterThan(1.8);
    expect(coarse / fine).toBeLessThan(2.2);
    expect(fine / finer).toBeGreaterThan(1.7);
    expect(fine / finer).toBeLessThan(2.3);
  });

  it('turns a raindrop into a splash exactly on the ground, and drops it again from the top', () => {
    let p = particle([3, 0.1, -4, particleKind.rain, 0, -rainDrop.fallSpeed, 0, 5, 0, 0, rainDrop.size, 2]);
    let next = new Float32Array(floatsPerParticle);
    stepParticle(p, next, 0, env());
    expect(next[3]).toBe(particleKind.splash);
    expect(next[1]).toBe(0);
    expect([next[0], next[2]]).toEqual([3, -4]);
    // The splash lasts its seconds, then the drop starts again at the top with its next generation.
    let t = 0;
    while (next[3] === particleKind.splash) {
      p = next;
      next = new Float32Array(floatsPerParticle);
      stepParticle(p, next, 0, env());
      t += 1 / 60;
    }
    expect(t).toBeCloseTo(Math.ceil(rainDrop.splashSeconds * 60) / 60, 6);
    expect(next[3]).toBe(particleKind.rain);
    expect(next[1]).toBeGreaterThanOrEqual(rainBox.height);
    expect(next[11]).toBe(3);
    expect(next[7]).toBe(5);
  });

  it('keeps a drop above the ground while it falls, inside the box that moves with the eye', () => {
    const p = new Float32Array(floatsPerParticle);
    placeDrop(p, 0, 11, 0, { eye: [0, 2, 0], ground: 0, wind: [1, 0.5] }, false);
    let eye: [number, number, number] = [0, 2, 0];
    for (let i = 0; i < 600; i++) {
      eye = [eye[0] + 0.5, 2, eye[2] - 0.2];
      stepParticle(p, p, 0, env({ eye, wind: [1, 0.5] }));
      expect(p[1]).toBeGreaterThanOrEqual(0);
      if (p[3] === particleKind.rain) {
        expect(Math.abs(p[0] - eye[0])).toBeLessThanOrEqual(rainBox.halfWidth + 1e-3);
        expect(Math.abs(p[2] - eye[2])).toBeLessThanOrEqual(rainBox.halfWidth + 1e-3);
      }
    }
  });

  it('leaves the drops beyond the rain count where they are', () => {
    const p = particle([1, 5, 1, particleKind.rain, 0, -8, 0, 150, 0, 0, 0.01, 0]);
    const before = [...p];
    stepParticle(p, p, 0, env({ rainCount: 150 }));
    expect([...p]).toEqual(before);
    stepParticle(p, p, 0, env({ rainCount: 151 }));
    expect(p[1]).toBeLessThan(5);
  });

  it('places each drop from its seed and generation alone: the same again, another for the next', () => {
    const a = new Float32Array(floatsPerParticle);
    const b = new Float32Array(floatsPerParticle);
    const where = {
      eye: [10, 2, -3] as [number, number, number],
      ground: 0,
      wind: [0, 0] as [number, number],
    };
    placeDrop(a, 0, 42, 7, where, true);
    placeDrop(b, 0, 42, 7, where, true);
    expect([...a]).toEqual([...b]);
    placeDrop(b, 0, 42, 8, where, true);
    expect(b[0]).not.toBe(a[0]);
    expect(particleHash(1)).not.toBe(particleHash(2));
    // The random numbers spread over [0, 1): their mean over many seeds is near ½.
    let sum = 0;
    for (let s = 0; s < 4000; s++) sum += particleRandom3(s, 0)[0];
    expect(sum / 4000).toBeCloseTo(0.5, 1);
  });

  it('holds a dead effect particle still', () => {
    const p = particle([1, 2, 3, particleKind.smoke, 1, 1, 1, 9, 2, 2, 0.3, 0]);
    const before = [...p];
    stepParticle(p, p, 0, env());
    expect([...p]).toEqual(before);
  });
});
