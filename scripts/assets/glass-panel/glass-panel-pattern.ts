import type { RgbaImage } from '@nvmc/scene';

// The glass panel's picture (exercise 8.6.2 #2: "an RGBA image where the value for the α channel is either
// 0 or 1", the book's smiley.png): a smiling face, drawn here from circles, so it is ours (CC0 by
// construction: no image was copied). Alpha 1 is the printed face, alpha 0 clear glass — the face's eyes
// and mouth are holes, so an alpha-tested shadow shows them as light inside the face's shadow.

/** Texels per side of the picture file. */
export const glassPanelPatternSize = 128;

/** The face's radius and its features, in the picture's unit square (u right, v up, centre 0.5, 0.5). */
const face = { radius: 0.44 };
const eyes = { radius: 0.085, v: 0.64, u: [0.34, 0.66] };
// The mouth: a band between two circles round (0.5, 0.5), below the middle, 100° of arc.
const mouth = { inner: 0.2, outer: 0.3, halfAngle: (50 * Math.PI) / 180 };

/** True where the picture is printed (alpha 1): inside the face, outside its eyes and mouth. */
export function glassPanelCovers(u: number, v: number): boolean {
  const du = u - 0.5;
  const dv = v - 0.5;
  const r = Math.hypot(du, dv);
  if (r > face.radius) return false;
  for (const eu of eyes.u) if (Math.hypot(u - eu, v - eyes.v) < eyes.radius) return false;
  // Angle from straight down.
  const fromDown = Math.atan2(du, -dv);
  if (r > mouth.inner && r < mouth.outer && Math.abs(fromDown) < mouth.halfAngle) return false;
  return true;
}

/** The picture: yellow where printed, alpha 255; transparent black elsewhere. Row 0 is v = 0 (the bottom). */
export function glassPanelPattern(size = glassPanelPatternSize): RgbaImage {
  const data = new Uint8Array(size * size * 4);
  for (let row = 0; row < size; row++)
    for (let column = 0; column < size; column++) {
      if (!glassPanelCovers((column + 0.5) / size, (row + 0.5) / size)) continue;
      data.set([245, 200, 40, 255], (row * size + column) * 4);
    }
  return { width: size, height: size, data };
}
