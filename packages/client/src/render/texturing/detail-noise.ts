/**
 * The detail noise of chapter 7's ground (`detailNoise`, book 7.10 3D Textures and Their Use, the chapter's exercise):
 * a tileable 3D value noise, the sum of two octaves, each a lattice of random values from an integer
 * hash of (cell, seed) with smooth (C¹, 3t² − 2t³) trilinear interpolation, the lattice wrapped at the
 * octave's period so the texture repeats seamlessly in x, y and z. Deterministic: the same seed and size
 * always give the same bytes.
 */

/** The texture's texels per side. */
export const detailNoiseSize = 32;
/** Lattice cells per side of each octave (each divides the size: the noise tiles with the texture). */
const octavePeriods = [4, 8] as const;
const octaveWeights = [0.65, 0.35] as const;
/** The seed the client uses. */
export const detailNoiseSeed = 7;

/** A 32-bit integer hash of a lattice point and the seed, to [0, 1). */
function latticeValue(x: number, y: number, z: number, seed: number): number {
  let h =
    Math.imul(x, 0x8da6b343) ^
    Math.imul(y, 0xd8163841) ^
    Math.imul(z, 0xcb1ab31f) ^
    Math.imul(seed, 0x9e3779b1);
  h = Math.imul(h ^ (h >>> 15), 0x2c1b3c6d);
  h = Math.imul(h ^ (h >>> 12), 0x297a2d39);
  h ^= h >>> 15;
  return (h >>> 0) / 4294967296;
}

const smooth = (t: number) => t * t * (3 - 2 * t);
const wrap = (i: number, period: number) => ((i % period) + period) % period;

/**
 * One octave at a point given in cells (any real numbers): periodic, noise(x + period, y, z) =
 * noise(x, y, z), and likewise in y and z. In [0, 1].
 */
export function periodicValueNoise(x: number, y: number, z: number, period: number, seed: number): number {
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const z0 = Math.floor(z);
  const fx = smooth(x - x0);
  const fy = smooth(y - y0);
  const fz = smooth(z - z0);
  let sum = 0;
  for (let dz = 0; dz < 2; dz++)
    for (let dy = 0; dy < 2; dy++)
      for (let dx = 0; dx < 2; dx++) {
        const w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
        sum += w * latticeValue(wrap(x0 + dx, period), wrap(y0 + dy, period), wrap(z0 + dz, period), seed);
      }
  return sum;
}

/**
 * The noise at a point given in texels of the texture (texel centres at i + ½): the octaves summed and
 * stretched round ½ to use the byte's range. Periodic in `size` texels along each axis.
 */
export function detailNoiseAt(x: number, y: number, z: number, seed: number, size = detailNoiseSize): number {
  let sum = 0;
  octavePeriods.forEach((period, k) => {
    const scale = period / size;
    sum += octaveWeights[k] * periodicValueNoise(x * scale, y * scale, z * scale, period, seed + k);
  });
  return Math.min(1, Math.max(0, 0.5 + (sum - 0.5) * 3));
}

/** The texture's r8 texels, size³ bytes, x fastest, then y, then z (Texture3D's order). */
export function detailNoiseTexels(seed = detailNoiseSeed, size = detailNoiseSize): Uint8Array {
  if (!Number.isInteger(size) || size < 1 || octavePeriods.some((p) => size % p !== 0))
    throw new Error(
      `render: the detail noise's size must be a multiple of ${octavePeriods.join(' and ')}, got ${size}`,
    );
  const texels = new Uint8Array(size * size * size);
  for (let z = 0; z < size; z++)
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++)
        texels[(z * size + y) * size + x] = Math.round(
          255 * detailNoiseAt(x + 0.5, y + 0.5, z + 0.5, seed, size),
        );
  return texels;
}
