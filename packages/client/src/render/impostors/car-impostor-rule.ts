/**
 * When a car is drawn as its impostor (book chapter 9, self-exercise 9.4.2 #2, the billboard
 * cloud of the car): when the diagonal of its box, projected on the screen, is shorter than a number of
 * pixels (`carImpostorPixels`). A segment of length L at distance d in front of a perspective camera of
 * vertical field of view f spans L·h / (2·d·tan(f/2)) of the h pixels of the screen's height (the
 * book's hint: diag_ss = diag · P[1][1] / |z_car| · h/2, with P[1][1] = 1/tan(f/2), 4.6.2.1 Perspective
 * Projection), so a car switches at d = L·h / (2·p·tan(f/2)); an orthographic camera (the top view,
 * 4.6.2.3 Orthographic Projection) shows it at the same size wherever it is. Measuring the box's
 * diagonal, not only the distance, "indirectly estimates at which distance texture magnification would
 * happen" (the book).
 */

/** The projected length, pixels, of a segment `length` long at `distance` from the eye (a projection
 * matrix, column-major: its [5] is 1/tan(f/2); its [11] is 0 for an orthographic one). */
export function projectedPixels(
  length: number,
  distance: number,
  projection: ArrayLike<number>,
  heightPixels: number,
): number {
  const scale = projection[5] * (heightPixels / 2);
  if (projection[11] === 0) return length * scale;
  return (length * scale) / Math.max(distance, 1e-6);
}

/** The distance at which a perspective camera of vertical field of view `fovY` (radians) shows a car's
 * `diagonal` at `pixels` on a screen `heightPixels` tall: beyond it the car is an impostor. */
export function carSwitchDistance(
  diagonal: number,
  fovY: number,
  heightPixels: number,
  pixels: number,
): number {
  if (!(pixels > 0)) throw new Error(`car impostor: the threshold must be > 0 pixels, got ${pixels}`);
  return (diagonal * heightPixels) / (2 * pixels * Math.tan(fovY / 2));
}

/**
 * True when a car is drawn as its impostor: its box's `diagonal` at `depth` (the box centre's distance
 * in front of the eye along the view direction, the book's |z_car|) spans fewer than `pixels`.
 */
export function drawsCarImpostor(
  depth: number,
  diagonal: number,
  projection: ArrayLike<number>,
  heightPixels: number,
  pixels: number,
): boolean {
  return projectedPixels(diagonal, depth, projection, heightPixels) < pixels;
}
