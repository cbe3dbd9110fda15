/**
 * The views the golden images are taken of, each a fixed frame of a paused race (`?t=…&paused=1`
 * steps the simulation at fixed ticks, so the frame is the same on every run). Every view shows
 * something no other one does: the triangle of chapter 2, the top view of chapter 3 (no shading, no
 * car hierarchy), the chase camera of chapter 4, the cockpit of chapter 5, chapter 6's lighting by day
 * and at 21 h (lamps, headlights, the tunnel's lights), chapter 8 at 21 h (the headlights' and the
 * lamps' shadow maps, small), chapter 9's impostors and speedometer and chapter 10's depth of field on the
 * photographer's view (both small), the full preset from the
 * front camera (the player's car from ahead, a bot beside it) with the colour inspector's
 * picture-in-picture, and the top camera of chapter 4 early in the race, at another size.
 */
export interface GoldenView {
  /** The golden is `tests/e2e/goldens/<name>.png`. */
  name: string;
  /** The page's size; where the preset shows the log panel, it takes the 120 pixels below the canvas. */
  width: number;
  height: number;
  query: Record<string, string | number>;
  /** The canvas's size, where it is not 640×360. */
  canvas?: { width: number; height: number };
}

/** At t = 5 s the countdown (3 s) is over and the bots are on their way, so wheels spin and steer. */
const chapterFrame = { t: 5, paused: 1 };

export const chapterViews: readonly GoldenView[] = [
  { name: 'chapter-2', width: 640, height: 480, query: { chapter: '2', ...chapterFrame } },
  { name: 'chapter-3', width: 640, height: 480, query: { chapter: '3', ...chapterFrame } },
  { name: 'chapter-4', width: 640, height: 480, query: { chapter: '4', ...chapterFrame } },
  { name: 'chapter-5', width: 640, height: 480, query: { chapter: '5', ...chapterFrame } },
  { name: 'chapter-6-day', width: 640, height: 480, query: { chapter: '6', ...chapterFrame } },
  {
    name: 'chapter-6-night',
    width: 640,
    height: 480,
    query: { chapter: '6', timeOfDay: 21, ...chapterFrame },
  },
  // Chapter 7: the textured race from the chase camera (asphalt, kerbs, grass, façades, roofs).
  // With the preset's image-based light: `window.nvmc.ready` waits for its first complete pre-filter.
  { name: 'chapter-7', width: 640, height: 480, query: { chapter: '7', ...chapterFrame } },
  // Chapter 8 at night: the headlights' and the nearest lamps' shadow maps (small: the suite's time).
  {
    name: 'chapter-8-night',
    width: 320,
    height: 300,
    canvas: { width: 320, height: 180 },
    query: { chapter: '8', timeOfDay: 21, ...chapterFrame },
  },
  // Chapter 9 from the chase camera: the speedometer over the frame, billboard trees, far cars as their
  // billboard clouds, the façades in relief (small: the suite's time).
  {
    name: 'chapter-9',
    width: 320,
    height: 300,
    canvas: { width: 320, height: 180 },
    query: { chapter: '9', ...chapterFrame },
  },
  // Chapter 10: the photographer by the start with depth of field on the player's car, unsharp masking.
  {
    name: 'chapter-10',
    width: 320,
    height: 300,
    canvas: { width: 320, height: 180 },
    query: { chapter: '10', ...chapterFrame },
  },
  {
    // The full preset opens without the log panel: the whole page is the 640×360 canvas.
    name: 'chapter-full',
    width: 640,
    height: 360,
    query: { chapter: 'full', camera: 'front', inspector: 'color', ...chapterFrame },
  },
  {
    // The material lab (chapter 6): the samples and the car, Phong on the left, Cook–Torrance on the right.
    name: 'lab-split',
    width: 640,
    height: 480,
    query: { chapter: '6', scene: 'lab', labSplit: 'phong,cook-torrance', paused: 1 },
  },
];

/** Book client 4.0: the race from above at t = 1.5 s (tests/e2e/client.test.ts). */
export const topViewCity: GoldenView = {
  name: 'top-view-city',
  width: 400,
  height: 345,
  query: { chapter: 4, camera: 'top', race: 'city', seed: 1, t: 1.5, paused: 1 },
};

export const goldenViews: readonly GoldenView[] = [...chapterViews, topViewCity];
