import { existsSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace } from '@nvmc/core';
import { racesDir } from '@nvmc/server';
import { vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import {
  compareImages,
  expectGolden,
  failedGoldensDir,
  goldenTolerance,
  type ImageDifference,
  type RgbaImage,
  readGolden,
  readPng,
  writePng,
} from './helpers/golden';
import { type GoldenView, goldenViews, topViewCity } from './helpers/golden-views';

// The golden comparison must see what a regression changes: each golden is altered in memory the
// way a broken renderer would alter it, and the comparison must fail it. A missing car or lamp is
// not painted over by hand: the view is drawn again without the bots (or without trees and lamps),
// and each object that makes a difference is taken out of the golden on its own.

const browser = useBrowser({ timeoutMs: 30_000 });
const city = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'), { fileName: 'city' }).race;

function viewNamed(name: string): GoldenView {
  const view = goldenViews.find((v) => v.name === name);
  if (!view) throw new Error(`e2e: no golden view named ${name}`);
  return view;
}

async function render(view: GoldenView, extra: Record<string, string | number> = {}) {
  const { page } = await browser.open({
    width: view.width,
    height: view.height,
    query: { ...view.query, ...extra },
  });
  return { image: readPng(await canvasPng(page)), state: await clientState(page) };
}

function copyImage(image: RgbaImage): RgbaImage {
  return { width: image.width, height: image.height, data: new Uint8Array(image.data) };
}

/** Every pixel's channels mapped through `f` (rounded, clamped to bytes); alpha kept. */
function mapColour(image: RgbaImage, f: (channel: number, value: number) => number): RgbaImage {
  const out = copyImage(image);
  for (let i = 0; i < out.data.length; i += 4)
    for (let c = 0; c < 3; c++)
      out.data[i + c] = Math.max(0, Math.min(255, Math.round(f(c, out.data[i + c]))));
  return out;
}

/** The image moved `dx` pixels right and `dy` down, the uncovered border repeating the edge. */
function shift(image: RgbaImage, dx: number, dy: number): RgbaImage {
  const out = copyImage(image);
  const { width, height } = image;
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const sx = Math.max(0, Math.min(width - 1, x - dx));
      const sy = Math.max(0, Math.min(height - 1, y - dy));
      out.data.set(
        image.data.subarray((sy * width + sx) * 4, (sy * width + sx) * 4 + 4),
        (y * width + x) * 4,
      );
    }
  return out;
}

/** Groups of 8-connected differing pixels of a comparison's mask: one object each, roughly. */
function components(difference: ImageDifference, width: number, height: number): number[][] {
  const seen = new Uint8Array(width * height);
  const groups: number[][] = [];
  for (let start = 0; start < width * height; start++) {
    if (!difference.mask[start] || seen[start]) continue;
    const group: number[] = [];
    const stack = [start];
    seen[start] = 1;
    while (stack.length > 0) {
      const p = stack.pop()!;
      group.push(p);
      const x = p % width;
      const y = (p - x) / width;
      for (let ny = y - 1; ny <= y + 1; ny++)
        for (let nx = x - 1; nx <= x + 1; nx++) {
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const q = ny * width + nx;
          if (difference.mask[q] && !seen[q]) {
            seen[q] = 1;
            stack.push(q);
          }
        }
    }
    groups.push(group);
  }
  return groups;
}

/** The golden with the pixels of one group taken from the other drawing (the object removed). */
function withPixelsOf(golden: RgbaImage, other: RgbaImage, pixels: number[]): RgbaImage {
  const out = copyImage(golden);
  for (const p of pixels) out.data.set(other.data.subarray(p * 4, p * 4 + 4), p * 4);
  return out;
}

/** The pixel a world point lands on, under a column-major view-projection matrix. */
function pixelOf(viewProjection: number[], point: readonly number[], width: number, height: number) {
  const clip = vec4.transformMat4(vec4.create(), [point[0], point[1], point[2], 1], viewProjection);
  return {
    x: Math.floor(((clip[0] / clip[3] + 1) / 2) * width),
    y: Math.floor(((1 - clip[1] / clip[3]) / 2) * height),
    inFront: clip[3] > 0,
  };
}

/**
 * Groups smaller than this may pass: a tree far down the road is a few pixels, below any budget that
 * still holds rasterisation noise. Cars, lamp posts and near trees are larger, but for the bots of the
 * city's small top view: the glTF car, rounded at its ends, covers 8 to 10 pixels there (2 rows of the
 * 400-pixel view), where the window budget holds 8, so only the larger ones can be caught there;
 * chapter 3's top view, where each bot covers some 20, catches every one.
 */
const smallestObjectPixels = 9;

describe('the golden comparison fails a regression it should see', () => {
  for (const view of goldenViews) {
    it(`${view.name}: a 5 % tint, a 5 % exposure change and a 1 px shift all fail`, () => {
      const golden = readGolden(view.name);
      expect(compareImages(golden, golden, goldenTolerance).failures).toEqual([]);
      const altered: Record<string, RgbaImage> = {
        'warmer by 5 %': mapColour(golden, (c, v) => (c === 0 ? v * 1.05 : c === 2 ? v * 0.95 : v)),
        'brighter by 5 %': mapColour(golden, (_, v) => v * 1.05),
        'darker by 5 %': mapColour(golden, (_, v) => v * 0.95),
        'shifted 1 px right': shift(golden, 1, 0),
        'shifted 1 px down': shift(golden, 0, 1),
      };
      for (const [what, image] of Object.entries(altered))
        expect(compareImages(golden, image, goldenTolerance).failures, `${view.name} ${what}`).not.toEqual(
          [],
        );
    });
  }

  it('scattered changes under every window budget fail on the whole-image budget', () => {
    const golden = readGolden('chapter-4');
    // One pixel in 400 inverted: at most one in any 16×16 window, a few hundred in all (a changed
    // dither or a broken shader precision shows as such speckle).
    const speckled = copyImage(golden);
    for (let p = 0; p < golden.width * golden.height; p += 401)
      for (let c = 0; c < 3; c++) speckled.data[p * 4 + c] = 255 - speckled.data[p * 4 + c];
    const difference = compareImages(golden, speckled, goldenTolerance);
    expect(difference.worstWindow.count).toBeLessThanOrEqual(goldenTolerance.maxPerWindow);
    expect(difference.failures.join()).toContain('pixels differ in all');
  });

  it('a failure names what is out of tolerance and the actual and difference images it wrote', () => {
    const golden = readGolden('chapter-2');
    const outputName = 'chapter-2.mutation-test';
    const files = ['actual', 'diff'].map((kind) => join(failedGoldensDir, `${outputName}.${kind}.png`));
    for (const file of files) rmSync(file, { force: true });
    const shifted = writePng(shift(golden, 2, 0));
    expect(() => expectGolden('chapter-2', shifted, goldenTolerance, outputName)).toThrow(
      /differs from tests\/e2e\/goldens\/chapter-2\.png: \d+ pixels differ in the 16×16 window at .*See tests\/e2e\/goldens\/failed\/chapter-2\.mutation-test\.actual\.png and tests\/e2e\/goldens\/failed\/chapter-2\.mutation-test\.diff\.png/,
    );
    expect(files.map(existsSync)).toEqual([true, true]);
    // The pixels compared as bytes: toEqual walks a typed array element by element (a minute here).
    const written = readPng(readFileSync(files[0]));
    const expected = readPng(shifted);
    expect([written.width, written.height]).toEqual([expected.width, expected.height]);
    expect(Buffer.from(written.data).equals(Buffer.from(expected.data))).toBe(true);
    for (const file of files) rmSync(file);
  });

  it("chapter 2: the triangle moved by 2 px fails (it survived the old tolerance's 0.2 %)", () => {
    const golden = readGolden('chapter-2');
    for (const [dx, dy] of [
      [2, 0],
      [0, 2],
      [-2, 0],
      [0, -2],
    ])
      expect(
        compareImages(golden, shift(golden, dx, dy), goldenTolerance).failures,
        `${dx}, ${dy}`,
      ).not.toEqual([]);
  });

  for (const name of ['chapter-3', 'chapter-4', 'chapter-5', 'chapter-full', topViewCity.name]) {
    // That the same view drawn again passes is the golden check of each view (chapters.test.ts, client.test.ts).
    it(`${name}: each car taken out of the golden on its own fails`, async () => {
      const view = viewNamed(name);
      const golden = readGolden(name);
      const { image: noBots } = await render(view, { bots: 0 });
      const difference = compareImages(golden, noBots, goldenTolerance);
      const cars = components(difference, golden.width, golden.height).filter(
        (group) => group.length >= smallestObjectPixels,
      );
      // The bots the view shows (at least one in each), one group of pixels each.
      expect(cars.length, `${name}: groups of pixels the bots make`).toBeGreaterThan(0);
      for (const car of cars) {
        const erased = withPixelsOf(golden, noBots, car);
        const failures = compareImages(golden, erased, goldenTolerance).failures;
        expect(failures, `${name}: a car of ${car.length} pixels erased`).not.toEqual([]);
      }
    });
  }

  it('chapter-4: the lamp post, and each tree, taken out of the chase view on its own fails', async () => {
    const view = viewNamed('chapter-4');
    const golden = readGolden(view.name);
    const { width, height } = golden;
    const { image: bare, state } = await render(view, { treesAndLamps: 0 });
    const difference = compareImages(golden, bare, goldenTolerance);
    // The lamp nearest the camera on the screen (the tallest there): its pole from base to top.
    const lamp = city.lamps
      .map((l) => ({
        base: pixelOf(state.camera.viewProjection, l.position, width, height),
        top: pixelOf(
          state.camera.viewProjection,
          [l.position[0], l.position[1] + l.height, l.position[2]],
          width,
          height,
        ),
      }))
      .filter(({ base, top }) => base.inFront && top.inFront && base.x >= 0 && base.x < width && top.y >= 0)
      .sort((a, b) => b.base.y - b.top.y - (a.base.y - a.top.y))[0];
    expect(lamp, 'a lamp in the chase view').toBeDefined();
    // What the lamp covers (its head is wider than the pole): the differing pixels in a box around it.
    const margin = 3;
    const [x0, x1] = [Math.min(lamp.base.x, lamp.top.x) - margin, Math.max(lamp.base.x, lamp.top.x) + margin];
    const [y0, y1] = [lamp.top.y - margin, lamp.base.y + 1];
    const post: number[] = [];
    for (let y = Math.max(0, y0); y <= Math.min(height - 1, y1); y++)
      for (let x = Math.max(0, x0); x <= Math.min(width - 1, x1); x++)
        if (difference.mask[y * width + x]) post.push(y * width + x);
    expect(post.length, 'pixels of the lamp post').toBeGreaterThanOrEqual(smallestObjectPixels);
    const objects = components(difference, width, height).filter((g) => g.length >= smallestObjectPixels);
    for (const [what, pixels] of [
      ['the lamp post', post],
      ...objects.map((g) => ['trees and lamps', g] as const),
    ] as const) {
      const failures = compareImages(
        golden,
        withPixelsOf(golden, bare, [...pixels]),
        goldenTolerance,
      ).failures;
      expect(failures, `${what}: ${pixels.length} pixels erased`).not.toEqual([]);
    }
  });
});
