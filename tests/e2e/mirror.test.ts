import { mkdirSync, writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { mirrorInsetRect, mirrorTextureSize } from '../../packages/client/src/render/mirror/rear-mirror';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { decodePng } from './helpers/golden';

// Chapter 7's rear mirror (book 7.6, client 7.1) and reflections (7.7.4, client 7.4), one small page driven
// through the settings panel. The chase camera's rear-view inset shows the mirror's picture: the mirrored
// view V′ = V·R against a plain camera looking back through the same window (`mirrorView=rear`, what the
// book's later clients do) is the rear camera's picture flipped left to right, and not the rear camera's
// as it is. The reflections: the sky's cube map changes the cars' paint and windows (the pixels that
// differ from no reflections are the reflecting ones); taking the trees and lamps away changes those pixels
// far more with the cube map drawn round the car, which sees them, than with the sky's, which does not.
const size = { width: 320, height: 180 };
const fixedTime = { t: 5, paused: 1 };
const waits = { timeout: 30_000 };
const browser = useBrowser({ timeoutMs: waits.timeout });
/** NVMC_MIRROR_SHOTS=dir writes the frames as PNGs there, to look at. */
const shots = process.env.NVMC_MIRROR_SHOTS;

type Image = ReturnType<typeof decodePng>;

async function frame(page: Page, name: string, change?: () => Promise<unknown>): Promise<Image> {
  if (change) {
    await change();
    // A frame drawn after every change (setTime draws one at once, or the next one does once a new pass
    // has loaded).
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await page.evaluate((t) => window.nvmc!.setTime(t), fixedTime.t);
    await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
  }
  const png = await canvasPng(page);
  if (shots) {
    mkdirSync(shots, { recursive: true });
    writeFileSync(`${shots}/${name}.png`, png);
  }
  return decodePng(png);
}

const luma = (p: number[]) => 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];

/** The pixels below the inset whose luma differs by more than `threshold` between two frames. */
function differing(a: Image, b: Image, threshold: number): [number, number][] {
  const [, y0, , h] = mirrorInsetRect(size.width, size.height);
  const list: [number, number][] = [];
  for (let y = y0 + h + 4; y < a.height; y++)
    for (let x = 0; x < a.width; x++)
      if (Math.abs(luma(a.pixel(x, y)) - luma(b.pixel(x, y))) > threshold) list.push([x, y]);
  return list;
}

/** How many of the pixels given differ between two frames by more than 2 levels of luma. */
function differenceAt(a: Image, b: Image, pixels: readonly [number, number][]): number {
  return pixels.filter(([x, y]) => Math.abs(luma(a.pixel(x, y)) - luma(b.pixel(x, y))) > 2).length;
}

/**
 * How a change of shading shows in a rectangle [x, y, w, h]: the fraction of its pixels whose luma moves by
 * more than 2 levels, and how far its mean luma moves, relative.
 */
function shadingChange(a: Image, b: Image, [x0, y0, w, h]: [number, number, number, number]) {
  let moved = 0;
  let sumA = 0;
  let sumB = 0;
  for (let y = y0; y < y0 + h; y++)
    for (let x = x0; x < x0 + w; x++) {
      const la = luma(a.pixel(x, y));
      const lb = luma(b.pixel(x, y));
      if (Math.abs(la - lb) > 2) moved++;
      sumA += la;
      sumB += lb;
    }
  return { differing: moved / (w * h), meanShift: (sumA - sumB) / sumB };
}

/** Mean |luma difference| of the inset's inner pixels, the second image flipped left to right or not. */
function insetDifference(a: Image, b: Image, flipped: boolean): number {
  const [x0, y0, w, h] = mirrorInsetRect(size.width, size.height);
  let sum = 0;
  let n = 0;
  // One pixel in from each edge: the glass, not its frame.
  for (let y = y0 + 1; y < y0 + h - 1; y++)
    for (let i = 1; i < w - 1; i++) {
      const j = flipped ? w - 1 - i : i;
      sum += Math.abs(luma(a.pixel(x0 + i, y)) - luma(b.pixel(x0 + j, y)));
      n++;
    }
  return sum / n;
}

describe("chapter 7's rear mirror", () => {
  it("shows the rear camera's picture flipped; the car reflects the sky, or what its cube map sees", async () => {
    const { page } = await browser.open({
      ...size,
      query: {
        chapter: 7,
        logPanel: 0,
        hud: 0,
        camera: 'chase',
        reflections: 'off',
        reflectionFacesPerFrame: 6,
        ...fixedTime,
      },
    });
    const state = await clientState(page);
    expect(state.render.passes).toEqual(expect.arrayContaining(['mirror', 'rearMirror']));
    expect(state.render.views.map((v) => v.name)).toContain('mirror');
    expect(state.render.views.find((v) => v.name === 'mirror')!.objectsDrawn).toBeGreaterThan(0);
    const target = state.render.targets.find((t) => t.name === 'mirror');
    expect(target).toMatchObject({ width: mirrorTextureSize[0], height: mirrorTextureSize[1] });

    await page.locator('.lil-gui.lil-root > .lil-title').click();
    const view = page.locator('.lil-controller', { hasText: 'Mirror view' }).locator('select');
    const reflected = await frame(page, 'reflected');
    const rear = await frame(page, 'rear', () => view.selectOption('rear'));
    const flippedDifference = insetDifference(reflected, rear, true);
    const plainDifference = insetDifference(reflected, rear, false);
    expect(flippedDifference).toBeLessThan(1.5);
    expect(plainDifference).toBeGreaterThan(6 * flippedDifference + 3);

    // Off, the mirror's view and targets are gone (nothing is drawn for it); the sky's reflections on.
    const control = (label: string, element: string) =>
      page.locator('.lil-controller', { hasText: label }).locator(element);
    const mirror = control('Rear mirror', 'input[type=checkbox]');
    const reflections = control('Reflections', 'select');
    const trees = control('Trees and lamps', 'input[type=checkbox]');
    const staticSky = await frame(page, 'static', async () => {
      await mirror.click();
      await reflections.selectOption('static');
    });
    const off = await clientState(page);
    expect(off.render.views.map((v) => v.name)).not.toContain('mirror');
    expect(off.render.targets.map((t) => t.name)).not.toContain('mirror');
    expect(off.render.passes).toContain('environment');
    // The reflecting pixels: the cars' paint and glass, a small part of the frame.
    const reflecting = differing(reflected, staticSky, 4);
    expect(reflecting.length).toBeGreaterThan(150);
    expect(reflecting.length).toBeLessThan(0.25 * size.width * size.height);

    // The cube map round the car sees the trees and lamps; the sky's does not.
    const dynamic = await frame(page, 'dynamic', () => reflections.selectOption('dynamic'));
    const cube = await clientState(page);
    expect(cube.render.targets.find((t) => t.name === 'environment')).toMatchObject({ kind: 'cube' });
    expect(cube.render.views.some((v) => v.name.startsWith('cube'))).toBe(true);
    const dynamicBare = await frame(page, 'dynamic-bare', () => trees.click());
    const staticBare = await frame(page, 'static-bare', () => reflections.selectOption('static'));
    const cubeChange = differenceAt(dynamic, dynamicBare, reflecting);
    const skyChange = differenceAt(staticSky, staticBare, reflecting);

    // Normal mapping (book 7.8): the road's shading changes pixel by pixel, its mean hardly.
    const normalMap = control('Normal map', 'select');
    const objectSpace = await frame(page, 'object', () => normalMap.selectOption('object'));
    const flat = await frame(page, 'flat', () => normalMap.selectOption('off'));
    const roadTop = Math.round(0.55 * size.height);
    const road: [number, number, number, number] = [0, roadTop, size.width, size.height - roadTop];
    const tangentChange = shadingChange(staticBare, flat, road);
    const objectChange = shadingChange(objectSpace, flat, road);
    if (shots)
      writeFileSync(
        `${shots}/figures.json`,
        JSON.stringify({
          flippedDifference,
          plainDifference,
          reflecting: reflecting.length,
          cubeChange,
          skyChange,
          tangentChange,
          objectChange,
        }),
      );
    expect(cubeChange).toBeGreaterThan(4 * skyChange + 20);
    for (const change of [tangentChange, objectChange]) {
      expect(change.differing).toBeGreaterThan(0.05);
      expect(Math.abs(change.meanShift)).toBeLessThan(0.04);
    }

    // An HDR sky (skybox=day, a photographed panorama made into a cube map on the GPU): the sky above the
    // horizon is another picture, and what the paint reflects of it (static reflections less none, per
    // pixel) is another than the procedural sky's.
    const skybox = control('Skybox', 'select');
    const proceduralOff = await frame(page, 'procedural-off', () => reflections.selectOption('off'));
    const dayOff = await frame(page, 'day-off', () => skybox.selectOption('day'));
    const day = await frame(page, 'day', () => reflections.selectOption('static'));
    const [, insetY, , insetH] = mirrorInsetRect(size.width, size.height);
    const skyBand: [number, number, number, number] = [0, insetY + insetH + 4, size.width, 24];
    const skyShift = Math.abs(shadingChange(dayOff, proceduralOff, skyBand).meanShift);
    const reflectionOf = (a: Image, b: Image, [x, y]: [number, number]) =>
      luma(a.pixel(x, y)) - luma(b.pixel(x, y));
    const reflectionChange = reflecting.filter(
      (p) => Math.abs(reflectionOf(day, dayOff, p) - reflectionOf(flat, proceduralOff, p)) > 2,
    ).length;
    if (shots) writeFileSync(`${shots}/hdri.json`, JSON.stringify({ skyShift, reflectionChange }));
    expect((await clientState(page)).render.passes).toContain('sky');
    expect(skyShift).toBeGreaterThan(0.1);
    expect(reflectionChange).toBeGreaterThan(50);
  });
});
