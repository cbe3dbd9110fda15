/**
 * Keyed random streams for the tracer (after pbrt-v4: every pixel sample has its own stream, keyed by
 * pixel and sample index, so a picture does not depend on the order or the thread that renders its
 * pixels). Counter-based: the n-th number of the stream keyed (seed, a, b) is a hash of those four
 * integers, so streams need no state beyond a counter and any stream can be jumped to directly.
 *
 * The hash is a 32-bit integer mixer (the finaliser of MurmurHash3 / SplitMix32, applied in rounds
 * with the key words folded in), all in Math.imul and >>> 0 so every engine gives the same bits.
 */
export class RandomStream {
  private key0 = 0;
  private key1 = 0;
  private counter = 0;

  constructor(seed = 0, a = 0, b = 0) {
    this.reset(seed, a, b);
  }

  /** Restarts the stream keyed by (seed, a, b): for the tracer, a = pixel index and b = sample index. */
  reset(seed: number, a: number, b: number): this {
    this.key0 = mix(mix(seed >>> 0) ^ (a >>> 0));
    this.key1 = mix(this.key0 ^ mix((b >>> 0) + 0x9e3779b9));
    this.counter = 0;
    return this;
  }

  /** Next 32-bit unsigned integer. */
  uint32(): number {
    const n = this.counter++;
    return mix(mix((this.key1 + Math.imul(n, 0x9e3779b9)) >>> 0) ^ this.key0);
  }

  /** A float uniformly distributed in [0, 1) (24 bits: never rounds up to 1). */
  float(): number {
    return (this.uint32() >>> 8) / 16777216;
  }

  /** A float uniformly distributed in [min, max). */
  range(min: number, max: number): number {
    return min + (max - min) * this.float();
  }
}

function mix(x: number): number {
  let z = (x + 0x9e3779b9) >>> 0;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
  return (z ^ (z >>> 16)) >>> 0;
}
