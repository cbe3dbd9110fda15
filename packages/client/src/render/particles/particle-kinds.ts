/**
 * The particles of chapter 10 (chapter 10, particle systems: text only in the book): what one particle is in
 * the GPU buffer and how each kind moves. The same numbers drive the CPU reference (particle-step.ts)
 * and the transform-feedback shader (shaders/particle-update.vert.glsl gets them as uniforms), so the two
 * cannot drift apart.
 */

/**
 * One particle, three vec4 attributes back to back (12 floats):
 *   position.xyz, kind;   velocity.xyz, seed;   age, life, size, generation.
 * `seed` is the particle's own integer; `generation` counts a raindrop's respawns (both feed the hash
 * that places the next drop, so every drop falls somewhere new and the same run falls the same way).
 */
export const floatsPerParticle = 12;

/** The kinds, as the `kind` float stores them. A raindrop becomes a splash on the ground and back. */
export const particleKind = { rain: 0, smoke: 1, spark: 2, confetti: 3, splash: 4 } as const;
export type ParticleKindName = keyof typeof particleKind;

/** How a kind moves: a share of gravity, a rise (smoke's warmth), air drag (per second), growth of its size. */
export interface KindMotion {
  gravityScale: number;
  buoyancy: number;
  /** Velocity decays as exp(−drag·t). */
  drag: number;
  /** Size grows by this many metres a second (smoke spreads). */
  growth: number;
  /** A vertical bounce off the ground keeps this share of the speed (0: the particle rests). */
  bounce: number;
}

/** Gravity, m/s² (the simulation's own is planar; the particles fall in y). */
export const gravity = 9.81;

/** By kind index (particleKind). Rain falls at its terminal speed (constant velocity); a splash stays put. */
export const kindMotion: readonly KindMotion[] = [
  { gravityScale: 0, buoyancy: 0, drag: 0, growth: 0, bounce: 0 },
  { gravityScale: 0, buoyancy: 1.2, drag: 1.8, growth: 1.6, bounce: 0 },
  { gravityScale: 1, buoyancy: 0, drag: 0.6, growth: 0, bounce: 0.35 },
  { gravityScale: 0.25, buoyancy: 0, drag: 2.5, growth: 0, bounce: 0 },
  { gravityScale: 0, buoyancy: 0, drag: 0, growth: 0.9, bounce: 0 },
];

/** The rain around the camera: a box this wide (metres) moving with the eye, this tall above the ground. */
export const rainBox = { halfWidth: 14, height: 16 } as const;

/** A raindrop's fall: terminal speed (m/s; a 2 mm drop falls at about 6.5 m/s), a splash's life and size. */
export const rainDrop = { fallSpeed: 8, splashSeconds: 0.14, splashSize: 0.05, size: 0.012 } as const;

/** The most raindrops (the `rain` setting at 1) and the most effect particles alive at once (the ring). */
export const maxRainDrops = 10_000;
export const maxEffectParticles = 4096;
