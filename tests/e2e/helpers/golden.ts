import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';

export const goldensDir = fileURLToPath(new URL('../goldens/', import.meta.url));
/** Where a failed comparison leaves the actual image and the difference (git-ignored). */
export const failedGoldensDir = join(goldensDir, 'failed');
const repoRoot = fileURLToPath(new URL('../../../', import.meta.url));

/** `UPDATE_GOLDENS=1` (what `npm run goldens` sets) rewrites goldens instead of comparing with them. */
export const updatingGoldens = process.env.UPDATE_GOLDENS === '1';

/** An RGBA image: `data` holds width × height × 4 bytes, row by row from the top. */
export interface RgbaImage {
  width: number;
  height: number;
  data: Uint8Array;
}

/**
 * How far an image may stray from its golden. A pixel *differs* when its colour distance exceeds
 * `threshold`; the image fails when any `window`×`window` square holds more than `maxPerWindow`
 * differing pixels (one missing car or lamp post is a dense patch), when more than `maxPixels` differ
 * in all (a shifted camera touches every edge), or when the mean of a colour channel moves by more
 * than `maxMeanShift` levels (a tint or an exposure change moves every pixel a little, under the
 * threshold).
 */
export interface GoldenTolerance {
  /**
   * Colour distance in [0, 1] above which a pixel differs: the YIQ difference of Kotsarenko and
   * Ramos (the measure pixelmatch uses), as a fraction of the largest one. 0.025 is about 6.6 grey
   * levels (of 255), or 4 levels of pure red.
   */
  threshold: number;
  /** Side of the square windows the local budget counts in, pixels. */
  window: number;
  maxPerWindow: number;
  maxPixels: number;
  /** Largest change of the mean of R, G or B over the image, levels of 255. */
  maxMeanShift: number;
}

/**
 * The goldens' tolerance. SwiftShader draws the same bytes for the same frame on every run (each
 * golden test draws its view twice and the two must be identical), so this leaves room only for the
 * few pixels a compiler or Chromium update may round differently — not for a missing object: the
 * cars of chapter 3's top view cover some 20 pixels (those of the small city top view 8 to 10), the chase view's lamp post a few hundred.
 */
export const goldenTolerance: GoldenTolerance = {
  threshold: 0.025,
  window: 16,
  maxPerWindow: 8,
  maxPixels: 40,
  maxMeanShift: 0.5,
};

/** Nothing may change: every byte of every pixel the same (a context restored, a refactored renderer). */
export const exactTolerance: GoldenTolerance = {
  threshold: 0,
  window: 1,
  maxPerWindow: 0,
  maxPixels: 0,
  maxMeanShift: 0,
};

export interface ImageDifference {
  /** Pixels beyond the threshold. */
  differingPixels: number;
  /** The window with the most differing pixels: its top-left corner and its count. */
  worstWindow: { x: number; y: number; count: number };
  /** Mean of R, G and B of the actual image minus that of the expected one, levels. */
  meanShift: [number, number, number];
  /** What is out of tolerance, in words; empty when the images match. */
  failures: string[];
  /** Which pixels differ (1) and which do not (0), row by row. */
  mask: Uint8Array;
}

/** Largest YIQ difference (black against white), the scale `threshold` is a fraction of. */
const maxYiqDelta = 35215;

/**
 * The squared YIQ distance between two RGB colours, weighted as Kotsarenko and Ramos weigh the
 * luma and the two chroma axes (perceived difference: luma counts most).
 */
function yiqDelta(r1: number, g1: number, b1: number, r2: number, g2: number, b2: number): number {
  const dr = r1 - r2;
  const dg = g1 - g2;
  const db = b1 - b2;
  const y = dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
  const i = dr * 0.59597799 - dg * 0.2741761 - db * 0.32180189;
  const q = dr * 0.21147017 - dg * 0.52261711 + db * 0.31114694;
  return 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
}

/** Compares two images of one size under a tolerance. */
export function compareImages(
  expected: RgbaImage,
  actual: RgbaImage,
  tolerance: GoldenTolerance,
): ImageDifference {
  const { width, height } = expected;
  if (actual.width !== width || actual.height !== height)
    throw new Error(
      `e2e: images of different sizes: ${width}×${height} and ${actual.width}×${actual.height}`,
    );
  const limit = maxYiqDelta * tolerance.threshold * tolerance.threshold;
  const alphaLimit = 255 * tolerance.threshold;
  const mask = new Uint8Array(width * height);
  const sums = [0, 0, 0];
  let differingPixels = 0;
  for (let p = 0; p < width * height; p++) {
    const i = p * 4;
    const e = expected.data;
    const a = actual.data;
    for (let c = 0; c < 3; c++) sums[c] += a[i + c] - e[i + c];
    const delta = yiqDelta(e[i], e[i + 1], e[i + 2], a[i], a[i + 1], a[i + 2]);
    if (delta > limit || Math.abs(e[i + 3] - a[i + 3]) > alphaLimit) {
      mask[p] = 1;
      differingPixels++;
    }
  }
  const worstWindow = densestWindow(mask, width, height, tolerance.window);
  const meanShift = sums.map((s) => s / (width * height)) as [number, number, number];
  const failures: string[] = [];
  if (worstWindow.count > tolerance.maxPerWindow)
    failures.push(
      `${worstWindow.count} pixels differ in the ${tolerance.window}×${tolerance.window} window at ` +
        `(${worstWindow.x}, ${worstWindow.y}) (at most ${tolerance.maxPerWindow})`,
    );
  if (differingPixels > tolerance.maxPixels)
    failures.push(`${differingPixels} pixels differ in all (at most ${tolerance.maxPixels})`);
  const worstShift = Math.max(...meanShift.map(Math.abs));
  if (worstShift > tolerance.maxMeanShift)
    failures.push(
      `the mean colour moved by (${meanShift.map((s) => s.toFixed(2)).join(', ')}) levels ` +
        `(at most ${tolerance.maxMeanShift} per channel)`,
    );
  return { differingPixels, worstWindow, meanShift, failures, mask };
}

/**
 * The `size`×`size` window (every position inside the image) holding the most set pixels of the
 * mask, from a summed-area table: one pass to build it, four reads a window.
 */
function densestWindow(
  mask: Uint8Array,
  width: number,
  height: number,
  size: number,
): { x: number; y: number; count: number } {
  const w = Math.min(size, width);
  const h = Math.min(size, height);
  const stride = width + 1;
  const table = new Uint32Array(stride * (height + 1));
  for (let y = 0; y < height; y++) {
    let row = 0;
    for (let x = 0; x < width; x++) {
      row += mask[y * width + x];
      table[(y + 1) * stride + x + 1] = table[y * stride + x + 1] + row;
    }
  }
  let best = { x: 0, y: 0, count: 0 };
  for (let y = 0; y + h <= height; y++)
    for (let x = 0; x + w <= width; x++) {
      const count =
        table[(y + h) * stride + x + w] -
        table[y * stride + x + w] -
        table[(y + h) * stride + x] +
        table[y * stride + x];
      if (count > best.count) best = { x, y, count };
    }
  return best;
}

/** The expected image faded to grey, differing pixels red, the worst window outlined in magenta. */
function differenceImage(expected: RgbaImage, difference: ImageDifference, window: number): PNG {
  const { width, height } = expected;
  const png = new PNG({ width, height });
  for (let p = 0; p < width * height; p++) {
    const i = p * 4;
    const grey = 0.299 * expected.data[i] + 0.587 * expected.data[i + 1] + 0.114 * expected.data[i + 2];
    const faded = Math.round(255 - (255 - grey) * 0.25);
    const out = difference.mask[p] ? [255, 0, 0] : [faded, faded, faded];
    png.data.set([...out, 255], i);
  }
  const { x: wx, y: wy } = difference.worstWindow;
  for (let k = 0; k < window; k++)
    for (const [x, y] of [
      [wx + k, wy - 1],
      [wx + k, wy + window],
      [wx - 1, wy + k],
      [wx + window, wy + k],
    ])
      if (x >= 0 && y >= 0 && x < width && y < height) png.data.set([255, 0, 255, 255], (y * width + x) * 4);
  return png;
}

/** An image as PNG bytes. */
export function writePng(image: RgbaImage): Buffer {
  const png = new PNG({ width: image.width, height: image.height });
  png.data.set(image.data);
  return PNG.sync.write(png);
}

/** The RGBA pixels of a PNG. */
export function readPng(png: Buffer): RgbaImage {
  const image = PNG.sync.read(png);
  return { width: image.width, height: image.height, data: new Uint8Array(image.data) };
}

function goldenPath(name: string): string {
  return join(goldensDir, `${name}.png`);
}

/** A golden's pixels; a missing golden is an error naming the command that makes it. */
export function readGolden(name: string): RgbaImage {
  const path = goldenPath(name);
  if (!existsSync(path))
    throw new Error(
      `e2e: golden ${relative(repoRoot, path)} is missing: run \`npm run goldens\`, look at the image, commit it`,
    );
  return readPng(readFileSync(path));
}

/**
 * Checks a PNG screenshot against `tests/e2e/goldens/<name>.png` and throws, naming what is out of
 * tolerance, when it does not match; the actual image and a difference image are then written to
 * `tests/e2e/goldens/failed/` and named in the message. A missing golden is an error (a forgotten
 * golden never passes silently) unless UPDATE_GOLDENS=1, which writes it — to be looked at by whoever
 * regenerates it before committing.
 */
export function expectGolden(
  name: string,
  actualPng: Buffer,
  tolerance: GoldenTolerance = goldenTolerance,
  /** Names the files a failure writes (`<outputName>.actual.png`, `.diff.png`). */
  outputName = name,
): void {
  const path = goldenPath(name);
  if (updatingGoldens) {
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, actualPng);
    return;
  }
  const golden = readGolden(name);
  const actual = readPng(actualPng);
  const shown = relative(repoRoot, path);
  if (golden.width !== actual.width || golden.height !== actual.height)
    throw new Error(
      `e2e: ${shown} is ${golden.width}×${golden.height} but the screenshot is ${actual.width}×${actual.height}`,
    );
  const difference = compareImages(golden, actual, tolerance);
  if (difference.failures.length === 0) return;
  mkdirSync(failedGoldensDir, { recursive: true });
  const actualPath = join(failedGoldensDir, `${outputName}.actual.png`);
  const diffPath = join(failedGoldensDir, `${outputName}.diff.png`);
  writeFileSync(actualPath, actualPng);
  writeFileSync(diffPath, PNG.sync.write(differenceImage(golden, difference, tolerance.window)));
  throw new Error(
    `e2e: the image differs from ${shown}: ${difference.failures.join('; ')}. ` +
      `See ${relative(repoRoot, actualPath)} and ${relative(repoRoot, diffPath)}`,
  );
}

/** An RGBA image decoded from a PNG, with a pixel reader. */
export function decodePng(png: Buffer): {
  width: number;
  height: number;
  pixel(x: number, y: number): number[];
} {
  const image = PNG.sync.read(png);
  return {
    width: image.width,
    height: image.height,
    pixel: (x, y) => {
      const i = (y * image.width + x) * 4;
      return [image.data[i], image.data[i + 1], image.data[i + 2], image.data[i + 3]];
    },
  };
}
