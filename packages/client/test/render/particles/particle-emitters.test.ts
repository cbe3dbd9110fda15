import { describe, expect, it } from 'vitest';
import {
  confettiBurst,
  confettiSeconds,
  EffectEmitters,
  type EmitterCar,
  maxSmokePerSecond,
  slipSpeed,
  smokeRate,
  smokeSlipThreshold,
  sparkRate,
} from '../../../src/render/particles/particle-emitters';
import { maxEffectParticles, particleKind } from '../../../src/render/particles/particle-kinds';

const car = (over: Partial<EmitterCar> = {}): EmitterCar => ({
  id: 1,
  position: [10, 0, 20],
  orientation: 0,
  linearVelocity: [0, 0, 15],
  speed: 15,
  forwardSpeed: 15,
  touchingWall: false,
  impactImpulse: 0,
  finishTick: -1,
  ...over,
});

/** A car sliding sideways at `slip` m/s while rolling forward at 10 m/s. */
const sliding = (slip: number, over: Partial<EmitterCar> = {}) =>
  car({ speed: Math.hypot(10, slip), forwardSpeed: 10, linearVelocity: [slip, 0, 10], ...over });

/** Runs the emitters for `seconds` at 60 frames a second; the counts summed, the born particles kept. */
function run(emitters: EffectEmitters, cars: EmitterCar[], seconds: number, player = 1, start = 0) {
  const total = { smoke: 0, spark: 0, confetti: 0 };
  const born: Float32Array[] = [];
  const frames = Math.round(seconds * 60);
  for (let f = 1; f <= frames; f++) {
    const c = emitters.emit(cars, player, start + f / 60, 1 / 60);
    total.smoke += c.smoke;
    total.spark += c.spark;
    total.confetti += c.confetti;
    born.push(...emitters.takeBorn().map((b) => b.data));
  }
  return { total, born };
}

describe('the particle emitters fed from the race state (chapter 10, particle systems)', () => {
  it('smokes a sliding car at its rate, and a car rolling straight not at all', () => {
    expect(slipSpeed(sliding(4))).toBeCloseTo(4, 6);
    expect(smokeRate(smokeSlipThreshold)).toBe(0);
    expect(smokeRate(100)).toBe(maxSmokePerSecond);
    const still = run(new EffectEmitters(1), [car()], 2);
    expect(still.total).toEqual({ smoke: 0, spark: 0, confetti: 0 });
    const slide = run(new EffectEmitters(1), [sliding(4)], 2);
    // The fractions carry from frame to frame: two seconds give the rate times two, to one puff.
    expect(Math.abs(slide.total.smoke - 2 * smokeRate(4))).toBeLessThanOrEqual(1);
    expect(slide.born.every((p) => p[3] === particleKind.smoke)).toBe(true);
    // From behind the car (it faces +z from z = 20).
    expect(slide.born.every((p) => p[2] < 20)).toBe(true);
  });

  it('throws sparks only while a car scrapes a wall fast enough', () => {
    expect(sparkRate(car({ touchingWall: true, speed: 1 }))).toBe(0);
    const scrape = run(new EffectEmitters(2), [car({ touchingWall: true, impactImpulse: 100 })], 1);
    expect(
      Math.abs(scrape.total.spark - sparkRate(car({ touchingWall: true, impactImpulse: 100 }))),
    ).toBeLessThanOrEqual(1);
    expect(scrape.total.smoke).toBe(0);
    expect(scrape.born.every((p) => p[3] === particleKind.spark && p[5] > 0)).toBe(true);
  });

  it('bursts the confetti once, over the player finishing, and not over a rival', () => {
    const finished = car({ finishTick: 100 });
    const player = run(new EffectEmitters(3), [finished], confettiSeconds + 1);
    expect(player.total.confetti).toBe(confettiBurst);
    const rival = run(new EffectEmitters(3), [finished], confettiSeconds + 1, 2);
    expect(rival.total.confetti).toBe(0);
  });

  it('keeps the live count bounded by the rate times the lifetime', () => {
    const emitters = new EffectEmitters(4);
    run(emitters, [sliding(100)], 6);
    // Smoke lives at most 2 s: at most 2 s of the largest rate is alive.
    const alive = emitters.alive(6);
    expect(alive).toBeGreaterThan(maxSmokePerSecond * 1.2 - 2);
    expect(alive).toBeLessThanOrEqual(maxSmokePerSecond * 2 + 1);
    expect(emitters.alive(6 + 2.01)).toBe(0);
  });

  it('gives the same particles for the same seed, and others for another', () => {
    const a = run(new EffectEmitters(7), [sliding(5)], 1).born;
    const b = run(new EffectEmitters(7), [sliding(5)], 1).born;
    const c = run(new EffectEmitters(8), [sliding(5)], 1).born;
    expect(a.map((p) => [...p])).toEqual(b.map((p) => [...p]));
    expect(a.map((p) => [...p])).not.toEqual(c.map((p) => [...p]));
  });

  it('reuses the oldest slot when the ring is full, and emits nothing in a paused frame', () => {
    const emitters = new EffectEmitters(9);
    const slots: number[] = [];
    for (let f = 1; f <= 360; f++) {
      emitters.emit([car({ touchingWall: true, impactImpulse: 1e6 })], 1, f / 60, 1 / 60);
      slots.push(...emitters.takeBorn().map((b) => b.slot));
    }
    expect(Math.max(...slots)).toBe(maxEffectParticles - 1);
    expect(slots.length).toBeGreaterThan(maxEffectParticles);
    expect(slots[maxEffectParticles]).toBe(0);
    expect(emitters.emit([sliding(9)], 1, 3, 0)).toEqual({ smoke: 0, spark: 0, confetti: 0 });
  });
});
