/**
 * The pictures of chapter 9's screen-aligned billboards, drawn here on the CPU into premultiplied RGBA
 * texels instead of loaded from files (the book's speedometer.png, needle2.png and numbers.png, client
 * 9.0): the same function gives the same bytes every time, and nothing is fetched. Rows run bottom to top,
 * as GL reads a texture, so "up" in a picture is up on the screen.
 */

/** An RGBA8 picture, premultiplied alpha, rows bottom to top. */
export interface Picture {
  width: number;
  height: number;
  texels: Uint8Array;
}

type Rgb = readonly [number, number, number];

/** Coverage in [0, 1] of a pixel whose centre is `distance` pixels inside (< 0) or outside a shape's edge. */
function coverage(signedDistance: number): number {
  return Math.min(1, Math.max(0, 0.5 - signedDistance));
}

/** Distance from p to the segment ab. */
function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const t = Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/** A picture painted layer by layer: each layer a colour and a coverage per pixel, composited "over". */
function paint(
  width: number,
  height: number,
  layers: [Rgb, number, (x: number, y: number) => number][],
): Picture {
  const texels = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      let r = 0;
      let g = 0;
      let b = 0;
      let a = 0;
      for (const [colour, opacity, shape] of layers) {
        const alpha = opacity * shape(x + 0.5, y + 0.5);
        if (alpha <= 0) continue;
        r = colour[0] * alpha + r * (1 - alpha);
        g = colour[1] * alpha + g * (1 - alpha);
        b = colour[2] * alpha + b * (1 - alpha);
        a = alpha + a * (1 - alpha);
      }
      const i = (y * width + x) * 4;
      texels[i] = Math.round(255 * r);
      texels[i + 1] = Math.round(255 * g);
      texels[i + 2] = Math.round(255 * b);
      texels[i + 3] = Math.round(255 * a);
    }
  return { width, height, texels };
}

/** Side of the dial and needle pictures, texels. */
export const gaugePictureSize = 128;

/**
 * The dial (the book's speedometer.png): a dark translucent disc with a light rim, a tick every 20 km/h
 * over the needle's 280° sweep, longer ones every 40 km/h. `tickAngles` are the ticks' angles in degrees
 * anticlockwise from up (speedometer-gauge.ts), so the scale and the needle agree.
 */
export function dialPicture(tickAngles: readonly number[], majorEvery = 2): Picture {
  const n = gaugePictureSize;
  const c = n / 2;
  const radius = c - 2;
  const ticks = tickAngles.map((angle, i) => {
    const a = (angle * Math.PI) / 180;
    const inner = i % majorEvery === 0 ? 0.7 : 0.8;
    const [dx, dy] = [-Math.sin(a), Math.cos(a)];
    return [c + dx * radius * inner, c + dy * radius * inner, c + dx * radius * 0.93, c + dy * radius * 0.93];
  });
  return paint(n, n, [
    [[0.06, 0.07, 0.09], 0.82, (x, y) => coverage(Math.hypot(x - c, y - c) - radius)],
    [[0.85, 0.87, 0.9], 1, (x, y) => coverage(Math.abs(Math.hypot(x - c, y - c) - radius + 1.5) - 1.5)],
    [
      [0.95, 0.95, 0.95],
      1,
      (x, y) => {
        let best = Number.POSITIVE_INFINITY;
        for (const [ax, ay, bx, by] of ticks) best = Math.min(best, segmentDistance(x, y, ax, ay, bx, by));
        return coverage(best - 1.2);
      },
    ],
  ]);
}

/** Red of the needle (the browser test looks for it). */
export const needleColour: Rgb = [0.95, 0.12, 0.08];

/**
 * The needle (the book's needle2.png), pointing straight up from the picture's centre, where it turns,
 * to 85 % of the radius, tapering, with a grey hub over its root.
 */
export function needlePicture(): Picture {
  const n = gaugePictureSize;
  const c = n / 2;
  const tip = c + 0.85 * (c - 2);
  return paint(n, n, [
    [
      needleColour,
      1,
      (x, y) => {
        const t = Math.min(1, Math.max(0, (y - c) / (tip - c)));
        const halfWidth = 3.2 * (1 - t) + 0.8;
        return coverage(segmentDistance(x, y, c, c - 8, c, tip) - halfWidth);
      },
    ],
    [[0.6, 0.6, 0.62], 1, (x, y) => coverage(Math.hypot(x - c, y - c) - 6)],
  ]);
}

/** A digit cell of the strip, texels. */
export const digitCell = { width: 32, height: 64 } as const;

/** The seven segments a, b, c, d, e, f, g lit for each digit. */
const segmentsOf = [
  'abcdef',
  'bc',
  'abdeg',
  'abcdg',
  'bcfg',
  'acdfg',
  'acdefg',
  'abc',
  'abcdefg',
  'abcdfg',
] as const;

/**
 * The digit strip (the book's numbers.png): 0 to 9 in ten equal cells side by side, each a seven-segment
 * digit, light on transparent, so digit d is u ∈ [0.1 d, 0.1 d + 0.1] of the strip.
 */
export function digitStripPicture(): Picture {
  const { width: w, height: h } = digitCell;
  // Segment end points in a cell, y up: left, right, bottom, middle, top.
  const [l, r, b, m, t] = [8, w - 8, 8, h / 2, h - 8];
  const segments: Record<string, [number, number, number, number]> = {
    a: [l, t, r, t],
    b: [r, t, r, m],
    c: [r, m, r, b],
    d: [l, b, r, b],
    e: [l, m, l, b],
    f: [l, t, l, m],
    g: [l, m, r, m],
  };
  return paint(10 * w, h, [
    [
      [0.98, 0.95, 0.8],
      1,
      (x, y) => {
        const digit = Math.min(9, Math.floor(x / w));
        const cx = x - digit * w;
        let best = Number.POSITIVE_INFINITY;
        for (const s of segmentsOf[digit]) {
          const [ax, ay, bx, by] = segments[s];
          best = Math.min(best, segmentDistance(cx, y, ax, ay, bx, by));
        }
        return coverage(best - 2.6);
      },
    ],
  ]);
}
