import { describe, expect, it } from 'vitest';
import {
  blur2D,
  blurPass,
  boxWeights,
  type GreyImage,
  gaussianRadius,
  gaussianWeights,
  tapsPerPixel,
  unsharpMask,
} from '../../../src/render/post/blur-kernels';

/** A test image with detail at every scale: a bright square, a diagonal ramp and a seeded speckle. */
function testImage(width: number, height: number): GreyImage {
  const pixels = new Float64Array(width * height);
  let s = 12345;
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      s = (s * 1103515245 + 12345) % 2147483648;
      const square = x > 8 && x < 20 && y > 5 && y < 15 ? 1 : 0;
      pixels[y * width + x] = square + (x + y) / (width + height) + (s / 2147483648) * 0.3;
    }
  return { width, height, pixels };
}

const sum = (values: ArrayLike<number>) => Array.from(values).reduce((a, b) => a + b, 0);

describe('blur kernels (book §10.1.1 Blurring)', () => {
  it('Gaussian weights sum to 1, are symmetric and peak in the middle, N = ⌈3σ⌉', () => {
    for (const sigma of [0.5, 1, 2.3, 5]) {
      const w = gaussianWeights(sigma);
      expect(w.length).toBe(2 * gaussianRadius(sigma) + 1);
      expect(sum(w)).toBeCloseTo(1, 6);
      const r = (w.length - 1) / 2;
      for (let i = 0; i < r; i++) {
        expect(w[i]).toBeCloseTo(w[w.length - 1 - i], 7);
        expect(w[i]).toBeLessThan(w[i + 1]);
      }
    }
    expect(gaussianRadius(1)).toBe(3);
    expect(() => gaussianWeights(0)).toThrow(/sigma 0/);
  });

  it('box weights are 2N + 1 equal weights summing to 1 (an impulse gives 1/25 on a 5×5 window)', () => {
    const w = boxWeights(2);
    expect(Array.from(w)).toEqual(new Array(5).fill(w[0]));
    expect(sum(w)).toBeCloseTo(1, 6);
    const impulse: GreyImage = { width: 9, height: 9, pixels: new Float64Array(81) };
    impulse.pixels[4 * 9 + 4] = 1;
    const out = blurPass(blurPass(impulse, w, 'x'), w, 'y');
    for (let y = 0; y < 9; y++)
      for (let x = 0; x < 9; x++) {
        const inside = Math.abs(x - 4) <= 2 && Math.abs(y - 4) <= 2;
        expect(out.pixels[y * 9 + x]).toBeCloseTo(inside ? 1 / 25 : 0, 7);
      }
    expect(() => boxWeights(-1)).toThrow(/radius -1/);
  });

  it('two separable passes (x then y) equal the 2D kernel on a test image', () => {
    const image = testImage(31, 23);
    for (const w of [gaussianWeights(1.5), boxWeights(3)]) {
      const separable = blurPass(blurPass(image, w, 'x'), w, 'y');
      const full = blur2D(image, w);
      let worst = 0;
      for (let i = 0; i < full.pixels.length; i++)
        worst = Math.max(worst, Math.abs(separable.pixels[i] - full.pixels[i]));
      expect(worst).toBeLessThan(1e-12);
      // And the blur did something: the result is not the image.
      let moved = 0;
      for (let i = 0; i < full.pixels.length; i++)
        moved = Math.max(moved, Math.abs(full.pixels[i] - image.pixels[i]));
      expect(moved).toBeGreaterThan(0.1);
    }
  });

  it('a constant image stays constant', () => {
    const image: GreyImage = { width: 12, height: 7, pixels: new Float64Array(84).fill(0.37) };
    const out = blurPass(blurPass(image, gaussianWeights(2), 'x'), gaussianWeights(2), 'y');
    for (const v of out.pixels) expect(v).toBeCloseTo(0.37, 6);
  });

  it('taps per pixel: separable 2(2N + 1), direct (2N + 1)²', () => {
    expect(tapsPerPixel(3, true)).toBe(14);
    expect(tapsPerPixel(3, false)).toBe(49);
  });

  it('unsharp masking: λ = 0 is the identity, a blurred step regains λ·(I − I_smooth)', () => {
    const step: GreyImage = {
      width: 16,
      height: 1,
      pixels: new Float64Array(16).map((_, x) => (x < 8 ? 0.2 : 0.8)),
    };
    const smooth = blurPass(step, gaussianWeights(1), 'x');
    expect(Array.from(unsharpMask(step, smooth, 0).pixels)).toEqual(Array.from(step.pixels));
    const sharp = unsharpMask(step, smooth, 0.6);
    expect(sharp.pixels[7]).toBeCloseTo(0.2 + 0.6 * (0.2 - smooth.pixels[7]), 12);
    expect(sharp.pixels[7]).toBeLessThan(0.2);
    expect(sharp.pixels[8]).toBeGreaterThan(0.8);
  });
});
