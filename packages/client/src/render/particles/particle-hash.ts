/**
 * The particles' own random numbers: an integer hash (xor-shift and multiply, three rounds), the same on
 * the CPU (here, for the reference and the tests) and on the GPU (`particleHash` in
 * shaders/particle-update.vert.glsl), so a raindrop's next place depends only on its seed and its
 * generation — never on Math.random — and a run is reproducible (chapter 10, particle systems: randomise creation to avoid
 * visible patterns, but the same seed gives the same rain).
 */
export function particleHash(value: number): number {
  let x = value >>> 0;
  x ^= x >>> 16;
  x = Math.imul(x, 0x7feb352d) >>> 0;
  x ^= x >>> 15;
  x = Math.imul(x, 0x846ca68b) >>> 0;
  x ^= x >>> 16;
  return x >>> 0;
}

/** Three numbers in [0, 1) for a particle's seed and generation (as the shader draws them). */
export function particleRandom3(seed: number, generation: number): [number, number, number] {
  const a = particleHash((seed ^ particleHash(generation + 0x9e3779b9)) >>> 0);
  const b = particleHash(a);
  const c = particleHash(b);
  const unit = (h: number) => (h & 0xffffff) / 16777216;
  return [unit(a), unit(b), unit(c)];
}
