import { describe, expect, it } from 'vitest';
import { edgeStrength, prewitt, sobel } from '../../../src/render/post/edge-kernels';

describe('edge detection (book chapter 10, Sobel and Prewitt)', () => {
  const width = 9;
  const height = 5;
  /** A vertical step of contrast 0.5 between x = 3 and x = 4. */
  const step = Float64Array.from({ length: width * height }, (_, i) => (i % width <= 3 ? 0.25 : 0.75));

  it('Sobel and Prewitt of a step edge peak on the edge at the step contrast (normalised), 0 on flat ground', () => {
    for (const op of [sobel, prewitt]) {
      const row = Array.from({ length: width }, (_, x) => edgeStrength(step, width, height, x, 2, op));
      expect(row[3]).toBeCloseTo(0.5, 12);
      expect(row[4]).toBeCloseTo(0.5, 12);
      expect(Math.max(...row)).toBe(row[3]);
      for (const x of [0, 1, 2, 5, 6, 7, 8]) expect(row[x]).toBe(0);
    }
  });

  it('normalising divides by the masks’ gain: unnormalised Sobel would be 4× the contrast', () => {
    const raw = edgeStrength(step, width, height, 3, 2, { ...sobel, gain: 1 });
    expect(raw).toBeCloseTo(4 * 0.5, 12);
  });

  it('rotating the image 90° gives the same strength (Δx and Δy swap)', () => {
    const rotated = Float64Array.from({ length: width * height }, (_, i) => {
      const x = i % height;
      const y = Math.floor(i / height);
      return step[x * width + y];
    });
    expect(edgeStrength(rotated, height, width, 2, 3, sobel)).toBeCloseTo(
      edgeStrength(step, width, height, 3, 2, sobel),
      12,
    );
  });
});
