import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { bookClientNames } from '../../packages/client/src/book-clients';
import { clientState, waitFrames } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { decodePng } from './helpers/golden';

// The example clients in the book's NVMCClient shape (packages/client/src/book-clients/), run with
// ?client=<name> on a local session. A 320×300 page: the canvas is 320×180 above the log panel.
const size = { width: 320, height: 300 };
const waits = { timeout: 15_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

/** The canvas's own pixels (toDataURL: the context keeps its drawing buffer). */
async function canvasPixels(page: Page) {
  const url = await page.evaluate(() =>
    (document.getElementById('nvmc-canvas') as HTMLCanvasElement).toDataURL('image/png'),
  );
  return decodePng(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
}

/** How many pixels of the image are within 8/255 of the colour (bytes). */
function countColour(image: ReturnType<typeof decodePng>, rgb: number[]): number {
  let count = 0;
  for (let y = 0; y < image.height; y++)
    for (let x = 0; x < image.width; x++) {
      const p = image.pixel(x, y);
      if (rgb.every((c, i) => Math.abs(p[i] - c) <= 8)) count++;
    }
  return count;
}

const bytes = (rgb: readonly number[]) => rgb.map((c) => Math.round(c * 255));

describe("clients in the book's NVMCClient shape", () => {
  // Every client listed in book-clients/index.ts, a learner's new one included.
  for (const name of bookClientNames)
    it(`${name} starts without an error and draws more than its clear colour, frame after frame`, async () => {
      const { page, errors } = await browser.open({ ...size, query: { client: name } });
      const state = await clientState(page);
      expect(state.render.camera).toBe(`book:${name}`);
      await waitFrames(page, 3);
      const image = await canvasPixels(page);
      const total = image.width * image.height;
      const background = countColour(image, bytes((await clientState(page)).clearColor));
      expect(total - background, 'pixels drawn over the clear colour').toBeGreaterThan(total * 0.002);
      expect(errors).toEqual([]);
      expect(await page.locator('#nvmc-error').count()).toBe(0);
    });

  it('chapter2-triangle draws its triangle over its clear colour', async () => {
    const { page } = await browser.open({ ...size, query: { client: 'chapter2-triangle' } });
    const state = await clientState(page);
    expect(state.render.camera).toBe('book:chapter2-triangle');
    expect(state.frames).toBeGreaterThan(0);
    expect(state.canvas).toEqual({ width: 320, height: 180 });
    const image = await canvasPixels(page);
    const background = countColour(image, bytes(state.clearColor));
    const total = image.width * image.height;
    // The triangle (base 1, height 1 in clip space) covers 1/8 of the canvas; the rest is cleared.
    expect((total - background) / total).toBeGreaterThan(0.1);
    expect((total - background) / total).toBeLessThan(0.15);
    // Its centroid blends the three vertex colours; a corner is the clear colour.
    const centre = image.pixel(Math.floor(image.width / 2), Math.floor(image.height * 0.55));
    expect(centre.slice(0, 3).every((c) => c > 40)).toBe(true);
    expect(image.pixel(0, 0).slice(0, 3)).toEqual(bytes(state.clearColor));
  });

  it('chapter3-top-view draws the curbs and the cars, and W drives the player forward', async () => {
    const { page } = await browser.open({
      ...size,
      query: { client: 'chapter3-top-view', countdown: 0, bots: 1 },
    });
    const start = await clientState(page);
    expect(start.render.camera).toBe('book:chapter3-top-view');
    const image = await canvasPixels(page);
    expect(countColour(image, bytes([0.9, 0.9, 0.9])), 'curb pixels').toBeGreaterThan(200);
    expect(countColour(image, bytes([1, 0.1, 0.1])), "the player's marker").toBeGreaterThan(3);
    expect(countColour(image, bytes([0.2, 0.4, 1])), "the bot's marker").toBeGreaterThan(3);

    // Not pressed: the player's car stays on its grid slot while the bot drives off.
    await waitFrames(page, 20);
    const idle = await clientState(page);
    expect(idle.car.position).toEqual(start.car.position);
    expect(idle.time).toBeGreaterThan(start.time);

    await page.keyboard.down('w');
    await page.waitForFunction(
      ([x, z]) => {
        const p = window.nvmc!.state().car.position;
        return Math.hypot(p[0] - x, p[2] - z) > 3;
      },
      [start.car.position[0], start.car.position[2]],
      waits,
    );
    await page.keyboard.up('w');
    const moved = await clientState(page);
    const step = moved.car.position.map((v, i) => v - start.car.position[i]);
    const along = step.reduce((sum, v, i) => sum + v * start.car.forward[i], 0) / Math.hypot(...step);
    expect(along, 'moved along its heading').toBeGreaterThan(0.9);
  });

  it('chapter4-starter draws the cars on their wheels from behind the player, and W drives it', async () => {
    const { page } = await browser.open({
      ...size,
      query: { client: 'chapter4-starter', countdown: 0, bots: 1 },
    });
    const start = await clientState(page);
    const image = await canvasPixels(page);
    // The player's car fills the middle of the view from 8 m behind it.
    expect(countColour(image, bytes([1, 0.1, 0.1])), "the player's body").toBeGreaterThan(300);
    expect(countColour(image, bytes([0.15, 0.15, 0.15])), 'its wheels').toBeGreaterThan(20);
    expect(countColour(image, bytes([0.95, 0.95, 0.95])), 'the curbs').toBeGreaterThan(20);
    await page.keyboard.down('w');
    await page.waitForFunction(
      ([x, z]) => {
        const p = window.nvmc!.state().car.position;
        return Math.hypot(p[0] - x, p[2] - z) > 3;
      },
      [start.car.position[0], start.car.position[2]],
      waits,
    );
    await page.keyboard.up('w');
    // The camera follows: the car is still in the middle of the picture.
    const after = await canvasPixels(page);
    expect(countColour(after, bytes([1, 0.1, 0.1])), "the player's body, followed").toBeGreaterThan(300);
  });

  it('names the book clients when ?client= is not one of them', async () => {
    const { page } = await browser.open({ ...size, query: { client: 'teapot' }, waitReady: false });
    const failure = await page.evaluate(() =>
      window.nvmc!.ready.then(
        () => 'started',
        (e: Error) => e.message,
      ),
    );
    expect(failure).toContain('?client="teapot"');
    const overlay = page.locator('#nvmc-error');
    await expect.poll(() => overlay.getAttribute('data-kind')).toBe('url');
    expect(await overlay.textContent()).toContain(bookClientNames.join(', '));
  });
});
