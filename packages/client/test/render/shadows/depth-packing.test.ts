import { describe, expect, it } from 'vitest';
import {
  packDepth,
  roundTripError,
  storeInRgba8,
  unpackDepth,
} from '../../../src/render/shadows/depth-packing';

/** 10⁵ depths in [0, 1) from a fixed Lehmer stream (the same every run). */
function depths(count: number): number[] {
  const out: number[] = [];
  let s = 1;
  for (let i = 0; i < count; i++) {
    s = (s * 16807) % 2147483647;
    out.push(s / 2147483647);
  }
  return out;
}

describe("8.3.1 Encoding the Depth Value in an RGBA Texture: the book's base 256 against 255", () => {
  const sample = depths(100_000);

  it("the book's base 256 keeps about 9 bits through an RGBA8 target: max error ≈ 1.97e-3, mean ≈ 9.8e-4", () => {
    const book = roundTripError(sample, 256);
    expect(book.max).toBeGreaterThan(1.9e-3);
    expect(book.max).toBeLessThanOrEqual(2.0e-3);
    expect(book.mean).toBeGreaterThan(9e-4);
    expect(book.mean).toBeLessThan(1.05e-3);
  });

  it('base 255 round-trips to float precision: max error ≤ 1e-7', () => {
    const corrected = roundTripError(sample, 255);
    expect(corrected.max).toBeLessThanOrEqual(1e-7);
    expect(corrected.mean).toBeLessThan(2e-8);
  });

  it('with base 255 the leading channels are whole levels k/255 (an RGBA8 target keeps them); with 256 they are not', () => {
    let moved255 = 0;
    let moved256 = 0;
    for (const d of sample.slice(0, 1000))
      for (const [base, keep] of [
        [255, (e: number) => (moved255 = Math.max(moved255, e))],
        [256, (e: number) => (moved256 = Math.max(moved256, e))],
      ] as const) {
        const channels = packDepth(d, base);
        const stored = storeInRgba8(channels);
        for (let i = 0; i < 2; i++) keep(Math.abs(stored[i] - channels[i]));
      }
    // Float32 rounding only (a level is 1/255 ≈ 3.9e-3), against up to half a level with the book's base.
    expect(moved255).toBeLessThan(1e-4);
    expect(moved256).toBeGreaterThan(1.8e-3);
  });

  it('unpacking is d = c₀ + c₁/B + c₂/B² + c₃/B³', () => {
    expect(unpackDepth([0.5, 0.5, 0, 0], 256)).toBeCloseTo(0.5 + 0.5 / 256, 7);
    expect(unpackDepth([0, 0, 0, 1], 255)).toBeCloseTo(1 / 255 ** 3, 12);
  });
});
