import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { canvasPng, setClientTime } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { type RgbaImage, readPng } from './helpers/golden';
import { leanPicture } from './helpers/lean-picture';

// Chapter 10's toon client (10.1: quantised lighting, edges from the depth and normal buffers, bold
// edges) and motion blur client (10.2: the velocity buffer) on the live race, judged by pixel regions.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 320, height: 180 };
const shots = process.env.NVMC_SHOTS;

const waits = { timeout: 30_000 };

/** The canvas after `change` (a click in the settings panel) is drawn, the race clock at `time`. */
async function frame(page: Page, name: string, time: number, change?: () => Promise<unknown>) {
  if (change) {
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await change();
    await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
  }
  const state = await setClientTime(page, time);
  const png = await canvasPng(page);
  if (shots) writeFileSync(`${shots}/${name}.png`, png);
  return { state, image: readPng(png) };
}

const rgb = (image: RgbaImage, x: number, y: number) => {
  const i = (y * image.width + x) * 4;
  return [image.data[i], image.data[i + 1], image.data[i + 2]] as const;
};
const luminance = (image: RgbaImage, x: number, y: number) => {
  const [r, g, b] = rgb(image, x, y);
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
};

/** Pixels the edges turned black: near black in `edged`, not in `plain`. */
function edgePixels(plain: RgbaImage, edged: RgbaImage): boolean[] {
  const edges: boolean[] = [];
  for (let y = 0; y < plain.height; y++)
    for (let x = 0; x < plain.width; x++)
      edges.push(luminance(edged, x, y) < 6 && luminance(plain, x, y) > 20);
  return edges;
}

/** Pixels of `image` whose whole 5×5 neighbourhood is of one class (inside a flat region of it). */
function interior(image: RgbaImage, is: (c: readonly [number, number, number]) => boolean): boolean[] {
  const inside: boolean[] = [];
  for (let y = 0; y < image.height; y++)
    for (let x = 0; x < image.width; x++) {
      let all = x >= 2 && y >= 2 && x < image.width - 2 && y < image.height - 2;
      for (let j = -2; all && j <= 2; j++)
        for (let i = -2; all && i <= 2; i++) all = is(rgb(image, x + i, y + j));
      inside.push(all);
    }
  return inside;
}

const isPaint = ([r, g, b]: readonly [number, number, number]) => r > 100 && g < 0.5 * r && b < 0.5 * r;
const isAsphalt = ([r, g, b]: readonly [number, number, number]) =>
  r < 70 && g < 70 && b < 90 && b >= r && r + g + b > 30;
const isSky = ([r, g, b]: readonly [number, number, number]) => b > 200 && b > r + 40 && g > r;

/** Gradient energy of the luminance inside a box along x and along y separately. */
function energies(image: RgbaImage, x0: number, y0: number, x1: number, y1: number) {
  let x = 0;
  let y = 0;
  for (let v = Math.max(0, y0); v < Math.min(image.height - 1, y1); v++)
    for (let u = Math.max(0, x0); u < Math.min(image.width - 1, x1); u++) {
      x += (luminance(image, u + 1, v) - luminance(image, u, v)) ** 2;
      y += (luminance(image, u, v + 1) - luminance(image, u, v)) ** 2;
    }
  return { x, y };
}

/** The canvas pixel of a world point. */
function project(state: ClientState, p: readonly number[]): { x: number; y: number } {
  const m = state.camera.viewProjection;
  const cx = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
  const cy = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  const cw = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  return { x: ((cx / cw + 1) / 2) * size.width, y: ((1 - cy / cw) / 2) * size.height };
}

describe('chapter 10: toon shading, edges and motion blur', () => {
  it('toon edges lie on depth discontinuities, in three light levels and bold; a passing car blurs along its motion only', async () => {
    // One page driven through the settings panel (each page load costs seconds on SwiftShader).
    const { page } = await browser.open({
      ...size,
      // Chapter 10 builds on 7–9: the regions are told apart by their flat colours (asphalt, sky), so
      // the picture is drawn without textures, sky box, shadows, flares, speedometer and particles.
      query: {
        ...leanPicture,
        chapter: 10,
        logPanel: 0,
        hud: 0,
        t: 19.2,
        paused: 1,
        unsharp: 0,
        depthOfField: 0,
        particles: 0,
      },
    });
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    const control = (label: string) => page.locator('.lil-controller', { hasText: label });
    const t0 = 19.2;
    const camera = control('Camera').locator('select').first();
    await frame(page, 'chase', t0, () => camera.selectOption('chase'));
    const smooth = await frame(page, 'smooth', t0);
    const plain = await frame(page, 'toon-plain', t0, () => control('Toon shading').locator('input').click());
    expect(plain.state.settings.toon).toBe(true);
    const thin = await frame(page, 'toon-sobel', t0, () =>
      control('Edges').locator('select').selectOption('sobel'),
    );
    expect(thin.state.render.passes).toEqual(expect.arrayContaining(['edge-mask', 'edges']));
    // The lit pass writes the normal buffer beside the radiance (MRT): radiance, normals, depth.
    expect(thin.state.render.targets.find((t) => t.name === 'scene')?.formats).toHaveLength(3);
    const edges = edgePixels(plain.image, thin.image);
    const w = size.width;
    // Inside flat regions of one surface (the road's plane, the open sky) there is no edge at all...
    const road = interior(plain.image, isAsphalt);
    const sky = interior(plain.image, isSky);
    const roadPixels = road.filter(Boolean).length;
    const skyPixels = sky.filter(Boolean).length;
    expect(roadPixels).toBeGreaterThan(2000);
    expect(skyPixels).toBeGreaterThan(500);
    expect(edges.filter((e, i) => e && road[i]).length).toBeLessThan(0.005 * roadPixels);
    expect(edges.filter((e, i) => e && sky[i]).length).toBe(0);
    // ...while where the car's paint meets the road behind it (a jump of metres in depth), it is outlined.
    let boundary = 0;
    let outlined = 0;
    for (let y = 1; y < size.height - 1; y++)
      for (let x = 1; x < w - 1; x++) {
        if (!isPaint(rgb(plain.image, x, y))) continue;
        const neighbours = [
          [x + 1, y],
          [x - 1, y],
          [x, y + 1],
          [x, y - 1],
        ].filter(([u, v]) => isAsphalt(rgb(plain.image, u, v)));
        if (neighbours.length === 0) continue;
        boundary++;
        if (edges[y * w + x] || neighbours.some(([u, v]) => edges[v * w + u])) outlined++;
      }
    expect(boundary).toBeGreaterThan(40);
    expect(outlined).toBeGreaterThan(0.9 * boundary);
    // Toon shading: the player's paint takes three shades (the levels), against many without it.
    const car = project(plain.state, [plain.state.car.position[0], 0.6, plain.state.car.position[2]]);
    const shades = (image: RgbaImage) => {
      const counts = new Map<string, number>();
      for (let y = Math.round(car.y - 18); y < car.y + 14; y++)
        for (let x = Math.round(car.x - 30); x < car.x + 30; x++) {
          const c = rgb(image, x, y);
          if (isPaint(c)) counts.set(c.join(), (counts.get(c.join()) ?? 0) + 1);
        }
      const sorted = [...counts.values()].sort((a, b) => b - a);
      const total = sorted.reduce((a, b) => a + b, 0);
      return { total, topThree: sorted.slice(0, 3).reduce((a, b) => a + b, 0) };
    };
    const toon = shades(plain.image);
    expect(toon.total).toBeGreaterThan(300);
    expect(toon.topThree).toBeGreaterThan(0.9 * toon.total);
    const lit = shades(smooth.image);
    expect(lit.topThree).toBeLessThan(0.5 * lit.total);
    // Bold (edgeWidth 2): every thin edge pixel stays black and the outline grows by one pixel on every
    // side (each new black pixel touches a thin one).
    const bold = await frame(page, 'toon-bold', t0, async () => {
      const input = control('Edge width').locator('input').first();
      await input.fill('2');
      await input.press('Enter');
    });
    expect(bold.state.settings.edgeWidth).toBe(2);
    const boldEdges = edgePixels(plain.image, bold.image);
    const thinCount = edges.filter(Boolean).length;
    expect(edges.every((e, i) => !e || boldEdges[i])).toBe(true);
    let grown = 0;
    let far = 0;
    for (let y = 1; y < size.height - 1; y++)
      for (let x = 1; x < w - 1; x++) {
        if (!boldEdges[y * w + x] || edges[y * w + x]) continue;
        grown++;
        let touches = false;
        for (let j = -1; j <= 1; j++) for (let i = -1; i <= 1; i++) touches ||= edges[(y + j) * w + x + i];
        if (!touches) far++;
      }
    expect(grown).toBeGreaterThan(0.3 * thinCount);
    expect(far).toBeLessThan(0.01 * grown);

    // Motion blur (client 10.2): the photographer stands still while the car drives past, 1/10 s between
    // two frames. The car's pixels blur along its (horizontal) motion, not across it; the still
    // world around it does not change.
    await frame(page, 'still-toon-off', t0, () => control('Toon shading').locator('input').click());
    await frame(page, 'still-edges-off', t0, () => control('Edges').locator('select').selectOption('off'));
    const t1 = 19.2;
    const t2 = 19.3;
    const before = await frame(page, 'photographer', t1, () => camera.selectOption('photographer'));
    await frame(page, 'motion-on', t1, () => control('Motion blur').locator('input').click());
    const blurred = await frame(page, 'motion-blurred', t2);
    expect(blurred.state.render.passes).toContain('motion-blur');
    const sharp = await frame(page, 'motion-sharp', t2, () =>
      control('Motion blur').locator('input').click(),
    );
    // The rival that drives past the photographer then (the player's car waits at the start).
    const rival = (state: ClientState) => state.cars.find((c) => c.id === 1)!.position;
    const from = project(before.state, rival(before.state));
    const to = project(sharp.state, rival(sharp.state));
    expect(to.x).toBeGreaterThan(25);
    expect(to.x).toBeLessThan(size.width - 25);
    expect(Math.abs(to.x - from.x)).toBeGreaterThan(4);
    expect(Math.abs(to.x - from.x)).toBeGreaterThan(3 * Math.abs(to.y - from.y));
    const box = [
      Math.round(to.x - 25),
      Math.round(to.y - 20),
      Math.round(to.x + 25),
      Math.round(to.y + 8),
    ] as const;
    const a = energies(sharp.image, ...box);
    const b = energies(blurred.image, ...box);
    // The book's blur keeps to the moving surface (its silhouette stays sharp), so the drop is that of
    // the car's own details: about 28 % along x here, 20 % along y (the motion has a y part too).
    expect(a.x).toBeGreaterThan(0);
    expect(b.x).toBeLessThan(0.8 * a.x);
    expect(b.x / a.x).toBeLessThan(b.y / a.y - 0.05);
    // Far from the car (the top third: sky, trees, buildings) nothing moved: the pictures agree.
    let change = 0;
    for (let y = 0; y < size.height / 3; y++)
      for (let x = 0; x < w; x++)
        change += Math.abs(luminance(sharp.image, x, y) - luminance(blurred.image, x, y));
    expect(change / (w * (size.height / 3))).toBeLessThan(0.5);
  });
});
