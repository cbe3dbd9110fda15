import { writeFileSync } from 'node:fs';
import { mat4, vec4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { canvasPng, clientState, setClientTime } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';

// Chapter 8's shadow volumes (8.5), read back from the lit scene's half-float target. Three pages: shadows
// off (the reference), volumes counted z-pass and z-fail; each drawn from the chase camera (outside every
// volume), then from a scripted camera inside the player's car's volume. One race start, no bots, paused.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 320, height: 180 };
// 16 h: the sun in the south-west, the car's shadow falls to its right, where the chase camera sees it.
const base = { chapter: 8, t: 5, paused: 1, bots: 0, timeOfDay: 16, logPanel: 0, hud: 0 };

type V3 = [number, number, number];
type Pixel = { x: number; y: number };

function pixelOf(state: ClientState, p: readonly number[]): Pixel {
  const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], state.camera.viewProjection);
  return {
    x: Math.floor(((clip[0] / clip[3] + 1) / 2) * state.canvas.width),
    y: Math.floor(((1 - clip[1] / clip[3]) / 2) * state.canvas.height),
  };
}

/** How far from the eye the ray through a pixel meets the ground (y = 0); Infinity when it does not. */
function groundDistance(state: ClientState, { x, y }: Pixel): number {
  const inverse = mat4.invert(mat4.create(), state.camera.viewProjection as mat4) ?? mat4.create();
  const ndc = [((x + 0.5) / state.canvas.width) * 2 - 1, 1 - ((y + 0.5) / state.canvas.height) * 2];
  const [a, b] = [-1, 1].map((z) => {
    const p = vec4.transformMat4(vec4.create(), [ndc[0], ndc[1], z, 1], inverse);
    return [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
  });
  if (!(a[1] > 0 && b[1] < 0)) return Number.POSITIVE_INFINITY;
  const t = a[1] / (a[1] - b[1]);
  return Math.hypot(...[0, 1, 2].map((k) => (b[k] - a[k]) * t));
}

/** Luminance of the scene target (linear, before tone mapping) at each pixel. */
function luminances(page: Page, pixels: readonly Pixel[]): Promise<number[]> {
  return page.evaluate(
    (list) => window.nvmc!.readScenePixels(list).map(([r, g, b]) => 0.2126 * r + 0.7152 * g + 0.0722 * b),
    pixels as Pixel[],
  );
}

/** Every 8th pixel of the canvas both ways (880, read back at once). */
const grid: Pixel[] = [];
for (let y = 4; y < size.height; y += 8) for (let x = 4; x < size.width; x += 8) grid.push({ x, y });

async function open(query: Record<string, string | number>) {
  const { page } = await browser.open({ ...size, query: { ...base, ...query } });
  return { page, state: await clientState(page) };
}

/** Flies the camera to a fixed view inside the scene and draws it. */
async function look(page: Page, eye: V3, target: V3): Promise<ClientState> {
  await page.evaluate(({ eye, target }) => window.nvmc!.setCameraPath({ keys: [{ t: 0, eye, target }] }), {
    eye,
    target,
  });
  return setClientTime(page, 5);
}

// One test: the pages are closed after each (helpers/browser-session.ts), and the three are opened once.
describe('chapter 8: shadow volumes (8.5)', () => {
  it("darken the ground on the car's far side from the sun; z-pass equals z-fail outside the volumes and breaks inside one", async () => {
    const off = await open({ shadows: 'off' });
    const zpass = await open({ shadows: 'volumes', shadowVolumeMethod: 'zpass' });
    const zfail = await open({ shadows: 'volumes', shadowVolumeMethod: 'zfail' });

    // 1. The car's volume darkens the ground on its far side from the sun, and not on the sun's side.
    const state = zfail.state;
    expect(state.render.views.map((v) => v.name)).toContain('shadowCasters');
    expect(state.render.passes).toContain('shadowVolumes');
    const sun = state.render.lights.directional[0].direction;
    const [cx, , cz] = state.car.position;
    const horizontal = Math.hypot(sun[0], sun[2]);
    const away = [-sun[0] / horizontal, -sun[2] / horizontal];
    // Ground points 2–3.5 m from the car's centre, straight away from the sun and straight towards it.
    const ground = (side: number) =>
      [2, 2.5, 3, 3.5].map((d) => pixelOf(state, [cx + side * away[0] * d, 0, cz + side * away[1] * d]));
    const far = ground(1);
    const near = ground(-1);
    const lit = await luminances(off.page, [...far, ...near]);
    const shaded = await luminances(zfail.page, [...far, ...near]);
    const ratios = shaded.map((v, i) => v / lit[i]);
    const farRatios = ratios.slice(0, far.length);
    const nearRatios = ratios.slice(far.length);
    expect(Math.max(...farRatios.slice(0, 2)), `far side ${farRatios.map((r) => r.toFixed(2))}`).toBeLessThan(
      0.8,
    );
    for (const r of nearRatios)
      expect(r, `sun side ${nearRatios.map((x) => x.toFixed(2))}`).toBeGreaterThan(0.99);

    // 2. z-pass and z-fail give the same image when the camera is outside every volume.
    const [passed, failed, litGrid] = await Promise.all(
      [zpass, zfail, off].map(({ page }) => luminances(page, grid)),
    );
    const different = passed.filter((v, i) => Math.abs(v - failed[i]) > 1e-3 * Math.max(1, failed[i])).length;
    expect(different, 'pixels where z-pass and z-fail differ').toBe(0);
    // …and the volumes shade something in that frame.
    const shadowed = failed.filter((v, i) => v < 0.8 * litGrid[i]).length;
    expect(shadowed).toBeGreaterThan(20);

    // 3. With the camera inside the car's volume, z-pass breaks and z-fail does not.
    // On the line from the car's middle (0.7 m up) away from the sun, 0.25 m above the ground: the sun is
    // behind the car from there. Looking along the ground away from the car.
    const t = (0.7 - 0.25) / sun[1];
    const eye: V3 = [cx - sun[0] * t, 0.25, cz - sun[2] * t];
    const target: V3 = [eye[0] + away[0] * 20, 0, eye[2] + away[1] * 20];
    const views = await Promise.all([off, zpass, zfail].map(({ page }) => look(page, eye, target)));
    expect(views[2].camera.viewProjection).toEqual(views[0].camera.viewProjection);
    if (process.env.NVMC_DUMP)
      for (const [name, p] of Object.entries({ off, zpass, zfail }))
        writeFileSync(`/tmp/i14b/${name}-inside.png`, await canvasPng(p.page));
    const [litInside, passInside, failInside] = await Promise.all(
      [off, zpass, zfail].map(({ page }) => luminances(page, grid)),
    );
    // Below the horizon (the ray through the pixel meets the ground within 100 m: not the sky, which no
    // shadow reaches), what z-fail shows lit as without shadows, z-pass shows dark: the eye's own volume
    // is counted once for every pixel whose ray leaves it.
    const below = grid.map((p) => groundDistance(views[0], p) < 100);
    const sunlit = failInside.map((v, i) => below[i] && v > 0.99 * litInside[i]);
    const count = sunlit.filter(Boolean).length;
    expect(count, 'sunlit pixels below the horizon in z-fail').toBeGreaterThan(grid.length / 10);
    const broken = passInside.filter((v, i) => sunlit[i] && v < 0.8 * litInside[i]).length;
    expect(broken, 'of them dark in z-pass').toBeGreaterThan(0.9 * count);
    // And z-fail still shades the car's shadow the eye is in: the ground just ahead of it.
    const shadedAhead = failInside.filter((v, i) => below[i] && v < 0.8 * litInside[i]).length;
    expect(shadedAhead, 'pixels of the car shadow ahead of the eye in z-fail').toBeGreaterThan(20);
  });
});
