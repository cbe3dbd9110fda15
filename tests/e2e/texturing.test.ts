import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { decodePng } from './helpers/golden';

// Chapter 7's filtering and interpolation on the textured road, one small page driven through the settings
// panel: the chase camera sees the asphalt's markings and aggregate at a grazing angle in the upper part of
// the road. Nearest sampling aliases there (texels skipped), mipmaps average them away (book 7.3.2
// Minification with Mipmapping), which a high-frequency energy measures; affine interpolation (book 7.4) bends the road's
// texture under perspective but changes nothing under the orthographic top view.
const size = { width: 320, height: 180 };
const fixedTime = { t: 5, paused: 1 };
const waits = { timeout: 30_000 };
const browser = useBrowser({ timeoutMs: waits.timeout });

type Image = ReturnType<typeof decodePng>;

async function frame(page: Page, change?: () => Promise<unknown>): Promise<Image> {
  if (change) {
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await change();
    await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
    await page.evaluate((t) => window.nvmc!.setTime(t), fixedTime.t);
  }
  return decodePng(await canvasPng(page));
}

const luma = (p: number[]) => 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];

/** Mean squared difference of horizontally and vertically neighbouring pixels' luma over the rows given. */
function highFrequencyEnergy(image: Image, rows: [number, number]): number {
  let sum = 0;
  let n = 0;
  for (let y = rows[0]; y < rows[1]; y++)
    for (let x = 1; x < image.width - 1; x++) {
      const c = luma(image.pixel(x, y));
      sum += (c - luma(image.pixel(x + 1, y))) ** 2 + (c - luma(image.pixel(x, y + 1))) ** 2;
      n++;
    }
  return sum / n;
}

function meanDifference(a: Image, b: Image, rows: [number, number]): number {
  let sum = 0;
  let n = 0;
  for (let y = rows[0]; y < rows[1]; y++)
    for (let x = 0; x < a.width; x++) {
      sum += Math.abs(luma(a.pixel(x, y)) - luma(b.pixel(x, y)));
      n++;
    }
  return sum / n;
}

describe("chapter 7's texture filtering and interpolation", () => {
  it('mipmaps leave less high-frequency energy than nearest on a grazing road; affine differs under perspective only', async () => {
    const { page } = await browser.open({
      ...size,
      // The rear mirror's inset would sit over the grazing road the energies are measured on.
      query: { chapter: 7, logPanel: 0, hud: 0, filtering: 'nearest', mirror: 0, ...fixedTime },
    });
    expect((await clientState(page)).render.passes).toContain('sky');
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    const select = page.locator('.lil-controller', { hasText: 'Filtering' }).locator('select');
    const perspective = page
      .locator('.lil-controller', { hasText: 'Perspective' })
      .locator('input[type=checkbox]');
    // The far road, between the horizon and the cars (the trees and kerbs are in both frames alike).
    const road: [number, number] = [Math.round(size.height * 0.3), Math.round(size.height * 0.5)];

    const nearest = await frame(page);
    const mipmap = await frame(page, () => select.selectOption('mipmap'));
    const anisotropic = await frame(page, () => select.selectOption('anisotropic'));
    const energy = {
      nearest: highFrequencyEnergy(nearest, road),
      mipmap: highFrequencyEnergy(mipmap, road),
      anisotropic: highFrequencyEnergy(anisotropic, road),
    };
    expect(energy.mipmap).toBeLessThan(0.8 * energy.nearest);
    expect(energy.anisotropic).toBeLessThan(energy.nearest);

    const affine = await frame(page, () => perspective.click());
    expect((await clientState(page)).settings.perspectiveCorrect).toBe(false);
    expect(meanDifference(anisotropic, affine, road)).toBeGreaterThan(1);

    // From the orthographic top camera every w is 1: affine and perspective-correct are the same image.
    const camera = page.locator('.lil-controller', { hasText: 'Camera' }).locator('select').first();
    const topAffine = await frame(page, () => camera.selectOption('top'));
    const topCorrect = await frame(page, () => perspective.click());
    const all: [number, number] = [0, size.height];
    expect(meanDifference(topAffine, topCorrect, all)).toBeLessThan(0.05);
  });
});
