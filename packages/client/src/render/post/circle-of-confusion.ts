/**
 * The circle of confusion of the photographer's depth of field (book §10.1.2, client 10.0), in pixels.
 *
 * The book's client blurs by a radius that grows linearly outside an in-focus interval and divides both
 * sides by (dof[0] − near) with a `near` it never sets (so 0). We use the thin lens instead: a point at
 * distance z seen by a lens focused at f has a blur circle of diameter A·F/(f − F) · |z − f| / z. Folding
 * the lens's constants into `aperture` — the circle, in pixels, of a point at infinity — gives
 *
 *   c(z) = aperture · |z − f| / z,
 *
 * 0 at the focus distance, growing on both sides (faster in front, as a lens does), capped at `maxRadius`
 * ("the value of c is clamped in the range [0.0, R_max]"). The shader of the depth-of-field pass computes
 * the same expression.
 */
export function circleOfConfusion(
  distance: number,
  focusDistance: number,
  aperture: number,
  maxRadius: number,
): number {
  if (!(distance > 0)) throw new Error(`depth of field: distance ${distance} must be > 0`);
  if (!(focusDistance > 0)) throw new Error(`depth of field: focus distance ${focusDistance} must be > 0`);
  return Math.min(maxRadius, (aperture * Math.abs(distance - focusDistance)) / distance);
}

/**
 * Whether a sample `offset` pixels away contributes to a pixel (the gather of the depth-of-field pass,
 * made depth-aware so a sharp object does not bleed, the book's "depth discontinuities" artefact):
 *
 * - the pixel itself always counts;
 * - a sample spreads as far as its own circle (a blurred object in front spreads over what is behind it);
 * - a sample *behind* the pixel spreads no farther than the pixel's own circle, so a blurred background
 *   does not wash over a sharp object in front of it, and a sharp object (circle 0) never spreads.
 */
export function sampleContributes(
  offset: number,
  sampleCoc: number,
  sampleDistance: number,
  pixelCoc: number,
  pixelDistance: number,
): boolean {
  const reach = sampleDistance > pixelDistance ? Math.min(sampleCoc, pixelCoc) : sampleCoc;
  return Math.abs(offset) <= reach;
}
