import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  Autopilot,
  decodeReplay,
  encodeReplay,
  parseRace,
  ReplayRecorder,
  verifyReplay,
  World,
} from '@nvmc/core';
import { racesDir } from '@nvmc/server';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';

// The replay viewer (issue 18, item 5). A race raced in the page on autopilot is watched again from
// the results screen: scrubbed with the seek bar, it shows every car where the race had it at that
// tick, with the same world hash. Saved, the page's replay verifies bit for bit in Node (as
// `nvmc replay --verify` does), and a race recorded in Node (as `nvmc sim --record` and the server
// record them) opened from a file gives the recorded hash at every tick sought: Chromium's Math.sin,
// cos and atan2 differ from Node's in the last bit, so the core (and planck.js's rotations) use its own
// (core math/, physics/engine/planck-trig.ts). A broken file
// is refused with the file's name, what is wrong and the byte. The pages are paused: ticks move only
// by setTime and the seek bar, so nothing depends on the wall clock.
const waits = { timeout: 60_000 };
const browser = useBrowser({ timeoutMs: waits.timeout });

const ticks = 600;
const city = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'), { fileName: 'city' }).race;

/** Ten seconds of the city: the player's car on the core's autopilot and two bots; where every car was at each tick. */
function recordRace() {
  const world = new World({ race: city, seed: 5, laps: 1, countdownTicks: 60 });
  world.addCar({ id: 0, name: 'Recorded' });
  world.addCar({ id: 1, bot: { skill: 0.9 } });
  world.addCar({ id: 2, bot: { skill: 0.6 } });
  const recorder = new ReplayRecorder(world, { checkpointInterval: 60 });
  const pilot = new Autopilot(city, { seed: 5 });
  const positions: Positions = new Map();
  const positionsNow = () => world.cars().map((c) => [...c.position] as [number, number, number]);
  positions.set(0, positionsNow());
  while (world.tick < ticks) {
    if (world.raceStatus().phase === 'racing') world.setInput(0, pilot.input(world.car(0)!, world.cars()));
    world.step();
    recorder.record();
    positions.set(world.tick, positionsNow());
  }
  return { replay: recorder.finish(), positions };
}

/** Drags the seek bar to a tick (the input event a drag fires) and lets a frame pass. */
function seekTo(page: Page, tick: number): Promise<ClientState> {
  return page.evaluate(async (to) => {
    const bar = document.querySelector<HTMLInputElement>('[data-action="replay-seek"]')!;
    bar.value = String(to);
    bar.dispatchEvent(new Event('input'));
    await new Promise((done) => requestAnimationFrame(done));
    return window.nvmc!.state();
  }, tick);
}

type Positions = Map<number, ClientState['cars'][number]['position'][]>;

describe('the replay viewer', () => {
  it('watches a race again, the cars as they were at every tick sought; refuses a broken file', async () => {
    const { page, errors } = await browser.open({
      width: 320,
      height: 180,
      query: { chapter: 3, paused: 1, bots: 2, laps: 1, autopilot: 1, countdown: 1 },
    });
    // The race on autopilot until the player is home; where every car was at the ticks passed.
    const seen: Positions = new Map();
    let state = await clientState(page);
    seen.set(
      state.tick,
      state.cars.map((c) => c.position),
    );
    for (let t = 5; t <= 240 && state.session.results === null; t += 5) {
      state = await page.evaluate((time) => window.nvmc!.setTime(time), t);
      seen.set(
        state.tick,
        state.cars.map((c) => c.position),
      );
    }
    expect(state.session.results).not.toBeNull();
    const raceTicks = state.tick;
    await page.click('button[data-action=watch-replay]');
    await page.waitForFunction(() => window.nvmc!.state().ui?.screen === 'replay', undefined, waits);
    state = await clientState(page);
    // It starts from the grid, paused as the page is.
    expect(state.ui!.replay).toMatchObject({
      tick: 0,
      ticks: raceTicks,
      speed: 1,
      paused: true,
      following: 0,
    });
    // Back to the grid, into the race, back again, forward to the end: always the race as it was.
    for (const tick of [0, 1800, 300, 2400, raceTicks, 600]) {
      state = await seekTo(page, tick);
      expect(state.tick).toBe(tick);
      expect(state.cars.map((c) => c.position)).toEqual(seen.get(tick));
      expect(state.ui!.replay!.recordedHash).not.toBeNull();
      expect(state.ui!.replay!.hash).toBe(state.ui!.replay!.recordedHash);
    }
    expect(seen.get(1800)![0]).not.toEqual(seen.get(0)![0]);
    expect(state.ui!.replay!.mismatchTick).toBeNull();

    // Save replay: the file the page offers (its blob, caught as the download link is made) verifies
    // in Node, every checkpoint's world hash equal to the browser's.
    const saved = await page.evaluate(async () => {
      const made = URL.createObjectURL;
      let blob: Blob | null = null;
      URL.createObjectURL = (object: Blob | MediaSource) => {
        blob = object as Blob;
        return made.call(URL, object);
      };
      document.querySelector<HTMLButtonElement>('button[data-action="replay-save"]')!.click();
      URL.createObjectURL = made;
      return Array.from(new Uint8Array(await (blob as unknown as Blob).arrayBuffer()));
    });
    const verdict = verifyReplay(city, decodeReplay(Uint8Array.from(saved)));
    expect(verdict).toMatchObject({ ok: true });
    expect(verdict.checked).toBeGreaterThan(raceTicks / 60 - 2);

    // The car picker and the speed: the cameras (and state().car) follow the car picked.
    state = await page.evaluate(async () => {
      const picker = document.querySelector<HTMLSelectElement>('[data-action="replay-car"]')!;
      picker.value = '2';
      picker.dispatchEvent(new Event('change'));
      const speed = document.querySelector<HTMLSelectElement>('[data-action="replay-speed"]')!;
      speed.value = '4';
      speed.dispatchEvent(new Event('change'));
      await new Promise((done) => requestAnimationFrame(done));
      return window.nvmc!.state();
    });
    expect(state.ui!.replay).toMatchObject({ following: 2, speed: 4 });
    expect(state.car.position).toEqual(seen.get(600)![2]);
    // Play: the clock runs on from where it was (how far depends on the frames; only that it moves).
    await page.click('[data-action="replay-play"]');
    await page.waitForFunction(() => window.nvmc!.state().ui!.replay!.tick > 600, undefined, waits);
    await page.click('[data-action="replay-play"]');
    expect((await clientState(page)).ui!.replay!.paused).toBe(true);

    // A replay recorded in Node, from the viewer's Open…: the recorded race, its cars where they were.
    const { replay, positions } = recordRace();
    const bytes = encodeReplay(replay);
    await page.setInputFiles('#nvmc-replay input[type="file"]', {
      name: 'recorded.nvrp',
      mimeType: 'application/octet-stream',
      buffer: Buffer.from(bytes),
    });
    await page.waitForFunction((n) => window.nvmc!.state().ui?.replay?.ticks === n, ticks, waits);
    state = await clientState(page);
    expect(state.ui!.screen).toBe('replay');
    expect(state.ui!.replay).toMatchObject({ tick: 0, ticks, speed: 1, following: 0 });
    expect(state.ui!.replay!.recordedHash).toBe(replay.checkpoints[0].hash);
    expect(state.cars.map((c) => c.name)).toEqual(replay.cars.map((c) => c.name));
    for (const tick of [420, 130, 540, 600, 0, 361]) {
      state = await seekTo(page, tick);
      expect(state.tick).toBe(tick);
      const recorded = positions.get(tick)!;
      expect(state.cars.map((c) => c.position)).toEqual(recorded);
      expect(state.ui!.replay!.recordedHash).toBe(
        replay.checkpoints.find((c) => c.tick === tick)?.hash ?? null,
      );
      // The browser's world at that tick is Node's to the bit.
      if (state.ui!.replay!.recordedHash !== null)
        expect(state.ui!.replay!.hash).toBe(state.ui!.replay!.recordedHash);
    }
    expect(positions.get(420)![0]).not.toEqual(positions.get(0)![0]);
    expect((await clientState(page)).ui!.replay!.mismatchTick).toBeNull();
    expect(errors).toEqual([]);

    // A corrupt file from the viewer's Open…: the start screen says which file, what and where.
    const corrupt = Uint8Array.from(bytes);
    corrupt[40] ^= 0xff;
    await page.setInputFiles('#nvmc-replay input[type="file"]', {
      name: 'broken.nvrp',
      mimeType: 'application/octet-stream',
      buffer: Buffer.from(corrupt),
    });
    await page.waitForFunction(() => window.nvmc!.state().ui!.screen === 'start', undefined, waits);
    expect(await page.textContent('.start-problem')).toBe(
      `broken.nvrp: replay: byte ${bytes.length - 4}: checksum mismatch: the file is corrupt`,
    );
  });
});
