import { writeFileSync } from 'node:fs';
import { mat4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { canvasPng, clientState, setClientTime } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { leanPicture } from './helpers/lean-picture';

// Chapter 10's deferred shading against the forward lit pass, and chapter 8's shadow volumes against the
// maps, read back from the scene's targets (linear radiance, normal, velocity) before tone mapping.
// Three small pages of one paused race start, lean (no textures, sky box, flares), the camera flown
// sideways for one step so that the velocities are not zero.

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

async function open(query: Record<string, string | number>): Promise<Page> {
  const { page } = await browser.open({ ...size, query: { ...base, ...query } });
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
  await setClientTime(page, 5);
  await setClientTime(page, 5.05);
  if (process.env.NVMC_DUMP)
    writeFileSync(
      `${process.env.NVMC_DUMP}/deferred_${Object.values(query).join('_')}.png`,
      await canvasPng(page),
    );
  return page;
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
    const night = { timeOfDay: 21 };
    const forward = await open({ ...night, deferred: 0 });
    const deferred = await open({ ...night, deferred: 1 });
    const state = await clientState(deferred);
    expect(state.render.passes).toContain('deferred');
    const gbuffer = state.render.targets.find((t) => t.name === 'gbuffer');
    expect(gbuffer?.formats).toEqual(['rgba8', 'rgba16f', 'rg16f', 'rgba16f', 'rgba32f', 'depth24-stencil8']);
    expect((await clientState(forward)).render.targets.map((t) => t.name)).not.toContain('gbuffer');

    // 1. The radiance: per pixel, the difference relative to the forward value (a floor of 0.02, the
    // darkest road at night, so that black pixels do not divide by nothing).
    const [f, d] = await Promise.all([read(forward, 0), read(deferred, 0)]);
    const relative = f.map((p, i) => Math.abs(luminance(p) - luminance(d[i])) / Math.max(luminance(p), 0.02));
    const mean = relative.reduce((s, v) => s + v, 0) / relative.length;
    const sorted = [...relative].sort((a, b) => a - b);
    const p99 = sorted[Math.floor(sorted.length * 0.99)];
    const report = `mean ${mean.toFixed(4)}, 99th percentile ${p99.toFixed(4)}, max ${sorted.at(-1)!.toFixed(4)}`;
    console.info(`deferred vs forward, relative luminance difference: ${report}`);
    // The lamps light the frame: some pixels well above the night's ambient.
    // The lamps light the frame: the pools under them stand well above the night's ambient.
    expect(f.filter((p) => luminance(p) > 0.05).length, 'lamp-lit pixels').toBeGreaterThan(50);
    expect(mean, report).toBeLessThan(0.01);
    expect(p99, report).toBeLessThan(0.05);

    // 2. The normal and velocity buffers the later steps read are the same.
    const [fn, dn] = await Promise.all([read(forward, 1), read(deferred, 1)]);
    expect(largestDifference(fn, dn, 4, 1e-2).over, 'normals differ').toBeLessThan(grid.length / 200);
    const [fv, dv] = await Promise.all([read(forward, 2), read(deferred, 2)]);
    expect(largestDifference(fv, dv, 2, 1e-3).over, 'velocities differ').toBe(0);

    // 3. By day, shadow volumes add the sun in a second draw (8.5): the normals and velocities must not be
    // counted twice (the same as with the maps at night: neither depends on the light).
    const volumes = await open({ timeOfDay: 13, shadows: 'volumes', deferred: 0 });
    expect((await clientState(volumes)).render.passes).toContain('shadowVolumes');
    const [vn, vv] = await Promise.all([read(volumes, 1), read(volumes, 2)]);
    const normals = largestDifference(fn, vn, 4, 1e-3);
    expect(normals.over, `normals differ by up to ${normals.largest}`).toBe(0);
    expect(
      fv.some((v) => Math.hypot(v[0], v[1]) > 1e-4 && v[0] < 1000),
      'some velocity',
    ).toBe(true);
    const velocities = largestDifference(fv, vv, 2, 1e-4);
    expect(velocities.over, `velocities differ by up to ${velocities.largest}`).toBe(0);
    // Three pages on SwiftShader under load: a bound to catch a hang only.
  }, 300_000);
});
