import { particleRandom3 } from './particle-hash';
import { floatsPerParticle, gravity, kindMotion, particleKind, rainBox, rainDrop } from './particle-kinds';

/** What one step of every particle needs to know of the world. */
export interface StepEnvironment {
  /** Seconds to advance. */
  dt: number;
  /** The eye, world space: the rain's box moves with it. */
  eye: readonly [number, number, number];
  /** The ground's height (the races are flat at y = 0). */
  ground: number;
  /** Raindrops alive: those with a seed below it fall, the others wait hidden (the `rain` setting). */
  rainCount: number;
  /** Wind, m/s, slanting the rain. */
  wind: readonly [number, number];
}

/** x wrapped into [centre − half, centre + half): a drop that leaves the moving box comes back on the other side. */
function wrapAround(x: number, centre: number, half: number): number {
  const size = 2 * half;
  const d = x - centre + half;
  return centre - half + (d - Math.floor(d / size) * size);
}

/**
 * A raindrop placed anew at the top of the box around the eye (`fromTop`) or anywhere in it (the first
 * fill, so the sky is not empty while the first drops fall), from its seed and generation alone.
 */
export function placeDrop(
  out: Float32Array,
  offset: number,
  seed: number,
  generation: number,
  env: Pick<StepEnvironment, 'eye' | 'ground' | 'wind'>,
  fromTop: boolean,
): void {
  const [u, v, w] = particleRandom3(seed, generation);
  const top = env.ground + rainBox.height;
  out[offset] = env.eye[0] + (u * 2 - 1) * rainBox.halfWidth;
  out[offset + 1] = fromTop ? top + w : env.ground + w * rainBox.height;
  out[offset + 2] = env.eye[2] + (v * 2 - 1) * rainBox.halfWidth;
  out[offset + 3] = particleKind.rain;
  out[offset + 4] = env.wind[0];
  out[offset + 5] = -rainDrop.fallSpeed;
  out[offset + 6] = env.wind[1];
  out[offset + 7] = seed;
  out[offset + 8] = 0;
  out[offset + 9] = 0;
  out[offset + 10] = rainDrop.size;
  out[offset + 11] = generation;
}

/**
 * One explicit Euler step of one particle (chapter 10, particle systems: each particle's state is updated over time), the CPU
 * reference of shaders/particle-update.vert.glsl: `from` and `to` are particle buffers (12 floats a
 * particle) and may be the same. A raindrop falls at its terminal speed, wraps around the box moving
 * with the eye, and on reaching the ground becomes a splash for `splashSeconds`, then falls again from
 * the top (placed by its next generation). The effects feel a share of gravity, smoke's rise and the
 * air's drag; sparks bounce; a particle past its life stays dead (the emitters reuse its slot).
 */
export function stepParticle(
  from: Float32Array,
  to: Float32Array,
  offset: number,
  env: StepEnvironment,
): void {
  const p = from.subarray(offset, offset + floatsPerParticle);
  let [x, y, z, kind, vx, vy, vz, seed, age, life, size, generation] = p;
  const { dt } = env;
  if (kind === particleKind.rain || kind === particleKind.splash) {
    if (seed >= env.rainCount) {
      to.set(p, offset);
      return;
    }
    if (kind === particleKind.splash) {
      age += dt;
      size += kindMotion[particleKind.splash].growth * dt;
      if (age >= rainDrop.splashSeconds) {
        placeDrop(to, offset, seed, generation + 1, env, true);
        return;
      }
    } else {
      x = wrapAround(x + vx * dt, env.eye[0], rainBox.halfWidth);
      y += vy * dt;
      z = wrapAround(z + vz * dt, env.eye[2], rainBox.halfWidth);
      if (y <= env.ground) {
        // chapter 10, particle systems: rain is removed when it hits the ground; here it splashes first.
        y = env.ground;
        kind = particleKind.splash;
        age = 0;
        life = rainDrop.splashSeconds;
        size = rainDrop.splashSize;
        vx = 0;
        vy = 0;
        vz = 0;
      }
    }
  } else if (age < life) {
    const m = kindMotion[kind];
    vy += (m.buoyancy - m.gravityScale * gravity) * dt;
    const damping = Math.exp(-m.drag * dt);
    vx *= damping;
    vy *= damping;
    vz *= damping;
    x += vx * dt;
    y += vy * dt;
    z += vz * dt;
    if (y < env.ground) {
      y = env.ground;
      vy = -vy * m.bounce;
    }
    age += dt;
    size += m.growth * dt;
  }
  to[offset] = x;
  to[offset + 1] = y;
  to[offset + 2] = z;
  to[offset + 3] = kind;
  to[offset + 4] = vx;
  to[offset + 5] = vy;
  to[offset + 6] = vz;
  to[offset + 7] = seed;
  to[offset + 8] = age;
  to[offset + 9] = life;
  to[offset + 10] = size;
  to[offset + 11] = generation;
}

/** Every particle of a buffer, one step (the reference of one transform-feedback draw). */
export function stepParticles(from: Float32Array, to: Float32Array, env: StepEnvironment): void {
  for (let offset = 0; offset < from.length; offset += floatsPerParticle) stepParticle(from, to, offset, env);
}
