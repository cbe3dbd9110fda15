import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { type GhostLap, ghostPoseAt } from '../../packages/client/src/ghost/ghost-lap';
import type { ClientState } from '../../packages/client/src/test-hook';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';

// Ghost laps (issue 18, item 4): a lap raced on autopilot is recorded, kept as the best in
// localStorage, and from the next lap on drawn as a translucent car in the 3D scene that follows the
// recorded path.
// A paused race moved by setTime in half-second steps, one animation frame after each (the recorder
// samples once a frame), so nothing depends on the wall clock.
const waits = { timeout: 60_000 };
const countdownTicks = 60;

const browser = useBrowser({ timeoutMs: waits.timeout });

describe('the ghost', () => {
  it('records the lap, keeps it, and follows the recorded path on the next lap', async () => {
    const { page, errors } = await browser.open({
      width: 320,
      height: 180,
      query: { chapter: 3, paused: 1, bots: 0, laps: 2, autopilot: 1, countdown: countdownTicks / 60 },
    });
    await page.waitForFunction(() => window.nvmc!.state().ui?.ghost !== undefined, undefined, waits);
    expect((await clientState(page)).ui!.ghost).toEqual({
      shown: true,
      lapTicks: null,
      source: null,
      pose: null,
    });
    /** Moves the race to t and lets one animation frame pass (the ghost samples and draws in it). */
    const stepTo = (t: number) =>
      page.evaluate(async (time) => {
        window.nvmc!.setTime(time);
        for (let k = 0; k < 2; k++) await new Promise((done) => requestAnimationFrame(done));
        return window.nvmc!.state();
      }, t);

    // Lap 1 on autopilot; where the car was at each step, by tick. The first step is a frame on
    // the grid: the recorder must see the lap's start to keep the lap.
    const seen = new Map<number, ClientState['car']>();
    let state = await stepTo(0);
    let t = 0;
    while (state.cars[0].lap < 1 && t < 200) {
      t += 2;
      state = await stepTo(t);
      seen.set(state.tick, state.car);
    }
    expect(state.cars[0].lap).toBe(1);
    expect(errors).toEqual([]);
    const ghostState = state.ui!.ghost!;
    expect(ghostState.source).toBe('best');
    const stored = await page.evaluate(() => {
      const key = Object.keys(localStorage).find((k) => k.startsWith('nvmc:ghost:'));
      return key ? localStorage.getItem(key) : null;
    });
    const ghost = JSON.parse(stored!) as GhostLap;
    expect(ghost.lapTicks).toBe(ghostState.lapTicks);
    expect(ghost.raceName).toBe('city');
    // The stored path is where the car was: each sample at the tick the page showed it.
    let checked = 0;
    for (let i = 0; i < ghost.samples.length; i += 4) {
      const car = seen.get(countdownTicks + ghost.samples[i]);
      if (!car) continue;
      expect(ghost.samples[i + 1]).toBeCloseTo(car.position[0], 2);
      expect(ghost.samples[i + 2]).toBeCloseTo(car.position[2], 2);
      checked++;
    }
    expect(checked).toBeGreaterThan(ghost.samples.length / 4 - 3);

    // Lap 2: the ghost is drawn where the recorded lap was at the same time into the lap.
    const lap2Start = countdownTicks + ghost.lapTicks;
    for (let k = 0; k < 3; k++) {
      t += 2;
      state = await stepTo(t);
      const expected = ghostPoseAt(ghost, state.tick - lap2Start)!;
      const pose = state.ui!.ghost!.pose!;
      expect(pose.x).toBeCloseTo(expected.x, 6);
      expect(pose.z).toBeCloseTo(expected.z, 6);
    }
    // The ghost is a car of the 3D scene: the camera's view draws the car model's pieces once more
    // (the built-in car: 6 body pieces, and 2 wheel pieces on each of 4 wheels).
    const drawn = (s: ClientState) => s.render.views.find((view) => view.name === 'camera')!.objectsDrawn;
    const withGhost = state;
    // G hides it (remembered); the same tick drawn again has no ghost.
    await page.keyboard.press('KeyG');
    state = await stepTo(t);
    expect(state.ui!.ghost).toMatchObject({ shown: false, pose: null });
    expect(errors).toEqual([]);
    expect(drawn(withGhost) - drawn(state)).toBe(6 + 2 * 4);
    expect(withGhost.render.drawCalls).toBeGreaterThan(state.render.drawCalls);
    expect(await page.evaluate(() => localStorage.getItem('nvmc:ghost-shown'))).toBe('0');

    // The start screen's Export ghost saves the stored lap as a file; Load ghost checks a file.
    const download = page.waitForEvent('download');
    await page.evaluate(() =>
      (document.querySelector('#nvmc-start button[data-action=export-ghost]') as HTMLButtonElement).click(),
    );
    const file = await download;
    expect(file.suggestedFilename()).toBe('nvmc-ghost-city-arcade.json');
    const exported = readFileSync((await file.path())!, 'utf8');
    expect(JSON.parse(exported)).toEqual(ghost);
    const picker = page.locator('#nvmc-start input[data-control=ghost-file]');
    const message = page.locator('#nvmc-start .start-ghost-message');
    await picker.setInputFiles({
      name: 'broken.json',
      mimeType: 'application/json',
      buffer: Buffer.from('{'),
    });
    await page.waitForFunction(() => document.querySelector('.start-ghost-message')?.textContent !== '');
    expect(await message.textContent()).toMatch(/^ghost: broken\.json: not JSON/);
    await picker.setInputFiles({
      name: 'mine.json',
      mimeType: 'application/json',
      buffer: Buffer.from(exported),
    });
    await page.waitForFunction(() => window.nvmc!.state().ui!.ghost!.source === 'file', undefined, waits);
    expect(await message.textContent()).toContain('ghost of city (arcade');
  });
});
