/**
 * The picture a headlight projects (book 7.7.5, projective texture mapping; the exercise of chapter 7):
 * a low beam's pool, bright in the middle and fading to the cone's rim, with the sharp horizontal cut-off
 * of a dipped beam (little light above the horizon, so it does not dazzle) and the step up on the kerb's
 * side, and a few faint rings of the reflector. Deterministic (no random numbers), small: made when the
 * setting is first on, the same texels every time.
 */

/** Texels per side. */
export const headlightPatternSize = 64;

/** The pattern's intensity (0–1) at (u, v) ∈ [0, 1]², v up: the cone's axis at the centre. */
export function headlightIntensity(u: number, v: number): number {
  const x = 2 * u - 1;
  const y = 2 * v - 1;
  const r = Math.hypot(x, y);
  if (r >= 1) return 0;
  // The pool: wider than high, brightest a little below the axis (the beam is aimed down at the road).
  const pool = Math.exp(-((x / 0.75) ** 2 + ((y + 0.15) / 0.45) ** 2));
  // The cut-off: above it only a tenth of the light, a step 15 % higher on the right (the kerb's side).
  const cutoff = x > 0.1 ? 0.15 : 0.05;
  const above = y > cutoff ? 0.1 : 1;
  // The reflector's faint rings, and the rim's soft edge.
  const rings = 0.9 + 0.1 * Math.cos(r * 22);
  const rim = Math.min(1, (1 - r) / 0.15);
  return Math.min(1, pool * above * rings * rim * 1.2);
}

/** The pattern as rgba8 texels (grey), rows bottom to top as GL reads them. */
export function headlightPattern(size = headlightPatternSize): Uint8Array {
  const texels = new Uint8Array(size * size * 4);
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const value = Math.round(255 * headlightIntensity((i + 0.5) / size, (j + 0.5) / size));
      texels.set([value, value, value, 255], (j * size + i) * 4);
    }
  return texels;
}
