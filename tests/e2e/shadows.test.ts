import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { parseRace } from '@nvmc/core';
import { glassPanelPlacement } from '@nvmc/scene';
import { vec4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { glassPanelCovers } from '../../scripts/assets/glass-panel/glass-panel-pattern';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';

// Chapter 8's sun shadows, read back from the lit scene's half-float target: each frame is drawn with
// shadows and compared, pixel by pixel, with the same frame drawn with shadows off (the ratio is 1 where
// the sun reaches, the ambient's share where it does not). One race start, the chase camera behind the
// player's car, no bots, a small canvas; the preset's three cascades of 1024².

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 320, height: 180 };
// 15 h: the sun high in the south-west, the car's shadow on the ground to its right, where the chase
// camera sees it (at 12 h the sun stands behind the car and its shadow falls under and ahead of it).
const base = {
  chapter: 8,
  t: 5,
  paused: 1,
  bots: 0,
  timeOfDay: 16,
  logPanel: 0,
  hud: 0,
};

type V3 = [number, number, number];
type Pixel = { x: number; y: number };

/** The canvas pixel a world point lands on (y down from the top). */
function pixelOf(state: ClientState, p: readonly number[]): { x: number; y: number } {
  const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], state.camera.viewProjection);
  return {
    x: Math.floor(((clip[0] / clip[3] + 1) / 2) * state.canvas.width),
    y: Math.floor(((1 - clip[1] / clip[3]) / 2) * state.canvas.height),
  };
}

/** Each pixel of the scene target: linear radiance before tone mapping. */
async function radiances(page: Page, pixels: readonly { x: number; y: number }[]): Promise<V3[]> {
  return page.evaluate(
    (list) => window.nvmc!.readScenePixels(list).map(([r, g, b]) => [r, g, b] as V3),
    pixels as { x: number; y: number }[],
  );
}

const luminance = ([r, g, b]: V3) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

/** Luminance of each pixel of the scene target. */
async function luminances(page: Page, pixels: readonly { x: number; y: number }[]): Promise<number[]> {
  return (await radiances(page, pixels)).map(luminance);
}

/** Grey ground (asphalt, concrete) rather than the car's paint or the red and white curbs. */
const grey = ([r, g, b]: V3) => (Math.max(r, g, b) - Math.min(r, g, b)) / Math.max(r, g, b, 1e-6) < 0.5;

async function open(query: Record<string, string | number>): Promise<{ page: Page; state: ClientState }> {
  const { page } = await browser.open({ ...size, query: { ...base, ...query } });
  return { page, state: await clientState(page) };
}

/** Ground points round the car at `radius` m, every 10°, with the horizontal unit vector out to each. */
function ring(state: ClientState, radius: number) {
  const [cx, , cz] = state.car.position;
  const points: { world: V3; out: [number, number] }[] = [];
  for (let a = 0; a < 360; a += 10) {
    const out: [number, number] = [Math.cos((a * Math.PI) / 180), Math.sin((a * Math.PI) / 180)];
    points.push({ world: [cx + radius * out[0], 0, cz + radius * out[1]], out });
  }
  return points;
}

/** The screen rectangle the car's box (generously sized) covers: pixels there may show the car itself. */
function carRect(state: ClientState) {
  const [cx, , cz] = state.car.position;
  const [fx, , fz] = state.car.forward;
  const xs: number[] = [];
  const ys: number[] = [];
  for (const along of [-2.4, 2.4])
    for (const across of [-1.1, 1.1])
      for (const y of [0, 1.4]) {
        const p = pixelOf(state, [cx + fx * along - fz * across, y, cz + fz * along + fx * across]);
        xs.push(p.x);
        ys.push(p.y);
      }
  return {
    x0: Math.min(...xs) - 1,
    x1: Math.max(...xs) + 1,
    y0: Math.min(...ys) - 1,
    y1: Math.max(...ys) + 1,
  };
}

/** A patch of ground on the sun's side of the car, 4–6.5 m from it: nothing stands between it and the sun. */
function sunnyPatch(state: ClientState): { x: number; y: number }[] {
  const sun = state.render.lights.directional[0];
  const towards = [sun.direction[0], sun.direction[2]];
  const l = Math.hypot(towards[0], towards[1]);
  const [cx, , cz] = state.car.position;
  const patch: { x: number; y: number }[] = [];
  const seen = new Set<string>();
  for (let d = 4; d <= 6.5; d += 0.2)
    for (let s = -1; s <= 1; s += 0.2) {
      const p = pixelOf(state, [
        cx + (towards[0] / l) * d - (towards[1] / l) * s,
        0,
        cz + (towards[1] / l) * d + (towards[0] / l) * s,
      ]);
      const key = `${p.x},${p.y}`;
      if (!seen.has(key) && p.x >= 0 && p.y >= 0 && p.x < state.canvas.width && p.y < state.canvas.height) {
        seen.add(key);
        patch.push(p);
      }
    }
  return patch;
}

/** Pixels round the car shadow's edge: rings of ground round the car, five pixels wide. */
function shadowBand(state: ClientState): { x: number; y: number }[] {
  const rect = carRect(state);
  const band: { x: number; y: number }[] = [];
  for (const s of ring(state, 2.2).concat(ring(state, 2.8), ring(state, 3.4), ring(state, 4)))
    for (let k = -2; k <= 2; k++) {
      const p = pixelOf(state, s.world);
      const q = { x: p.x + k, y: p.y };
      if (q.x < 0 || q.y < 0 || q.x >= state.canvas.width || q.y >= state.canvas.height) continue;
      if (q.x >= rect.x0 && q.x <= rect.x1 && q.y >= rect.y0 && q.y <= rect.y1) continue;
      band.push(q);
    }
  return band;
}

describe("chapter 8: the sun's shadow map", () => {
  // The frame without shadows: what every comparison divides by (its page is closed after the first test).
  let off: { page: Page; state: ClientState };
  let reference: { patch: Pixel[]; patchLit: number[]; band: Pixel[]; bandLit: number[] };
  beforeAll(async () => {
    off = await open({ shadows: 'off' });
    const patch = sunnyPatch(off.state);
    const band = shadowBand(off.state);
    reference = {
      patch,
      patchLit: await luminances(off.page, patch),
      band,
      bandLit: await luminances(off.page, band),
    };
  });

  it('a car on open ground in the afternoon darkens the ground on its far side from the sun, and nowhere else', async () => {
    const on = await open({ shadows: 'map' });
    const state = on.state;
    expect(state.render.targets.map((t) => t.name)).toContain('shadow.sun0');
    expect(state.render.views.map((v) => v.name)).toContain('sun0');
    const sun = state.render.lights.directional[0];
    expect(sun.name).toBe('sun');
    const away = [-sun.direction[0], -sun.direction[2]];
    const awayLength = Math.hypot(away[0], away[1]);
    const rect = carRect(state);
    const samples = [...ring(state, 2), ...ring(state, 2.3), ...ring(state, 2.6)]
      .map((s) => ({ ...s, pixel: pixelOf(state, s.world) }))
      .filter(
        ({ pixel: p }) =>
          p.x >= 0 &&
          p.y >= 0 &&
          p.x < state.canvas.width &&
          p.y < state.canvas.height &&
          !(p.x >= rect.x0 && p.x <= rect.x1 && p.y >= rect.y0 && p.y <= rect.y1),
      );
    const litColours = await radiances(
      off.page,
      samples.map((s) => s.pixel),
    );
    const lit = litColours.map(luminance);
    const shadowed = await luminances(
      on.page,
      samples.map((s) => s.pixel),
    );
    let darkFarSide = 0;
    let greySamples = 0;
    samples.forEach((s, i) => {
      const ratio = shadowed[i] / lit[i];
      const side = (s.out[0] * away[0] + s.out[1] * away[1]) / awayLength;
      if (!grey(litColours[i])) return;
      greySamples++;
      const where = `ground ${s.world.map((v) => v.toFixed(1)).join(' ')} (pixel ${s.pixel.x} ${s.pixel.y}, side ${side.toFixed(2)})`;
      if (ratio < 0.8) {
        expect(side, `${where} is in shadow: it should be on the far side from the sun`).toBeGreaterThan(0.3);
        darkFarSide++;
      }
      // On the sun's side the ground is exactly as lit as without shadows.
      if (side < 0) expect(ratio, where).toBeGreaterThan(0.99);
    });
    expect(greySamples).toBeGreaterThan(12);
    expect(darkFarSide, 'ground samples in the car shadow').toBeGreaterThanOrEqual(2);
  });

  it('no acne on flat sunlit ground with the default bias; with no bias at all, acne', async () => {
    const { patch, patchLit: lit } = reference;
    expect(patch.length).toBeGreaterThan(40);
    const ratios = async (query: Record<string, string | number>) => {
      const { page } = await open({ shadows: 'map', ...query });
      return (await luminances(page, patch)).map((v, i) => v / lit[i]);
    };
    const biased = await ratios({});
    const mean = biased.reduce((a, b) => a + b, 0) / biased.length;
    const variance = biased.reduce((a, b) => a + (b - mean) ** 2, 0) / biased.length;
    expect(Math.min(...biased), 'darkest pixel of the lit patch, default bias').toBeGreaterThan(0.99);
    expect(variance).toBeLessThan(1e-5);
    const unbiased = await ratios({ shadowBias: 0, slopeBias: 0, normalOffset: 0 });
    const acne = unbiased.filter((r) => r < 0.8).length;
    expect(acne, 'pixels of the patch shadowing themselves without bias').toBeGreaterThan(patch.length / 10);
  });

  it('the 1-bit map (exercise 8.6.2 #1): the car still shadows the ground, and without any bias no acne', async () => {
    const { patch, patchLit, band, bandLit } = reference;
    const { page, state } = await open({
      shadows: 'map',
      shadowPacking: '1bit',
      shadowBias: 0,
      slopeBias: 0,
      normalOffset: 0,
    });
    expect(state.render.targets.find((t) => t.name === 'shadow.sun0')?.formats).toEqual(['r8', 'depth24']);
    // Only the cars are in the map: the ground cannot shadow itself, whatever the bias.
    const sunny = (await luminances(page, patch)).map((v, i) => v / patchLit[i]);
    expect(Math.min(...sunny), 'darkest pixel of the lit patch, no bias').toBeGreaterThan(0.99);
    const round = (await luminances(page, band)).map((v, i) => v / bandLit[i]);
    expect(round.filter((r) => r < 0.8).length, 'ground samples in the car shadow').toBeGreaterThanOrEqual(5);
  });

  it("PCF widens the penumbra: more pixels between the car shadow's umbra and full light", async () => {
    const { band, bandLit: lit } = reference;
    const penumbra = async (query: Record<string, string | number>) => {
      const { page } = await open(query);
      const ratios = (await luminances(page, band)).map((v, i) => v / lit[i]);
      const umbra = Math.min(...ratios);
      return { umbra, count: ratios.filter((r) => r > umbra + 0.08 && r < 0.92).length };
    };
    const hard = await penumbra({ shadows: 'map' });
    const soft = await penumbra({ shadows: 'pcf', pcfTaps: 7 });
    expect(hard.umbra).toBeLessThan(0.8);
    expect(soft.count, `penumbra pixels: PCF 7×7 ${soft.count}, one test ${hard.count}`).toBeGreaterThan(
      hard.count + 5,
    );
  });
});

// The headlights' shadow maps (issue 14, item 3): at night on the starting grid (t = 1 s, the cars still),
// the rear row's headlights shine on the front row's cars. A ground point whose every segment to a
// headlight that reaches it passes through another car is darkened with `headlightShadows` on, against
// the same frame with it off; a point that every headlight sees unobstructed keeps its light (no acne).
// The street lamps and area lights are off: what lights the ground is the headlights, the moon and the sky.
describe("chapter 8: the headlights' shadow maps", () => {
  /** Half length, half width and height of a car's body, metres, generously round (grown or shrunk). */
  const body = { halfLength: 2.1, halfWidth: 0.9, height: 1.3, clearance: 0.2 };

  /** True when the segment a→b crosses car c's box grown by `margin` (negative: shrunk). */
  function crossesCar(a: V3, b: V3, car: ClientState['cars'][number], margin: number): boolean {
    const f = [Math.sin(car.orientation), Math.cos(car.orientation)];
    const local = (p: V3): V3 => {
      const dx = p[0] - car.position[0];
      const dz = p[2] - car.position[2];
      return [dx * f[0] + dz * f[1], p[1], -dx * f[1] + dz * f[0]];
    };
    const p = local(a);
    const q = local(b);
    // Shrunk, the box starts above the wheels' gap under the body (a low ray passes under it).
    const lo = [-body.halfLength - margin, margin < 0 ? body.clearance : -margin, -body.halfWidth - margin];
    const hi = [body.halfLength + margin, body.height + margin, body.halfWidth + margin];
    let t0 = 0;
    let t1 = 1;
    for (let k = 0; k < 3; k++) {
      const d = q[k] - p[k];
      if (Math.abs(d) < 1e-9) {
        if (p[k] < lo[k] || p[k] > hi[k]) return false;
        continue;
      }
      const ta = (lo[k] - p[k]) / d;
      const tb = (hi[k] - p[k]) / d;
      t0 = Math.max(t0, Math.min(ta, tb));
      t1 = Math.min(t1, Math.max(ta, tb));
      if (t0 > t1) return false;
    }
    return true;
  }

  it('a car in front of the headlights darkens the ground behind it, and nowhere else', async () => {
    // The moon's maps off too: the headlights alone differ between the two frames.
    const night = {
      timeOfDay: 21,
      t: 1,
      bots: 3,
      streetLamps: 0,
      areaLights: 'off',
      lampShadows: 0,
      shadows: 'off',
      camera: 'front',
    };
    const on = await open({ ...night, headlightShadows: 1 });
    const state = on.state;
    const spots = state.render.lights.spot;
    expect(spots.length).toBeGreaterThanOrEqual(8);
    expect(state.render.targets.map((t) => t.name)).toContain('shadow.headlights');
    expect(state.render.views.map((v) => v.name)).toEqual(
      expect.arrayContaining(['headlight0', 'headlight7']),
    );
    // Each headlight belongs to the car whose body it is nearest.
    const ownerOf = (p: readonly number[]) =>
      state.cars.reduce((best, car) =>
        Math.hypot(car.position[0] - p[0], car.position[2] - p[2]) <
        Math.hypot(best.position[0] - p[0], best.position[2] - p[2])
          ? car
          : best,
      );
    /** The canvas pixel of a world point in front of the camera, else null. */
    const visiblePixel = (p: readonly number[]): Pixel | null => {
      const c = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], state.camera.viewProjection);
      if (c[3] <= 0.1) return null;
      const q = pixelOf(state, p);
      return q.x >= 0 && q.y >= 0 && q.x < state.canvas.width && q.y < state.canvas.height ? q : null;
    };
    const rects = state.cars.map((car) => {
      const xs: number[] = [];
      const ys: number[] = [];
      const f = [Math.sin(car.orientation), Math.cos(car.orientation)];
      for (const along of [-2.6, 2.6])
        for (const across of [-1.3, 1.3])
          for (const y of [0, 1.6]) {
            const world = [
              car.position[0] + f[0] * along - f[1] * across,
              y,
              car.position[2] + f[1] * along + f[0] * across,
            ];
            const c = vec4.transformMat4(
              vec4.create(),
              [world[0], world[1], world[2], 1],
              state.camera.viewProjection,
            );
            // A car (partly) behind the camera hides nothing in front of it that the others do not.
            if (c[3] <= 0.1) continue;
            const p = pixelOf(state, world);
            xs.push(p.x);
            ys.push(p.y);
          }
      if (xs.length < 8) return { x0: 1, x1: 0, y0: 1, y1: 0 };
      return { x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys) };
    });
    const blocked: Pixel[] = [];
    const clear: Pixel[] = [];
    const seen = new Set<string>();
    const [cx, , cz] = state.car.position;
    const reach = (spot: (typeof spots)[number], ground: V3, cosine: number, range: number) => {
      const d: V3 = [ground[0] - spot.position[0], -spot.position[1], ground[2] - spot.position[2]];
      const l = Math.hypot(...d);
      return (
        l < range &&
        (d[0] * spot.direction[0] + d[1] * spot.direction[1] + d[2] * spot.direction[2]) / l > cosine
      );
    };
    for (let dx = -20; dx <= 20; dx += 0.4)
      for (let dz = -20; dz <= 20; dz += 0.4) {
        const ground: V3 = [cx + dx, 0, cz + dz];
        const pixel = visiblePixel(ground);
        if (!pixel) continue;
        const key = `${pixel.x},${pixel.y}`;
        if (seen.has(key)) continue;
        if (rects.some((r) => pixel.x >= r.x0 && pixel.x <= r.x1 && pixel.y >= r.y0 && pixel.y <= r.y1))
          continue;
        seen.add(key);
        const hidden = (spot: (typeof spots)[number], margin: number) =>
          state.cars.some(
            (car) => car !== ownerOf(spot.position) && crossesCar(spot.position as V3, ground, car, margin),
          );
        // Hidden from a headlight that shines on it well (within 30° of its axis, 15 m), or from none
        // that reaches it at all (its cut-off, 60 m).
        if (spots.some((spot) => reach(spot, ground, Math.cos(Math.PI / 6), 15) && hidden(spot, -0.3)))
          blocked.push(pixel);
        else if (
          spots.every((spot) => !reach(spot, ground, Math.cos(spot.cutoff), spot.range) || !hidden(spot, 0.6))
        )
          clear.push(pixel);
      }
    expect(blocked.length, 'ground hidden from a headlight, seen by the camera').toBeGreaterThan(20);
    expect(clear.length, 'ground every headlight sees').toBeGreaterThan(100);
    // Every read-back waits for the GPU: at most 120 of each, spread over the sets.
    const spread = (list: Pixel[]) => list.filter((_, i) => i % Math.ceil(list.length / 120) === 0);
    blocked.splice(0, blocked.length, ...spread(blocked));
    clear.splice(0, clear.length, ...spread(clear));
    const shadowed = { blocked: await luminances(on.page, blocked), clear: await luminances(on.page, clear) };
    const off = await open({ ...night, headlightShadows: 0 });
    expect(off.state.render.targets.map((t) => t.name)).not.toContain('shadow.headlights');
    const lit = { blocked: await luminances(off.page, blocked), clear: await luminances(off.page, clear) };
    // The hidden headlight's share goes (the others' stays: a few per cent where the blocker's own
    // headlights shine on the same ground).
    const darker = shadowed.blocked.filter((v, i) => v < 0.985 * lit.blocked[i]).length;
    expect(darker / blocked.length, 'hidden ground darkened').toBeGreaterThan(0.8);
    const kept = shadowed.clear.filter(
      (v, i) => Math.abs(v - lit.clear[i]) <= 0.01 * lit.clear[i] + 1e-5,
    ).length;
    expect(kept / clear.length, 'unobstructed ground keeps its light').toBeGreaterThan(0.97);
  });
});

// The shadow maps kept from frame to frame (issue 14's JavaScript budget: lamp-shadow-cache.ts,
// drawn-view-memo.ts): at night on the starting grid the bots drive off while the player's car, and the
// chase camera behind it, stand still. After frames in which the cars move through the lamps' and the
// headlights' maps, the picture is the one a page drawing every map afresh at that time shows.
describe('chapter 8: the shadow maps kept from frame to frame', () => {
  it('after cars moved through the lamps and the headlights, the frame is the one drawn afresh; the lamps cast shadows', async () => {
    // Every cascade each frame: a kept far cascade is sampled with its own camera, not the new fit.
    const night = {
      timeOfDay: 21,
      t: 4,
      bots: 3,
      lampShadows: 4,
      headlightShadows: 1,
      cascadeUpdate: 'every',
    };
    const kept = await open(night);
    const views = () => kept.page.evaluate(() => window.nvmc!.state().render.views.map((v) => v.name));
    expect(await views()).toEqual(expect.arrayContaining(['lamp0+x', 'headlight0']));
    const end = 7;
    const moved: number[] = [];
    for (const t of [5.5, end]) {
      const car = await kept.page.evaluate((time) => window.nvmc!.setTime(time).cars[1].position, t);
      moved.push(car[0], car[2]);
    }
    // The bots did move, and the cache was not drawn anew (the same lamps, nothing changed but cars).
    expect(Math.hypot(moved[0] - moved.at(-2)!, moved[1] - moved.at(-1)!)).toBeGreaterThan(2);
    expect((await views()).filter((name) => name.endsWith('.static'))).toEqual([]);
    const fresh = await open({ ...night, t: end });
    const { width, height } = size;
    const grid: Pixel[] = [];
    for (let y = 0; y < height; y += 2) for (let x = 0; x < width; x += 2) grid.push({ x, y });
    const a = await luminances(kept.page, grid);
    const b = await luminances(fresh.page, grid);
    const differ = a.filter((v, i) => Math.abs(v - b[i]) > 1e-3 * Math.max(v, b[i]) + 1e-5).length;
    expect(differ, 'pixels where the kept maps and fresh ones disagree').toBe(0);
    // The lamps' shadows themselves (issue 14, 8.2.1.2 Point Light): the same frame without them. Where a
    // caster (a car, a tree, a post) hides the ground from a lamp the ground is clearly darker with them;
    // nowhere is it lighter (a shadow only takes light away).
    const unshadowed = await open({ ...night, t: end, lampShadows: 0 });
    expect(unshadowed.state.render.targets.map((t) => t.name)).not.toContain('shadow.lamps');
    const c = await luminances(unshadowed.page, grid);
    const darker = a.filter((v, i) => v < 0.85 * c[i] && c[i] > 1e-3).length;
    const lighter = a.filter((v, i) => v > 1.01 * c[i] + 1e-5).length;
    expect(darker, "pixels a lamp's shadow darkens by 15 % or more").toBeGreaterThan(30);
    expect(lighter, 'pixels lighter with the lamps casting shadows').toBe(0);
  });
});

// Exercise 8.6.2 #2's glass panel (issue 14): beside the city's first building, in the afternoon sun that
// lights its face. Seen from above its shadow on the ground, the frame with the alpha-tested shadow pass is
// compared pixel by pixel with the frame whose pass casts the whole quad (`shadowAlphaTest=0`): where the
// picture is printed both are in shadow; through its holes (the smiley's eyes and mouth, the corners
// round the face) only the alpha-tested frame is lit.
describe("chapter 8: the glass panel's alpha-tested shadow (exercise 8.6.2 #2)", () => {
  it("has the picture's holes: light through them inside the shadow's outline, and with the alpha test off a solid shadow", async () => {
    const racePath = fileURLToPath(new URL('../../races/city.json', import.meta.url));
    const race = parseRace(readFileSync(racePath, 'utf8'), { fileName: 'city' }).race;
    const panel = glassPanelPlacement(race)!;
    const query = { shadows: 'map', glassPanel: 1 };
    const cut = await open(query);
    expect(cut.state.race.id).toBe(race.id);
    const towardsSun = cut.state.render.lights.directional[0].direction;
    // The ground point under the panel's point (u, v), along the sun's rays.
    const [a, b, , d] = panel.corners;
    const onPanel = (u: number, v: number): V3 =>
      [0, 1, 2].map((k) => a[k] + (b[k] - a[k]) * u + (d[k] - a[k]) * v) as V3;
    const shadowOf = (p: V3): V3 => {
      const t = p[1] / towardsSun[1];
      return [p[0] - towardsSun[0] * t, 0, p[2] - towardsSun[2] * t];
    };
    // Looking down on the shadow's middle from 5 m up.
    const middle = shadowOf(onPanel(0.5, 0.5));
    const eye: V3 = [middle[0], 5, middle[2] + 1.5];
    const look = async (page: Page) => {
      await page.evaluate(
        ({ eye, target }) => window.nvmc!.setCameraPath({ keys: [{ t: 0, eye, target }] }),
        {
          eye,
          target: middle,
        },
      );
      return page.evaluate(() => window.nvmc!.setTime(5));
    };
    const state = await look(cut.page);
    // The panel's own pixels (it stands between the eye and part of its shadow) are left out.
    const panelPixels = panel.corners.map((c) => pixelOf(state, c));
    const onThePanel = (p: Pixel) => insideQuad(p, panelPixels);
    // Samples over the picture, each classed only where its neighbourhood is all printed or all clear.
    const printed: Pixel[] = [];
    const holes: Pixel[] = [];
    const seen = new Set<string>();
    const margin = 0.05;
    for (let u = 0.02; u < 1; u += 0.02)
      for (let v = 0.02; v < 1; v += 0.02) {
        const p = pixelOf(state, shadowOf(onPanel(u, v)));
        const key = `${p.x},${p.y}`;
        if (seen.has(key) || p.x < 0 || p.y < 0 || p.x >= state.canvas.width || p.y >= state.canvas.height)
          continue;
        if (onThePanel(p)) continue;
        seen.add(key);
        const around = [
          [u, v],
          [u - margin, v],
          [u + margin, v],
          [u, v - margin],
          [u, v + margin],
        ].map(([x, y]) => glassPanelCovers(x, y));
        if (around.every(Boolean)) printed.push(p);
        else if (around.every((c) => !c)) holes.push(p);
      }
    expect(printed.length, 'ground pixels under the printed face').toBeGreaterThan(150);
    expect(holes.length, 'ground pixels under the clear glass').toBeGreaterThan(80);
    // And the holes inside the face: the middles of its eyes and of its mouth.
    const faceHoles = [
      [0.34, 0.64],
      [0.66, 0.64],
      [0.5, 0.25],
    ].map(([u, v]) => pixelOf(state, shadowOf(onPanel(u, v))));
    const withCut = {
      printed: await luminances(cut.page, printed),
      holes: await luminances(cut.page, holes),
    };
    const cutFace = await luminances(cut.page, faceHoles);
    const solid = await open({ ...query, shadowAlphaTest: 0 });
    await look(solid.page);
    const withSolid = {
      printed: await luminances(solid.page, printed),
      holes: await luminances(solid.page, holes),
    };
    const solidFace = await luminances(solid.page, faceHoles);
    // Printed: in shadow in both frames, the same light.
    const same = withCut.printed.filter(
      (v, i) => Math.abs(v - withSolid.printed[i]) <= 0.02 * withSolid.printed[i] + 1e-5,
    );
    expect(
      same.length / printed.length,
      'printed texels: the same shadow with and without the alpha test',
    ).toBeGreaterThan(0.95);
    // Clear: lit with the alpha test (the sun's share back: several times the shadow's light), dark without.
    const lit = withCut.holes.filter((v, i) => v > 2 * withSolid.holes[i]).length;
    expect(lit / holes.length, 'clear texels lit through the holes').toBeGreaterThan(0.95);
    for (const [i, v] of cutFace.entries())
      expect(v, `the smiley's hole ${i}: lit through it`).toBeGreaterThan(2 * solidFace[i]);
    // Without the alpha test the shadow is solid: the clear texels' ground as dark as the printed ones'.
    const median = (list: number[]) => [...list].sort((x, y) => x - y)[Math.floor(list.length / 2)];
    const solidRatio = median(withSolid.holes) / median(withSolid.printed);
    expect(solidRatio, 'solid shadow: clear over printed').toBeGreaterThan(0.7);
    expect(solidRatio).toBeLessThan(1.4);
  });
});

/** True when the pixel lies inside the convex quad of four screen points (either winding). */
function insideQuad(p: Pixel, quad: readonly Pixel[]): boolean {
  let sign = 0;
  for (let i = 0; i < quad.length; i++) {
    const q = quad[i];
    const r = quad[(i + 1) % quad.length];
    const cross = (r.x - q.x) * (p.y - q.y) - (r.y - q.y) * (p.x - q.x);
    if (cross === 0) continue;
    if (sign === 0) sign = Math.sign(cross);
    else if (Math.sign(cross) !== sign) return false;
  }
  return true;
}
