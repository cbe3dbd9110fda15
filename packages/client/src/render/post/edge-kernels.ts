/**
 * Edge detection (book chapter 10, "Edge detection", eqs. 10.13–10.17): the discrete derivatives Δx, Δy
 * as 3×3 masks, and the edge strength E = √(Δx² + Δy²). The book's toon client compares the raw Sobel
 * strength with a fixed threshold, but the Sobel masks weigh a step of contrast 1 as 4 (Prewitt as 3):
 * we divide by that gain so a threshold means the same contrast for both masks.
 */

/** A 3×3 mask, rows top to bottom (y grows downward in the book's printed matrices). */
export type Mask3 = readonly [number, number, number, number, number, number, number, number, number];

export interface EdgeOperator {
  dx: Mask3;
  dy: Mask3;
  /** E of a unit step across the mask: dividing by it normalises the strength to the step's contrast. */
  gain: number;
}

/** Prewitt (10.16). */
export const prewitt: EdgeOperator = {
  dx: [-1, 0, 1, -1, 0, 1, -1, 0, 1],
  dy: [1, 1, 1, 0, 0, 0, -1, -1, -1],
  gain: 3,
};

/** Sobel (10.17); its signs differ from Prewitt's, which the magnitude ignores. */
export const sobel: EdgeOperator = {
  dx: [1, 0, -1, 2, 0, -2, 1, 0, -1],
  dy: [-1, -2, -1, 0, 0, 0, 1, 2, 1],
  gain: 4,
};

/**
 * The normalised edge strength at (x, y) of a one-channel image (row-major, clamped at the borders):
 * √(Δx² + Δy²) / gain, so a step of contrast c gives c on the step.
 */
export function edgeStrength(
  pixels: ArrayLike<number>,
  width: number,
  height: number,
  x: number,
  y: number,
  operator: EdgeOperator,
): number {
  let dx = 0;
  let dy = 0;
  for (let j = -1; j <= 1; j++)
    for (let i = -1; i <= 1; i++) {
      const sx = Math.min(width - 1, Math.max(0, x + i));
      const sy = Math.min(height - 1, Math.max(0, y + j));
      const value = pixels[sy * width + sx];
      const k = (j + 1) * 3 + (i + 1);
      dx += operator.dx[k] * value;
      dy += operator.dy[k] * value;
    }
  return Math.sqrt(dx * dx + dy * dy) / operator.gain;
}
