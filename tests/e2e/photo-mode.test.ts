import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace } from '@nvmc/core';
import { racesDir } from '@nvmc/server';
import { vec4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { useBrowser } from './helpers/browser-session';

// The photo mode (issue 17, item 9): the frozen frame path-traced in Web Workers over the raster frame.
// Its truth is the raster frame itself: the same camera, cars and sun, so the two pictures' brightness
// must follow each other pixel by pixel (a wrong pose, field of view or placement breaks that).

const browser = useBrowser({ timeoutMs: 120_000 });

/** Pearson's correlation of two equally long series. */
function correlation(a: number[], b: number[]): number {
  const mean = (v: number[]) => v.reduce((s, x) => s + x, 0) / v.length;
  const ma = mean(a);
  const mb = mean(b);
  let ab = 0;
  let aa = 0;
  let bb = 0;
  a.forEach((x, i) => {
    ab += (x - ma) * (b[i] - mb);
    aa += (x - ma) ** 2;
    bb += (b[i] - mb) ** 2;
  });
  return ab / Math.sqrt(aa * bb);
}

/**
 * The race paused at t = 6 s on a 320 × 180 canvas, drawn as the tracer models it: the textures, no sky
 * box (the photo has its own sky gradient), no speedometer or flares over the picture, no log panel.
 */
const frozenRace = {
  chapter: 'full',
  t: 6,
  paused: 1,
  logPanel: 0,
  textures: 1,
  skybox: 'off',
  speedometer: 'off',
  lensFlares: 0,
};

/** A canvas of the page brought down to the photo's size (half the canvas a side), as luminance. */
function lumaOf(page: Page, selector: string): Promise<number[]> {
  return page.evaluate((selector) => {
    const from = document.querySelector(selector) as HTMLCanvasElement;
    const small = document.createElement('canvas');
    small.width = 160;
    small.height = 90;
    const context = small.getContext('2d')!;
    context.drawImage(from, 0, 0, 160, 90);
    const { data } = context.getImageData(0, 0, 160, 90);
    const out: number[] = [];
    for (let i = 0; i < data.length; i += 4)
      out.push(0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2]);
    return out;
  }, selector);
}

/** Waits two animation frames: what changed is drawn. */
function twoFrames(page: Page): Promise<unknown> {
  return page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

describe('the photo mode', () => {
  it('path-traces the frame on screen: its picture follows the raster frame, and closing leaves the race as it was', async () => {
    // The raster frame as the tracer models the scene, with tree meshes rather than their billboards.
    // The sun's shadows stay: the tracer casts them too.
    const { page } = await browser.open({
      width: 320,
      height: 180,
      query: { ...frozenRace, treeImpostors: 'mesh' },
    });
    const raster = await lumaOf(page, '#nvmc-canvas');
    expect(await page.evaluate(() => window.nvmc!.state().ui?.photo)).toBeNull();
    await page.keyboard.press('KeyK');
    await page.waitForFunction(
      () => {
        const photo = window.nvmc!.state().ui?.photo;
        return photo && (photo.samplesPerPixel >= 2 || photo.error !== null);
      },
      undefined,
      { timeout: 120_000 },
    );
    const photo = await page.evaluate(() => window.nvmc!.state().ui!.photo!);
    expect(photo.error).toBeNull();
    expect(photo).toMatchObject({ open: true, width: 160, height: 90 });
    expect(photo.triangles).toBeGreaterThan(10_000);
    // Let the overlay draw the latest pass, then compare.
    await twoFrames(page);
    const traced = await lumaOf(page, '.nvmc-photo-picture');
    const r = correlation(raster, traced);
    expect(r, `correlation of the photo's and the raster frame's luminance: ${r.toFixed(3)}`).toBeGreaterThan(
      0.6,
    );
    // K again closes it; the race was paused before and stays paused, the overlay is gone.
    await page.keyboard.press('KeyK');
    await page.waitForFunction(() => window.nvmc!.state().ui?.photo === null);
    expect(await page.evaluate(() => window.nvmc!.state().paused)).toBe(true);
    expect(await page.locator('.nvmc-photo-picture').count()).toBe(0);
  });

  it('bakes the radiosity of the race in a worker when the setting goes on, and draws it as the ambient light', async () => {
    // Chapter 11's radiosity in the game: coarse patches so the city bakes in a few seconds; the race
    // paused, so the frames before and after the bake differ only by it. The bake starts from the
    // settings panel (as `?radiosity=1` would at load), so the frame without it is certainly drawn first.
    const { page } = await browser.open({
      width: 320,
      height: 180,
      // The photographer's view of the city: the road, the ground and buildings' walls.
      query: { ...frozenRace, radiosityPatchArea: 256, camera: 'photographer' },
    });
    const luma = () => lumaOf(page, '#nvmc-canvas');
    const radiosity = () => page.evaluate(() => window.nvmc!.state().render.radiosity!);
    expect((await radiosity()).status).toBe('off');
    // Chapter 7's textured pass loads its maps first: the frame before is the textured one.
    await page.waitForFunction(() =>
      window.nvmc!.state().render.programs.some((p) => p.startsWith('lit.textured')),
    );
    await twoFrames(page);
    const before = await luma();
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    await page
      .locator('.lil-controller', { hasText: 'Radiosity (baked light)' })
      .locator('input[type=checkbox]')
      .check();
    await page.waitForFunction(() => window.nvmc!.state().render.radiosity?.status === 'ready', undefined, {
      timeout: 60_000,
    });
    // Two frames for the baked meshes to be drawn.
    await twoFrames(page);
    const bake = await radiosity();
    expect(bake.patches).toBeGreaterThan(1000);
    expect(bake.iterations).toBeGreaterThan(0);
    const after = await luma();
    const mean = (v: number[]) => v.reduce((s, x) => s + x, 0) / v.length;
    const changed = mean(after.map((x, i) => Math.abs(x - before[i])));
    // The bake replaces the ambient term: the picture changes where the sun does not reach (a bake
    // not drawn leaves it as it was), and stays lit (colours read as black would darken it).
    expect(changed, `mean change of the luminance: ${changed.toFixed(2)}`).toBeGreaterThan(1);
    expect(mean(after)).toBeGreaterThan(0.6 * mean(before));
    // With the textures the buildings are drawn as their façades and roofs, and those take the bake too
    // (baked with the textures' mean albedos). The façades' pixels: points on the city's walls projected
    // by the frame's camera (a tree in front of one does not change; nor did the façades when they kept
    // the hemisphere ambient: 0.0).
    const city = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'), { fileName: 'city' }).race;
    const viewProjection = (await page.evaluate(() => window.nvmc!.state().camera.viewProjection)) as never;
    const facadePixels: number[] = [];
    for (const { outline } of city.buildings)
      outline.forEach((a, k) => {
        const b = outline[(k + 1) % outline.length];
        for (const t of [0.2, 0.4, 0.6, 0.8])
          for (const up of [0.2, 0.5, 0.8]) {
            const h = (a.h + (b.h - a.h) * t) * up;
            const p = vec4.fromValues(
              a.x + (b.x - a.x) * t,
              a.y + (b.y - a.y) * t + h,
              a.z + (b.z - a.z) * t,
              1,
            );
            const [cx, cy, cz, cw] = vec4.transformMat4(vec4.create(), p, viewProjection);
            if (cw <= 0 || Math.abs(cx / cw) > 0.98 || Math.abs(cy / cw) > 0.98 || Math.abs(cz / cw) > 1)
              continue;
            facadePixels.push(Math.floor((cx / cw + 1) * 80) + 160 * Math.floor((1 - cy / cw) * 45));
          }
      });
    expect(facadePixels.length, 'façade points in view').toBeGreaterThan(20);
    const facadeChange = mean(facadePixels.map((i) => Math.abs(after[i] - before[i])));
    expect(facadeChange, `mean change of the façades' luminance: ${facadeChange.toFixed(2)}`).toBeGreaterThan(
      1,
    );
    console.log();
  });
});
