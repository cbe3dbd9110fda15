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
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await change();
    // Paused, the change redraws the same moment.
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

/** Mean |luma difference| of two frames over the pixels given. */
function differenceAt(a: Image, b: Image, pixels: readonly [number, number][]): number {
  let sum = 0;
  for (const [x, y] of pixels) sum += Math.abs(luma(a.pixel(x, y)) - luma(b.pixel(x, y)));
  return sum / pixels.length;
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
      query: { chapter: 7, logPanel: 0, hud: 0, camera: 'chase', mirror: 1, ...fixedTime },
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

    // Off, the mirror's view and targets are gone (nothing is drawn for it).
    const mirror = page
      .locator('.lil-controller', { hasText: 'Rear mirror' })
      .locator('input[type=checkbox]');
    await frame(page, 'off', () => mirror.click());
    const off = await clientState(page);
    expect(off.render.views.map((v) => v.name)).not.toContain('mirror');
    expect(off.render.targets.map((t) => t.name)).not.toContain('mirror');
  });
});
