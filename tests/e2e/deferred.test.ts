import { writeFileSync } from 'node:fs';
import { mat4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { canvasPng, clientState, setClientTime } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { leanPicture } from './helpers/lean-picture';

// Chapter 10's deferred shading against the forward lit pass, and chapter 8's shadow volumes against the
// maps, read back from the scene's targets (linear radiance, normal, velocity) before tone mapping.
// One small page of a paused race start, lean (no textures, sky box, flares), the camera flown sideways
// for one step so that the velocities are not zero; the settings panel switches it from one way of
// drawing to the next, and the step is drawn again after each switch.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 320, height: 180 };
const base = {
  chapter: 10,
  ...leanPicture,
  // The sun's (the moon's) cascades, which the light pass samples as the forward pass does.
  shadows: 'pcf',
  t: 5,
  paused: 1,
  bots: 0,
  camera: 'chase',
  logPanel: 0,
  hud: 0,
  depthOfField: 0,
  unsharp: 0,
  particles: 0,
  // The normal and velocity buffers ride along with the radiance (render/post/scene-buffers.ts).
  motionBlur: 1,
};

type Pixel = { x: number; y: number };
type Rgba = [number, number, number, number];

/** Every other pixel of the canvas both ways. */
const grid: Pixel[] = [];
for (let y = 0; y < size.height; y += 2) for (let x = 0; x < size.width; x += 2) grid.push({ x, y });

/** Opens the page at night with the forward pass and flies its camera (`drawStep` draws the step). */
async function open(): Promise<Page> {
  const { page } = await browser.open({ ...size, query: { ...base, timeOfDay: 21, deferred: 0 } });
  // The chase camera's place, then a path from it sliding 2 m to its right each second.
  const view = mat4.invert(mat4.create(), (await clientState(page)).camera.view as mat4)!;
  type V3 = [number, number, number];
  const eye: V3 = [view[12], view[13], view[14]];
  const offset = (p: V3, axis: number, k: number): V3 =>
    [0, 1, 2].map((i) => p[i] + view[axis * 4 + i] * k) as V3;
  const target = offset(eye, 2, -20);
  await page.evaluate(
    (keys) => window.nvmc!.setCameraPath({ keys }),
    [
      { t: 0, eye, target },
      { t: 1, eye: offset(eye, 0, 2), target: offset(target, 0, 2) },
    ],
  );
  await page.locator('.lil-gui.lil-root > .lil-title').click();
  return page;
}

/** A control of the settings panel by its exact label. */
function control(page: Page, label: string, element: string) {
  return page
    .locator('.lil-controller')
    .filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${label}$`) }) })
    .locator(element);
}

/**
 * Waits for the frame plan to hold (or not) `pass`, then draws the camera's step again (5 s, then
 * 5.05 s: the velocities are those of this step, whatever was drawn before).
 */
async function drawStep(page: Page, name: string, pass: string, present: boolean): Promise<void> {
  await page.waitForFunction(
    ({ pass, present }) => window.nvmc!.state().render.passes.includes(pass) === present,
    { pass, present },
  );
  await setClientTime(page, 5);
  await setClientTime(page, 5.05);
  if (process.env.NVMC_DUMP)
    writeFileSync(`${process.env.NVMC_DUMP}/deferred_${name}.png`, await canvasPng(page));
}

function read(page: Page, attachment: number): Promise<Rgba[]> {
  return page.evaluate(({ pixels, attachment }) => window.nvmc!.readScenePixels(pixels, attachment), {
    pixels: grid,
    attachment,
  });
}

const luminance = ([r, g, b]: Rgba) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

/** The largest difference of any channel of two read-backs, and the pixels where it passes `bound`. */
function largestDifference(a: Rgba[], b: Rgba[], channels: number, bound: number) {
  let largest = 0;
  let over = 0;
  a.forEach((p, i) => {
    const d = Math.max(...p.slice(0, channels).map((v, c) => Math.abs(v - b[i][c])));
    largest = Math.max(largest, d);
    if (d > bound) over++;
  });
  return { largest, over };
}

describe('chapter 10: deferred shading; chapter 8: shadow volumes and the screen-space buffers', () => {
  it('deferred gives the forward picture at night under the lamps; volumes leave the normals and velocities as the maps do', async () => {
    const page = await open();
    await drawStep(page, 'forward', 'deferred', false);
    expect((await clientState(page)).render.targets.map((t) => t.name)).not.toContain('gbuffer');
    const f = await read(page, 0);
    const fn = await read(page, 1);
    const fv = await read(page, 2);

    await control(page, 'Deferred shading', 'input[type=checkbox]').check();
    await drawStep(page, 'deferred', 'deferred', true);
    const state = await clientState(page);
    expect(state.settings).toMatchObject({ deferred: true, timeOfDay: 21 });
    expect(state.render.passes).toContain('deferred');
    const gbuffer = state.render.targets.find((t) => t.name === 'gbuffer');
    expect(gbuffer?.formats).toEqual(['rgba8', 'rgba16f', 'rg16f', 'rgba16f', 'rgba32f', 'depth24-stencil8']);
    const d = await read(page, 0);
    const dn = await read(page, 1);
    const dv = await read(page, 2);

    // 1. The radiance: per pixel, the difference relative to the forward value (a floor of 0.02, the
    // darkest road at night, so that black pixels do not divide by nothing).
    const relative = f.map((p, i) => Math.abs(luminance(p) - luminance(d[i])) / Math.max(luminance(p), 0.02));
    const mean = relative.reduce((s, v) => s + v, 0) / relative.length;
    const sorted = [...relative].sort((a, b) => a - b);
    const p99 = sorted[Math.floor(sorted.length * 0.99)];
    const report = `mean ${mean.toFixed(4)}, 99th percentile ${p99.toFixed(4)}, max ${sorted.at(-1)!.toFixed(4)}`;
    console.info(`deferred vs forward, relative luminance difference: ${report}`);
    // The lamps light the frame: the pools under them stand well above the night's ambient.
    expect(f.filter((p) => luminance(p) > 0.05).length, 'lamp-lit pixels').toBeGreaterThan(50);
    expect(mean, report).toBeLessThan(0.01);
    expect(p99, report).toBeLessThan(0.05);

    // 2. The normal and velocity buffers the later steps read are the same.
    expect(largestDifference(fn, dn, 4, 1e-2).over, 'normals differ').toBeLessThan(grid.length / 200);
    expect(largestDifference(fv, dv, 2, 1e-3).over, 'velocities differ').toBe(0);

    // 3. By day, shadow volumes add the sun in a second draw (8.5): the normals and velocities must not be
    // counted twice (the same as with the maps at night: neither depends on the light).
    await control(page, 'Deferred shading', 'input[type=checkbox]').uncheck();
    await control(page, 'Time of day \\(h\\)', 'input').fill('13');
    await control(page, 'Shadows', 'select').selectOption('volumes');
    await drawStep(page, 'volumes', 'shadowVolumes', true);
    const day = await clientState(page);
    expect(day.settings).toMatchObject({ deferred: false, shadows: 'volumes', timeOfDay: 13 });
    expect(day.render.passes).not.toContain('deferred');
    const vn = await read(page, 1);
    const vv = await read(page, 2);
    const normals = largestDifference(fn, vn, 4, 1e-3);
    expect(normals.over, `normals differ by up to ${normals.largest}`).toBe(0);
    expect(
      fv.some((v) => Math.hypot(v[0], v[1]) > 1e-4 && v[0] < 1000),
      'some velocity',
    ).toBe(true);
    const velocities = largestDifference(fv, vv, 2, 1e-4);
    expect(velocities.over, `velocities differ by up to ${velocities.largest}`).toBe(0);
    // A page on SwiftShader under load: a bound to catch a hang only.
  }, 300_000);
});
