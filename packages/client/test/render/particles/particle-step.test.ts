import { describe, expect, it } from 'vitest';
import {
  floatsPerParticle,
  gravity,
  kindMotion,
  particleKind,
} from '../../../src/render/particles/particle-kinds';
import { type StepEnvironment, stepParticle } from '../../../src/render/particles/particle-step';

const env = (over: Partial<StepEnvironment> = {}): StepEnvironment => ({
  dt: 1 / 60,
  ground: 0,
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

  it('holds a dead effect particle still', () => {
    const p = particle([1, 2, 3, particleKind.smoke, 1, 1, 1, 9, 2, 2, 0.3, 0]);
    const before = [...p];
    stepParticle(p, p, 0, env());
    expect([...p]).toEqual(before);
  });
});
