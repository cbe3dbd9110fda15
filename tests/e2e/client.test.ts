import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { neutralInput, parseRace, type Race, World } from '@nvmc/core';
import { racesDir } from '@nvmc/server';
import { vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  canvasPng,
  clientState,
  loseAndRestoreContext,
  type OpenClientOptions,
  setClientTime,
  waitFrames,
} from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { compareImages, decodePng, exactTolerance, expectGolden, readPng } from './helpers/golden';
import { topViewCity } from './helpers/golden-views';

// Small viewports: SwiftShader draws on the CPU (a full-screen 1280×720 pass costs ~40 ms).
const city: Race = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'), { fileName: 'city' }).race;

const browser = useBrowser();

/**
 * Opens the client as book client 4.0: chapter 4's preset seen from the top camera, settings panel
 * folded. A test's own query comes on top.
 */
async function open(options: OpenClientOptions) {
  const query = { chapter: 4, camera: 'top', ...options.query };
  return browser.open({ ...options, query });
}

function backgroundBytes(clearColor: readonly number[]): number[] {
  return clearColor.map((c) => Math.round(c * 255));
}

/** Normalised device coordinates of a world point under a column-major view-projection matrix. */
function toNdc(viewProjection: number[], p: readonly number[]): [number, number, number] {
  const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], viewProjection);
  return [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
}

describe('the first client (book client 4.0: the race from above)', () => {
  it('draws a first frame that is not blank', async () => {
    const { page } = await open({ width: 480, height: 400, query: { paused: 1 } });
    const state = await clientState(page);
    expect(state.frames).toBeGreaterThan(0);
    expect(state.race.id).toBe('city');
    const image = decodePng(await canvasPng(page));
    expect([image.width, image.height]).toEqual([state.canvas.width, state.canvas.height]);
    const background = backgroundBytes(state.clearColor).join(',');
    const colours = new Map<string, number>();
    for (let y = 0; y < image.height; y++)
      for (let x = 0; x < image.width; x++) {
        const key = image.pixel(x, y).slice(0, 3).join(',');
        colours.set(key, (colours.get(key) ?? 0) + 1);
      }
    const pixels = image.width * image.height;
    // Ground, road, buildings, trees, edges, car: several colours, each a real part of the picture.
    const substantial = [...colours.values()].filter((n) => n > pixels * 0.002).length;
    expect(substantial).toBeGreaterThanOrEqual(4);
    // The race covers most of the view; the background shows only at the margins.
    expect(colours.get(background) ?? 0).toBeLessThan(pixels * 0.5);
  });

  it('drives the car along its heading with W, and turns it left with A, in fixed ticks', async () => {
    const { page } = await open({
      width: 320,
      height: 300,
      query: { paused: 1, model: 'classic', bots: 0, countdown: 0 },
    });
    // The same World in Node, fed the same inputs, must give exactly the same car.
    const expected = new World({ race: city, seed: 1, carModel: 'classic', countdownTicks: 0 });
    expected.addCar({ id: 0, name: 'You' });
    const start = await clientState(page);
    expect(start.cars.map((c) => c.id)).toEqual([0]);
    expect(start.car.position).toEqual(expected.car(0)!.position);
    expect(start.car.orientation).toBeCloseTo(expected.car(0)!.orientation, 12);

    // Keys ramp the pedal up in real time (even paused); wait for full throttle, then seek.
    await page.keyboard.down('w');
    await page.waitForFunction(() => window.nvmc!.state().input.throttle === 1);
    const after = await setClientTime(page, 1);
    await page.keyboard.up('w');
    expect(after.tick).toBe(60);
    expected.setInput(0, { ...neutralInput, throttle: 1 });
    for (let i = 0; i < 60; i++) expected.step();
    expect(after.car.position).toEqual(expected.car(0)!.position);

    const moved = after.car.position.map((v, i) => v - start.car.position[i]);
    const distance = Math.hypot(...moved);
    expect(distance).toBeGreaterThan(5);
    const alongHeading = moved.reduce((sum, v, i) => sum + v * start.car.forward[i], 0) / distance;
    expect(alongHeading).toBeCloseTo(1, 9);

    // Steering left turns the heading counter-clockwise seen from above: θ grows.
    await page.keyboard.down('a');
    await page.waitForFunction(() => {
      const input = window.nvmc!.state().input;
      return input.steer === -1 && input.throttle === 0;
    });
    const turned = await setClientTime(page, 1.5);
    await page.keyboard.up('a');
    expected.setInput(0, { ...neutralInput, steer: -1 });
    for (let i = 0; i < 30; i++) expected.step();
    expect(turned.car.orientation).toBe(expected.car(0)!.orientation);
    expect(turned.car.position).toEqual(expected.car(0)!.position);
    expect(turned.car.orientation - after.car.orientation).toBeGreaterThan(0.5);

    // The log panel reports the keys, as the book's client does.
    const logText = await page.locator('#nvmc-log').textContent();
    expect(logText).toContain('key down: KeyW (accelerate)');
    expect(logText).toContain('key up: KeyA (steerLeft)');
  });

  it('drives with real key presses in real time when not paused', async () => {
    const { page } = await open({ width: 320, height: 300, query: { countdown: 0 } });
    const start = await clientState(page);
    await page.keyboard.down('ArrowUp');
    await page.waitForFunction(() => window.nvmc!.state().car.speedKmh > 10);
    await page.keyboard.up('ArrowUp');
    const after = await clientState(page);
    expect(after.tick).toBeGreaterThan(start.tick);
    const moved = after.car.position.map((v, i) => v - start.car.position[i]);
    const distance = Math.hypot(...moved);
    expect(distance).toBeGreaterThan(0);
    expect(moved.reduce((sum, v, i) => sum + v * start.car.forward[i], 0) / distance).toBeCloseTo(1, 6);
  });

  it('keeps the whole circuit in view at any window aspect ratio', async () => {
    const { page } = await open({ width: 640, height: 360, query: { paused: 1 } });
    for (const [width, height] of [
      [640, 360],
      [300, 620],
      [420, 420],
      [720, 260],
    ]) {
      await page.setViewportSize({ width, height });
      await page.waitForFunction(
        ([w]) => {
          const c = document.getElementById('nvmc-canvas') as HTMLCanvasElement;
          return c.width === w && window.nvmc!.state().canvas.width === w;
        },
        [width],
      );
      await waitFrames(page, 0);
      const state = await clientState(page);
      const where = `${width}×${height} (canvas ${state.canvas.width}×${state.canvas.height})`;
      const [x0, y0, z0, x1, y1, z1] = state.race.bbox;
      for (const x of [x0, x1])
        for (const y of [y0, y1])
          for (const z of [z0, z1]) {
            const [nx, ny, nz] = toNdc(state.camera.viewProjection, [x, y, z]);
            expect(Math.max(Math.abs(nx), Math.abs(ny), Math.abs(nz)), where).toBeLessThan(1);
          }
      for (const p of [...city.track.leftCurb, ...city.track.rightCurb]) {
        const [nx, ny] = toNdc(state.camera.viewProjection, p);
        expect(Math.max(Math.abs(nx), Math.abs(ny)), where).toBeLessThan(1);
      }
      // One metre is as many pixels across as down: no stretching.
      const [ax, ay] = toNdc(state.camera.viewProjection, [0, 0, 0]);
      const [bx] = toNdc(state.camera.viewProjection, [10, 0, 0]);
      const [, cy] = toNdc(state.camera.viewProjection, [0, 0, -10]);
      expect(
        (((bx - ax) / 2) * state.canvas.width) / (((cy - ay) / 2) * state.canvas.height),
        where,
      ).toBeCloseTo(1, 4);
      // And on the picture itself: every border pixel is background, nothing is cut off.
      const image = decodePng(await canvasPng(page));
      const background = backgroundBytes(state.clearColor);
      const offBackground: string[] = [];
      const check = (x: number, y: number) => {
        const p = image.pixel(x, y);
        if (p.slice(0, 3).some((c, i) => Math.abs(c - background[i]) > 1))
          offBackground.push(`(${x},${y})=${p}`);
      };
      for (let x = 0; x < image.width; x++) {
        check(x, 0);
        check(x, image.height - 1);
      }
      for (let y = 0; y < image.height; y++) {
        check(0, y);
        check(image.width - 1, y);
      }
      expect(offBackground.slice(0, 5), where).toEqual([]);
    }
  });

  it('matches the golden image of the top view at t = 1.5 s, drawn twice', async () => {
    const view = { width: topViewCity.width, height: topViewCity.height, query: topViewCity.query };
    const { page } = await browser.open(view);
    expect((await clientState(page)).tick).toBe(90);
    const once = await canvasPng(page);
    expectGolden(topViewCity.name, once);
    // A second page draws the same frame: SwiftShader gives the same bytes.
    const again = await canvasPng((await browser.open(view)).page);
    expectGolden(topViewCity.name, again);
    expect(compareImages(readPng(once), readPng(again), exactTolerance).failures).toEqual([]);
  });

  it('draws the same picture after losing and restoring the WebGL context', async () => {
    const { page } = await open({ width: 320, height: 300, query: { t: 1, paused: 1 } });
    const before = await canvasPng(page);
    expect(await loseAndRestoreContext(page)).toBe(true);
    const after = await canvasPng(page);
    expect(compareImages(readPng(before), readPng(after), exactTolerance).failures).toEqual([]);
  });

  it('explains a bad URL parameter on the page instead of showing a blank canvas', async () => {
    const { page } = await open({ width: 320, height: 300, query: { seed: 'abc', t: -1 }, waitReady: false });
    const failure = await page.evaluate(() =>
      window.nvmc!.ready.then(
        () => 'started',
        (e: Error) => e.message,
      ),
    );
    expect(failure).toContain('url: ?seed="abc" is not an integer');
    expect(failure).toContain('url: ?t="-1"');
    const overlay = page.locator('#nvmc-error');
    await expect.poll(() => overlay.getAttribute('data-kind')).toBe('url');
    expect(await overlay.textContent()).toContain('?seed="abc"');
  });

  it('explains a race that does not exist', async () => {
    const { page } = await open({
      width: 320,
      height: 300,
      query: { race: 'no-such-race' },
      waitReady: false,
    });
    const failure = await page.evaluate(() =>
      window.nvmc!.ready.then(
        () => 'started',
        (e: Error) => e.message,
      ),
    );
    expect(failure).toBe('race: races/no-such-race.json: HTTP 404 (is there a race named "no-such-race"?)');
    expect(await page.locator('#nvmc-error').getAttribute('data-kind')).toBe('race');
  });
});
