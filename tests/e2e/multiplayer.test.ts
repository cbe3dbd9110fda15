import { fileURLToPath } from 'node:url';
import { World } from '@nvmc/core';
import { createGameServer, createLogger, type GameServer, racesDir } from '@nvmc/server';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { clientState, launchChromium, openClient } from './helpers/browser';
import { leanPicture } from './helpers/lean-picture';

// The client global-setup.ts built; this file serves it from its own server with rooms (/ws).
const clientDir = fileURLToPath(new URL('./__output__/client/', import.meta.url));

/** Only to catch a hang: a wait not met in this long (on a loaded machine too) has failed. */
const hang = { timeout: 30_000 };

let browser: Browser;
/**
 * When the server stalled (a loaded machine): ticks its room loop dropped, and ticks it ran late (it
 * catches up to 10 ticks without dropping any, then sends the snapshots in a burst) — stalls of the
 * world itself, not of the netcode. `at` is epoch milliseconds (`performance.timeOrigin +
 * performance.now()`), the clock the page's frame times are put on too, so a frame can be matched
 * with a stall before it.
 */
const serverStalls: { at: number; what: string }[] = [];
const epochNow = () => performance.timeOrigin + performance.now();
/** A room tick this long after the room's last one is a stall (3 ticks of 16.7 ms). */
const lateTickMs = 50;
const lastTickAt = new Map<number, number>();
let server: GameServer;
const pages: Page[] = [];

beforeAll(async () => {
  browser = await launchChromium();
  server = await createGameServer({
    port: 0,
    clientDir,
    racesDir,
    multiplayer: {
      racesDir,
      log: createLogger({
        sink: (line) => {
          const entry = JSON.parse(line) as { event: string; ticks?: number };
          if (entry.event === 'room.dropped_ticks')
            serverStalls.push({ at: epochNow(), what: `${entry.ticks ?? 0} ticks dropped` });
        },
      }),
      onRoomTick: (room) => {
        const at = epochNow();
        const last = lastTickAt.get(room);
        if (last !== undefined && at - last > lateTickMs)
          serverStalls.push({ at, what: `a tick ${(at - last).toFixed(0)} ms after the last` });
        lastTickAt.set(room, at);
      },
      bots: 0,
      // A half-second countdown, and no walls: a car on full throttle runs free and smooth, so any
      // unevenness in how the other page shows it comes from the netcode, not from a crash.
      createWorld: ({ race, seed, laps, carModel }) =>
        new World({ race, seed, laps, carModel, countdownTicks: 30, contacts: false }),
    },
  });
});

afterAll(async () => {
  await Promise.all(pages.map((page) => page.close()));
  await browser?.close();
  await server?.close();
});

async function open(query: Record<string, string | number>) {
  const { page, errors } = await openClient(browser, server.url, {
    width: 320,
    height: 200,
    query: { ...leanPicture, ...query },
  });
  pages.push(page);
  return { page, errors };
}

/** Waits until the page plays on the server, racing, with `cars` cars in its room. */
async function waitRacing(page: Page, cars: number) {
  await page.waitForFunction(
    (n) => {
      const s = window.nvmc!.state();
      return s.session.kind === 'remote' && s.session.phase === 'racing' && s.cars.length === n;
    },
    cars,
    hang,
  );
}

/**
 * The shown position of car `id` at every animation frame, with the frame's timestamp in epoch
 * milliseconds (the app's callback runs first in each frame, so `state()` is what that frame drew), until at least `frames`
 * frames show it and it has moved `metres` from the first: counted frames and distance, not a time.
 * Fails after `maxFrames` frames (a hang bound).
 */
function recordCar(
  page: Page,
  id: number,
  { frames, metres, maxFrames = 3000 }: { frames: number; metres: number; maxFrames?: number },
): Promise<[number, number, number, number][]> {
  return page.evaluate(
    ({ id, frames, metres, maxFrames }) =>
      new Promise<[number, number, number, number][]>((done, failed) => {
        const samples: [number, number, number, number][] = [];
        let seenFrames = 0;
        const frame = (t: number) => {
          seenFrames++;
          const car = window.nvmc!.state().cars.find((c) => c.id === id);
          if (car) samples.push([performance.timeOrigin + t, ...car.position]);
          const [, x0, y0, z0] = samples[0] ?? [0, 0, 0, 0];
          const moved = car
            ? Math.hypot(car.position[0] - x0, car.position[1] - y0, car.position[2] - z0)
            : 0;
          if (samples.length >= frames && moved >= metres) done(samples);
          else if (seenFrames >= maxFrames)
            failed(
              new Error(
                `car ${id}: ${samples.length} frames, moved ${moved.toFixed(1)} m in ${seenFrames} frames`,
              ),
            );
          else requestAnimationFrame(frame);
        };
        requestAnimationFrame(frame);
      }),
    { id, frames, metres, maxFrames },
  );
}

/**
 * How far each frame's step strays from a steady motion: the step minus the car's velocity (from the
 * frames around it) times the frame's duration. A car drawn at constant speed strays by nothing; a
 * snapshot shown as it arrives, or a correction snapped, shows as a jump.
 */
function frameJumps(samples: [number, number, number, number][], k = 3): { frame: number; jump: number }[] {
  const jumps: { frame: number; jump: number }[] = [];
  for (let i = k + 1; i < samples.length - k; i++) {
    const [t0, ...p0] = samples[i - 1];
    const [t1, ...p1] = samples[i];
    const [ta, ...pa] = samples[i - 1 - k];
    const [tb, ...pb] = samples[i + k];
    const dt = t1 - t0;
    const jump = [0, 1, 2].map((j) => p1[j] - p0[j] - ((pb[j] - pa[j]) / (tb - ta)) * dt);
    jumps.push({ frame: i, jump: Math.hypot(...jump) });
  }
  return jumps;
}

/** A frame of the page longer than this is a stall of the page (it draws at 60 Hz when it can). */
const pageStallMs = 100;
/**
 * After the server stalls its snapshots come late, then in a burst, and the client's tick
 * estimate takes a second or so to follow (session/server-tick-clock.ts), shown in slow motion.
 */
const serverStallShadowMs = 1500;

/**
 * Whether the machine rather than the netcode disturbed the motion around frame `i` (the frames
 * frameJumps reads): a long frame of the page, or ticks the server dropped shortly before.
 */
function disturbed(samples: [number, number, number, number][], i: number, k = 3): boolean {
  for (let j = Math.max(1, i - 1 - k); j <= Math.min(samples.length - 1, i + k); j++)
    if (samples[j][0] - samples[j - 1][0] > pageStallMs) return true;
  const t = samples[i][0];
  return serverStalls.some((stall) => stall.at > t - serverStallShadowMs && stall.at < t + pageStallMs);
}

function distance(samples: [number, number, number, number][]): number {
  const [, ...first] = samples[0];
  const [, ...last] = samples[samples.length - 1];
  return Math.hypot(...first.map((v, i) => v - last[i]));
}

describe('two players in one room (protocol v2, prediction and interpolation)', () => {
  it('each drives and sees the other move smoothly, with 50 ms latency and 5 % jitter on one of them', async (context) => {
    // Ann starts on the server (?server=1); Bob starts locally and switches without reloading,
    // through a simulated network of 50 ms ± 5 % each way (?netsim=50,5).
    const ann = await open({ server: 1 });
    await waitRacing(ann.page, 1);
    const annState = await clientState(ann.page);
    const roomId = await ann.page.evaluate(() => window.nvmc!.roomId());
    const bob = await open({ netsim: '50,5', countdown: 0 });
    expect((await clientState(bob.page)).session.kind).toBe('local');
    const switched = await bob.page.evaluate((room) => window.nvmc!.connect('same', room), roomId);
    expect(switched.session.kind).toBe('remote');
    await waitRacing(bob.page, 2);
    await waitRacing(ann.page, 2);
    const annId = annState.session.playerCarId;
    const bobId = (await clientState(bob.page)).session.playerCarId;
    expect(bobId).not.toBe(annId);

    // Ann drives; Bob's page records how it shows Ann's car, frame by frame, over 90 frames and 15 m
    // at least. Smooth wherever the machine let it be: frames next to a stall of the page, or after
    // the server stalled, are set aside. Of the rest, half step with the car's own motion to within
    // 5 cm (snapshots shown as they arrive, 20 a second, jump in most frames); a stall the filter
    // cannot see (a late timer or message in the page) may still jolt a few.
    await ann.page.keyboard.down('w');
    await ann.page.waitForFunction(() => window.nvmc!.state().car.speedKmh > 50, undefined, hang);
    const seen = await recordCar(bob.page, annId, { frames: 90, metres: 15 });
    await ann.page.keyboard.up('w');
    expect(seen.length).toBeGreaterThanOrEqual(90);
    expect(distance(seen)).toBeGreaterThanOrEqual(15);
    const jumps = frameJumps(seen);
    const undisturbed = jumps.filter(({ frame }) => !disturbed(seen, frame)).map(({ jump }) => jump);
    const shown = `frame jumps (m): ${jumps.map(({ jump }) => jump.toFixed(3)).join(' ')}; undisturbed: ${undisturbed.length}; server stalls: ${JSON.stringify(serverStalls)}`;

    // Both pages report their network figures (the rates are counted in the session's unit test);
    // Bob's round trip holds the simulated 50 ms each way, which load can only lengthen.
    const annNet = (await clientState(ann.page)).net!;
    expect(annNet.snapshotsPerSecond).toBeGreaterThan(0);
    const bobNet = (await clientState(bob.page)).net!;
    expect(bobNet.rttMs).toBeGreaterThan(90);

    // Bob drives; Ann sees him move.
    const bobBefore = (await clientState(ann.page)).cars.find((c) => c.id === bobId)!.position;
    await bob.page.keyboard.down('w');
    await bob.page.waitForFunction(() => window.nvmc!.state().car.speedKmh > 30, undefined, hang);
    await bob.page.keyboard.up('w');
    await ann.page.waitForFunction(
      ([id, before]) => {
        const car = window.nvmc!.state().cars.find((c) => c.id === id);
        return car !== undefined && Math.hypot(car.position[0] - before[0], car.position[2] - before[2]) > 3;
      },
      [bobId, bobBefore] as const,
      hang,
    );

    // And back to a local race, without reloading.
    const local = await bob.page.evaluate(() => window.nvmc!.playLocal());
    expect(local.session.kind).toBe('local');
    expect(ann.errors).toEqual([]);
    expect(bob.errors).toEqual([]);

    // Last, the smoothness. A machine so loaded that the server stalls all through the recording
    // (ticks late every few hundred milliseconds) leaves no frame to judge it by: the test then says
    // so by skipping (the rest of it has run), rather than failing on the machine or passing blind.
    if (undisturbed.length < 10)
      context.skip(
        `smoothness not judged: only ${undisturbed.length} frames undisturbed by stalls; ${shown}`,
      );
    const median = [...undisturbed].sort((a, b) => a - b)[Math.floor(undisturbed.length / 2)];
    expect(median, shown).toBeLessThan(0.05);
  });
});

describe('controls on a touch screen', () => {
  it('shows touch buttons that drive the car, two at once', async () => {
    const page = await browser.newPage({
      viewport: { width: 320, height: 200 },
      hasTouch: true,
      isMobile: true,
    });
    pages.push(page);
    await page.goto(`${server.url}?countdown=0&bots=0`);
    await page.waitForFunction(() => window.nvmc !== undefined);
    await page.evaluate(() => window.nvmc!.ready);
    const gas = page.locator('#nvmc-touch [data-control=accelerate]');
    const right = page.locator('#nvmc-touch [data-control=steerRight]');
    expect(await page.locator('#nvmc-touch button').count()).toBe(4);
    await gas.dispatchEvent('pointerdown', { pointerId: 11, isPrimary: true });
    await right.dispatchEvent('pointerdown', { pointerId: 12 });
    await page.waitForFunction(() => {
      const input = window.nvmc!.state().input;
      return input.throttle === 1 && input.steer === 1;
    });
    await gas.dispatchEvent('pointerup', { pointerId: 11 });
    await page.waitForFunction(() => window.nvmc!.state().input.throttle === 0);
    expect((await clientState(page)).input.steer).toBe(1);
    await right.dispatchEvent('pointercancel', { pointerId: 12 });
    await page.waitForFunction(() => window.nvmc!.state().input.steer === 0);
    expect((await clientState(page)).car.speedKmh).toBeGreaterThan(1);
  });
});
