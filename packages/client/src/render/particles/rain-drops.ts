import { particleHash, particleRandom3 } from './particle-hash';
import { kindMotion, particleKind, rainBox, rainDrop } from './particle-kinds';

/**
 * The rain as a function of time (chapter 10, particle systems: each particle has a lifespan, and rain
 * is removed when it reaches the ground): drop `i` falls from the top of the box round the eye, splashes
 * on the ground, and falls again, once every `rainPeriod` seconds, its cycles shifted by a phase of its
 * own so the drops do not fall in step. Where it falls in each cycle comes from its index and the
 * cycle's number through `particleRandom3`, and its place across the box is wrapped round the eye. So a
 * drop's state is known from the clock alone and the GPU computes it in the vertex shader
 * (shaders/particle.vert.glsl, RAIN_DROPS): no buffer of drops, no step per frame, nothing uploaded —
 * the frame's JavaScript does not grow with the number of drops. This file is the shader's CPU
 * reference (the tests check it); the book steps every particle, which the effects still do
 * (particle-step.ts).
 */

/** Seconds a drop falls from the top of the box to the ground. */
export const rainFallSeconds = rainBox.height / rainDrop.fallSpeed;
/** One cycle of a drop: its fall and its splash. */
export const rainPeriod = rainFallSeconds + rainDrop.splashSeconds;

/** The clock as the shader gets it: whole cycles since 0 and the seconds into the current one (float
 * precision stays fine after hours, where the time itself in a float would not). */
export interface RainClock {
  cycle: number;
  seconds: number;
}

export function rainClock(time: number): RainClock {
  const cycle = Math.floor(time / rainPeriod);
  return { cycle, seconds: time - cycle * rainPeriod };
}

/** One drop at one moment, as the particle shader draws it. */
export interface RainDropState {
  position: [number, number, number];
  kind: typeof particleKind.rain | typeof particleKind.splash;
  velocity: [number, number, number];
  /** Seconds into its fall (a drop) or its splash. */
  age: number;
  life: number;
  size: number;
  /** The cycle it is in (its generation: where it falls comes from it). */
  generation: number;
}

/** The drop's own shift of its cycles, a share of the period in [0, 1). */
export function rainPhase(index: number): number {
  return (particleHash((index ^ 0x5bd1e995) >>> 0) & 0xffffff) / 16777216;
}

/** x wrapped into [centre − half, centre + half): the box moves with the eye, the rain stays in place. */
export function wrapRound(x: number, centre: number, half: number): number {
  const size = 2 * half;
  const d = x - centre + half;
  return centre - half + (d - Math.floor(d / size) * size);
}

/**
 * Drop `index` at the clock's moment, for the eye at `eye`, with the wind (m/s, x and z) slanting it.
 * The ground is at y = 0 (the races are flat).
 */
export function rainDropAt(
  index: number,
  clock: RainClock,
  eye: readonly [number, number, number],
  wind: readonly [number, number],
): RainDropState {
  let local = clock.seconds + rainPhase(index) * rainPeriod;
  let generation = clock.cycle;
  if (local >= rainPeriod) {
    local -= rainPeriod;
    generation += 1;
  }
  const [u, v] = particleRandom3(index, generation);
  const falling = local < rainFallSeconds;
  // Along the wind while it falls; where it landed while it splashes.
  const drift = falling ? local : rainFallSeconds;
  const x = wrapRound(u * 2 * rainBox.halfWidth + wind[0] * drift, eye[0], rainBox.halfWidth);
  const z = wrapRound(v * 2 * rainBox.halfWidth + wind[1] * drift, eye[2], rainBox.halfWidth);
  if (falling)
    return {
      position: [x, rainBox.height - rainDrop.fallSpeed * local, z],
      kind: particleKind.rain,
      velocity: [wind[0], -rainDrop.fallSpeed, wind[1]],
      age: local,
      life: rainFallSeconds,
      size: rainDrop.size,
      generation,
    };
  const age = local - rainFallSeconds;
  return {
    position: [x, 0, z],
    kind: particleKind.splash,
    velocity: [0, 0, 0],
    age,
    life: rainDrop.splashSeconds,
    size: rainDrop.splashSize + kindMotion[particleKind.splash].growth * age,
    generation,
  };
}
