import { floatsPerParticle, gravity, kindMotion } from './particle-kinds';

/** What one step of every effect particle needs to know of the world. */
export interface StepEnvironment {
  /** Seconds to advance. */
  dt: number;
  /** The ground's height (the races are flat at y = 0). */
  ground: number;
}

/**
 * One explicit Euler step of one effect particle (chapter 10, particle systems: each particle's state is updated over time), the CPU
 * reference of shaders/particle-update.vert.glsl: `from` and `to` are particle buffers (12 floats a
 * particle) and may be the same. The effects feel a share of gravity, smoke's rise and the air's drag;
 * sparks bounce; a particle past its life stays dead (the emitters reuse its slot). The rain is not
 * stepped: a drop's place is a function of the clock (rain-drops.ts).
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
  if (age < life) {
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
