/**
 * The CPU reference of 8.3.1 Encoding the Depth Value in an RGBA Texture, as `shadow-map.frag.glsl`
 * and `shadow-receive.glsl` compute it on the GPU (in 32-bit floats, as here with Math.fround):
 * d ≈ c₀ + c₁/B + c₂/B² + c₃/B³, channel i the i-th "digit" of d in base B (eq. 8.2: shift with
 * fract(d·Bⁱ), mask by subtracting the next digit over B).
 *
 * The book takes B = 256, but an RGBA8 target stores round(c·255)/255: a digit k/256 comes back as
 * round(k·255/256)/255, off by up to half a level, and the first channel's error (≈ 1/510) survives
 * the sum — about 9 bits of depth, not 32. With B = 255 every digit k/255 is stored exactly and the
 * round trip keeps what a float can hold.
 */
export type PackingBase = 255 | 256;

const f = Math.fround;

function fract(x: number): number {
  return f(x - Math.floor(x));
}

/** The four channels, each in [0, 1), the fragment shader writes for depth d ∈ [0, 1]. */
export function packDepth(d: number, base: PackingBase): [number, number, number, number] {
  const shifted = [0, 1, 2, 3].map((i) => fract(f(f(d) * f(base ** i))));
  return [0, 1, 2, 3].map((i) => (i < 3 ? f(shifted[i] - f(shifted[i + 1] / base)) : shifted[i])) as [
    number,
    number,
    number,
    number,
  ];
}

/** What an RGBA8 target keeps of a channel value: the nearest of its 256 levels k/255. */
export function storeInRgba8(channels: readonly number[]): number[] {
  return channels.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255) / 255);
}

/** The depth the lighting pass reads back from four stored channels. */
export function unpackDepth(channels: readonly number[], base: PackingBase): number {
  let d = 0;
  for (let i = 3; i >= 0; i--) d = f(f(d / base) + f(channels[i]));
  return d;
}

/** The round trip's error over these depths: pack, store in RGBA8, unpack. */
export function roundTripError(depths: readonly number[], base: PackingBase): { max: number; mean: number } {
  let max = 0;
  let sum = 0;
  for (const d of depths) {
    const e = Math.abs(unpackDepth(storeInRgba8(packDepth(d, base)), base) - f(d));
    max = Math.max(max, e);
    sum += e;
  }
  return { max, mean: depths.length > 0 ? sum / depths.length : 0 };
}
