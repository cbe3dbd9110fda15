/**
 * Where the lens flares of book client 9.1 go (chapter 9, the lens flare, 9.2.4): screen-aligned sprites
 * along the line from the sun's position on the screen through the screen's centre, each at a fixed
 * fraction of the way (1: on the sun, 0: the centre, < 0: past it), each scaled and tinted.
 */

/** The three flare pictures (the book's SunGlowRainbow.png, Glow.png, FlareHexagon1.png), drawn in the
 * fragment shader (shaders/lens-flare.frag.glsl) from these numbers. */
export const flareKinds = { glow: 0, rainbow: 1, hexagon: 2 } as const;
export type FlareKind = keyof typeof flareKinds;

export interface Flare {
  /** Position along the sun → centre line: NDC position = along · the sun's NDC position. */
  along: number;
  /** Half-size as a fraction of the canvas's width (the book scales its quads by the width). */
  size: number;
  kind: FlareKind;
  /** Colour the sprite's luminance multiplies (added to the frame: blending ONE, ONE). */
  tint: readonly [number, number, number];
}

/**
 * The book client's eight flares (position factor, size, picture) from its code, with our tints: the
 * book's sprites are white luminance textures on coloured rectangles; ours are dim enough that the eight
 * added together light the frame without washing it out.
 */
export const bookFlares: readonly Flare[] = [
  { along: 1, size: 0.4, kind: 'rainbow', tint: [0.55, 0.5, 0.42] },
  { along: 0.5, size: 0.3, kind: 'glow', tint: [0.12, 0.09, 0.04] },
  { along: 0.1, size: 0.2, kind: 'hexagon', tint: [0.06, 0.09, 0.12] },
  { along: -0.35, size: 0.3, kind: 'hexagon', tint: [0.08, 0.06, 0.12] },
  { along: 0.08, size: 0.8, kind: 'hexagon', tint: [0.02, 0.03, 0.025] },
  { along: -0.04, size: 0.65, kind: 'hexagon', tint: [0.025, 0.02, 0.03] },
  { along: -0.51, size: 0.4, kind: 'hexagon', tint: [0.07, 0.09, 0.06] },
  { along: -0.51, size: 0.6, kind: 'glow', tint: [0.06, 0.035, 0.02] },
];

/**
 * The sun's position in normalised device coordinates for a view-space direction towards it (a point at
 * infinity: w = 0), or null when it is behind the eye (clip w ≤ 0: the book's client discards then, or
 * the flares would come back mirrored). `projection` is column-major.
 */
export function sunNdc(
  directionToSun: ArrayLike<number>,
  projection: ArrayLike<number>,
): [number, number] | null {
  const [x, y, z] = [directionToSun[0], directionToSun[1], directionToSun[2]];
  const clip = (row: number) => projection[row] * x + projection[4 + row] * y + projection[8 + row] * z;
  const w = clip(3);
  if (!(w > 1e-6)) return null;
  return [clip(0) / w, clip(1) / w];
}

/** A flare on a canvas: centre and half-size in pixels from the bottom-left corner. */
export interface PlacedFlare {
  flare: Flare;
  centre: [number, number];
  halfSize: number;
}

/** Every flare placed for a sun at `sun` (NDC) on a canvas of this size. */
export function placeFlares(
  sun: readonly [number, number],
  width: number,
  height: number,
  flares: readonly Flare[] = bookFlares,
): PlacedFlare[] {
  return flares.map((flare) => ({
    flare,
    centre: [((flare.along * sun[0] + 1) / 2) * width, ((flare.along * sun[1] + 1) / 2) * height],
    halfSize: (flare.size * width) / 2,
  }));
}

/**
 * True when the sun is near enough to the screen for any of its depth samples to fall on it: the flares
 * are drawn (their shader then finds how much of the sun shows); further out they are skipped.
 */
export function sunNearScreen(sun: readonly [number, number], marginNdc = 0.1): boolean {
  return Math.abs(sun[0]) <= 1 + marginNdc && Math.abs(sun[1]) <= 1 + marginNdc;
}
