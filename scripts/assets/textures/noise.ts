/**
 * Tileable noise for the texture script, integer-hashed so every engine gives the same texels: value
 * noise on a lattice that wraps with the period, summed over octaves whose periods double (so the sum
 * wraps too, and the texture tiles with REPEAT, book chapter 7: tileable images).
 */

/** A well-mixed 32-bit value (the murmur3 finaliser, 32-bit integer arithmetic only). */
function mix(h: number): number {
  h = Math.imul(h ^ (h >>> 16), 0x85ebca6b) >>> 0;
  h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35) >>> 0;
  return (h ^ (h >>> 16)) >>> 0;
}

/** A value in [0, 1) for lattice point (x, y) of stream `seed`. */
export function hash2(seed: number, x: number, y: number): number {
  const h = mix((mix(seed >>> 0) ^ Math.imul(x | 0, 0x27d4eb2d) ^ Math.imul(y | 0, 0x165667b1)) >>> 0);
  return h / 4294967296;
}

function smooth(t: number): number {
  return t * t * (3 - 2 * t);
}

/** Value noise in [0, 1) at (u, v) in [0, 1)², on a `period`-cell lattice that wraps. */
export function valueNoise(seed: number, u: number, v: number, period: number): number {
  const x = u * period;
  const y = v * period;
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const fx = smooth(x - x0);
  const fy = smooth(y - y0);
  const wrap = (n: number) => ((n % period) + period) % period;
  const a = hash2(seed, wrap(x0), wrap(y0));
  const b = hash2(seed, wrap(x0 + 1), wrap(y0));
  const c = hash2(seed, wrap(x0), wrap(y0 + 1));
  const d = hash2(seed, wrap(x0 + 1), wrap(y0 + 1));
  return (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy;
}

/** Octaves of value noise from `period` up, each half the amplitude of the last, normalised to [0, 1). */
export function fractalNoise(seed: number, u: number, v: number, period: number, octaves: number): number {
  let sum = 0;
  let amplitude = 1;
  let total = 0;
  for (let o = 0; o < octaves; o++) {
    sum += amplitude * valueNoise(seed + o * 101, u, v, period << o);
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}
