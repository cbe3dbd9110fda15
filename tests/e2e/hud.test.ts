import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { canvasPng, clientState, waitFrames } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { compareImages, decodePng, exactTolerance, readPng } from './helpers/golden';
import { leanPicture } from './helpers/lean-picture';

// Small viewports: SwiftShader draws on the CPU.

const browser = useBrowser();

async function open(query: Record<string, string | number>, width = 480, height = 320) {
  const opened = await browser.open({ width, height, query });
  return opened.page;
}

/** The text of a HUD row once it shows something matching `pattern`. */
async function hudRow(page: Page, row: string, pattern: RegExp): Promise<string> {
  const value = page.locator(`#nvmc-hud [data-row="${row}"] .hud-value`);
  await expect.poll(async () => (await value.textContent()) ?? '', { timeout: 10_000 }).toMatch(pattern);
  return (await value.textContent()) ?? '';
}

function canvasPixels(page: Page) {
  return page
    .locator('#nvmc-canvas')
    .screenshot({ animations: 'disabled' })
    .then((png) => decodePng(png));
}

/** Resolves after `count` animation frames of the page (counted, not timed). */
function animationFrames(page: Page, count: number): Promise<void> {
  return page.evaluate(
    (n) =>
      new Promise<void>((done) => {
        let left = n;
        const frame = () => (--left <= 0 ? done() : requestAnimationFrame(frame));
        requestAnimationFrame(frame);
      }),
    count,
  );
}

/** Presses I until the inspector shows `target`, a frame drawn after each press. */
async function cycleInspectorTo(page: Page, target: string): Promise<void> {
  for (let presses = 0; presses < 5; presses++) {
    if ((await page.evaluate(() => window.nvmc!.renderStats())).inspector === target) return;
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await page.keyboard.press('i');
    await page.waitForFunction((n) => window.nvmc!.frames() > n, frames);
  }
  throw new Error(`e2e: the inspector never showed ${target}`);
}

describe('the HUD, camera menu, pause and inspector', () => {
  it('shows the draw calls and the camera, and H hides and shows it', async () => {
    const page = await open({ chapter: 'full', ...leanPicture, paused: 1 });
    const draws = await hudRow(page, 'draws', /^[1-9][\d\u2009]* calls · [1-9][\d\u2009]* triangles$/);
    const state = await clientState(page);
    expect(Number(draws.split(' calls')[0].replace(/\u2009/g, ''))).toBe(state.render.drawCalls);
    await hudRow(page, 'camera', new RegExp(`^${state.render.camera}$`));
    const hud = page.locator('#nvmc-hud');
    expect(await hud.isVisible()).toBe(true);
    await page.keyboard.press('h');
    expect(await hud.isVisible()).toBe(false);
    await page.keyboard.press('h');
    expect(await hud.isVisible()).toBe(true);
  });

  it('switches the camera when a camera in the menu is clicked', async () => {
    const page = await open({ chapter: 'full', ...leanPicture, paused: 1 });
    expect((await clientState(page)).render.camera).not.toBe('top');
    await page.locator('#nvmc-hud button[data-camera="top"]').click();
    await expect.poll(async () => (await clientState(page)).render.camera).toBe('top');
    await hudRow(page, 'camera', /^top$/);
    expect(await page.locator('#nvmc-hud button[data-camera="top"]').getAttribute('aria-pressed')).toBe(
      'true',
    );
  });

  it('stops the simulation clock while paused (Esc) and starts it again (Esc)', async () => {
    const page = await open({ chapter: '4' });
    await waitFrames(page, 3);
    // Running, the frame graph's row has the frames' CPU time.
    await hudRow(page, 'frame', /^CPU \d+\.\d\d ms( · GPU \d+\.\d\d ms)? · \d+ fps$/);
    await page.keyboard.press('Escape');
    await hudRow(page, 'paused', /PAUSED/);
    const pausedAt = (await clientState(page)).time;
    expect((await clientState(page)).paused).toBe(true);
    // Twenty animation frames go by (the app's callback runs in each): the clock does not move.
    await animationFrames(page, 20);
    expect((await clientState(page)).time).toBe(pausedAt);
    await page.keyboard.press('Escape');
    await expect.poll(async () => (await clientState(page)).time).toBeGreaterThan(pausedAt);
    expect((await clientState(page)).paused).toBe(false);
  });

  it('shows the depth target picture-in-picture with I', async () => {
    const page = await open({ chapter: 'full', ...leanPicture, paused: 1, t: 1 }, 480, 420);
    await page.evaluate(() => {
      // The HUD overlay would cover pixels of the canvas screenshot: hide it for the comparison.
      document.getElementById('nvmc-hud')!.style.visibility = 'hidden';
      // And the player's race HUD, whose minimap sits where the picture-in-picture is, and the chapter
      // card, which covers the canvas's bottom where the preset has no log panel under it (full).
      document.getElementById('nvmc-race-hud')!.style.visibility = 'hidden';
      const card = document.getElementById('nvmc-chapter-card');
      if (card) card.style.visibility = 'hidden';
    });
    const plain = await canvasPixels(page);
    const framesBefore = await page.evaluate(() => window.nvmc!.frames());
    await page.keyboard.press('i');
    await page.waitForFunction((n) => window.nvmc!.frames() > n, framesBefore);
    expect((await page.evaluate(() => window.nvmc!.renderStats())).inspector).toBe('depth');
    const inspected = await canvasPixels(page);
    // The picture: a third of the canvas's size, 8 px from its bottom-right corner.
    const { width, height } = (await clientState(page)).canvas;
    const [w, h] = [Math.round(width / 3), Math.round(height / 3)];
    const pip = { x0: width - w - 8, y0: height - h - 8, x1: width - 8, y1: height - 8 };
    let differing = 0;
    let outsideDiffering = 0;
    const greys = new Set<number>();
    for (let y = 0; y < plain.height; y++)
      for (let x = 0; x < plain.width; x++) {
        const a = plain.pixel(x, y);
        const b = inspected.pixel(x, y);
        const same = a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
        const inside = x >= pip.x0 && x < pip.x1 && y >= pip.y0 && y < pip.y1;
        if (inside) {
          if (!same) differing++;
          // Depth is drawn in grey: r = g = b.
          expect(b[0]).toBe(b[1]);
          expect(b[1]).toBe(b[2]);
          greys.add(b[0]);
        } else if (!same) outsideDiffering++;
      }
    const pipPixels = (pip.x1 - pip.x0) * (pip.y1 - pip.y0);
    expect(differing).toBeGreaterThan(pipPixels * 0.5);
    expect(outsideDiffering).toBe(0);
    // Near to far: many shades, not one flat fill.
    expect(greys.size).toBeGreaterThan(16);
  });

  it("shows the cockpit's stencil mask in the driver's view (I twice): white where the cockpit is", async () => {
    const page = await open({ chapter: '5', paused: 1, t: 1 }, 480, 420);
    await page.evaluate(() => {
      document.getElementById('nvmc-hud')!.style.visibility = 'hidden';
      // And the player's race HUD, whose minimap sits where the picture-in-picture is, and the chapter
      // card, which covers the canvas's bottom where the preset has no log panel under it (full).
      document.getElementById('nvmc-race-hud')!.style.visibility = 'hidden';
      const card = document.getElementById('nvmc-chapter-card');
      if (card) card.style.visibility = 'hidden';
    });
    expect((await clientState(page)).render.camera).toBe('driver');
    const plain = await canvasPixels(page);
    for (const expected of ['depth', 'stencil']) {
      const frames = await page.evaluate(() => window.nvmc!.frames());
      await page.keyboard.press('i');
      await page.waitForFunction((n) => window.nvmc!.frames() > n, frames);
      expect((await page.evaluate(() => window.nvmc!.renderStats())).inspector).toBe(expected);
    }
    const inspected = await canvasPixels(page);
    const { width, height } = (await clientState(page)).canvas;
    const [w, h] = [Math.round(width / 3), Math.round(height / 3)];
    let white = 0;
    let black = 0;
    let outsideDiffering = 0;
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const b = inspected.pixel(x, y);
        const inside = x >= width - w - 8 && x < width - 8 && y >= height - h - 8 && y < height - 8;
        if (inside) {
          if (b[0] === 255 && b[1] === 255 && b[2] === 255) white++;
          else if (b[0] === 0 && b[1] === 0 && b[2] === 0) black++;
        } else if (plain.pixel(x, y).join() !== b.join()) outsideDiffering++;
      }
    // Only the mask's two values (bar the few filtered texels on its edges), both present; the frame is put back.
    expect(white + black).toBeGreaterThan(w * h * 0.95);
    expect(white).toBeGreaterThan(w * h * 0.05);
    expect(black).toBeGreaterThan(w * h * 0.05);
    expect(outsideDiffering).toBe(0);
  });

  it("shows the frame itself, scaled down, with the inspector's colour mode (I three times)", async () => {
    // Unlit (chapter 5's frame): the bounds below were measured on it; the lit frame's stronger contrasts
    // (sunlit concrete beside dark asphalt) move a nearest-sampled 3× reduction further from the 3×3 mean.
    const page = await open({ chapter: 'full', lighting: 0, paused: 1, t: 1 }, 480, 420);
    await page.evaluate(() => {
      document.getElementById('nvmc-hud')!.style.visibility = 'hidden';
      // And the player's race HUD, whose minimap sits where the picture-in-picture is, and the chapter
      // card, which covers the canvas's bottom where the preset has no log panel under it (full).
      document.getElementById('nvmc-race-hud')!.style.visibility = 'hidden';
      const card = document.getElementById('nvmc-chapter-card');
      if (card) card.style.visibility = 'hidden';
    });
    const plain = await canvasPixels(page);
    await cycleInspectorTo(page, 'color');
    expect((await clientState(page)).settings.inspector).toBe('color');
    const inspected = await canvasPixels(page);
    const { width, height } = (await clientState(page)).canvas;
    const [w, h] = [Math.round(width / 3), Math.round(height / 3)];
    const [x0, y0] = [width - w - 8, height - h - 8];
    // Each picture pixel against the mean of the 3×3 frame pixels it stands for, upright and (what a
    // texture read the wrong way up would show) upside down.
    const blockMean = (bx: number, by: number) => {
      const sum = [0, 0, 0];
      for (let dy = 0; dy < 3; dy++)
        for (let dx = 0; dx < 3; dx++) {
          const p = plain.pixel(Math.min(width - 1, bx * 3 + dx), Math.min(height - 1, by * 3 + dy));
          for (let c = 0; c < 3; c++) sum[c] += p[c] / 9;
        }
      return sum;
    };
    let upright = 0;
    let flipped = 0;
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) {
        const shown = inspected.pixel(x0 + x, y0 + y);
        const a = blockMean(x, y);
        const b = blockMean(x, h - 1 - y);
        for (let c = 0; c < 3; c++) {
          upright += Math.abs(shown[c] - a[c]) / (w * h * 3);
          flipped += Math.abs(shown[c] - b[c]) / (w * h * 3);
        }
      }
    // A few levels off on average (bilinear filtering of a 3× reduction blurs edges), far from the
    // picture upside down; and the frame outside it is the plain frame, pixel for pixel.
    expect(upright).toBeLessThan(6);
    expect(flipped).toBeGreaterThan(upright * 4);
    let outsideDiffering = 0;
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const inside = x >= x0 && x < x0 + w && y >= y0 && y < y0 + h;
        if (!inside && plain.pixel(x, y).join() !== inspected.pixel(x, y).join()) outsideDiffering++;
      }
    expect(outsideDiffering).toBe(0);
  });

  it('saves the canvas as a PNG download with P, named after the race and the time', async () => {
    const page = await open({ chapter: '4', paused: 1, t: 2.5 });
    const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('p')]);
    expect(download.suggestedFilename()).toBe('nvmc-city-t2.50.png');
    const saved = readPng(readFileSync(await download.path()));
    // Exactly the frame on the canvas.
    const shown = readPng(await canvasPng(page));
    expect(compareImages(shown, saved, exactTolerance).failures).toEqual([]);
    await expect
      .poll(() => page.locator('#nvmc-log').textContent())
      .toMatch(/screenshot: nvmc-city-t2\.50\.png \(\d+ KiB\)/);
  });
});
