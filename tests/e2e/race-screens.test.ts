import { describe, expect, it } from 'vitest';
import { formatRaceTime } from '../../packages/core/src/sim/rules/race-figures';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { leanPicture } from './helpers/lean-picture';

// The player's screens (issue 18): the race HUD's countdown and minimap, the autopilot, the results.
// Paused races moved by setTime (fixed ticks), so nothing depends on the wall clock.
const size = { width: 640, height: 400 };
const waits = { timeout: 60_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

describe("the player's race screens", () => {
  it('counts down 3-2-1-GO from the race ticks, with the minimap and the position over the race', async () => {
    const { page } = await browser.open({ ...size, query: { ...leanPicture, paused: 1, bots: 2 } });
    const start = await clientState(page);
    expect(start.ui).toMatchObject({ screen: 'race', countdown: '3', minimap: true, autopilot: false });
    const calls: (string | null)[] = [];
    for (const t of [1.5, 2.5, 3.5, 5]) {
      await page.evaluate((time) => window.nvmc!.setTime(time), t);
      calls.push((await clientState(page)).ui!.countdown);
    }
    expect(calls).toEqual(['2', '1', 'GO', null]);
    expect(await page.locator('.race-hud-position').textContent()).toMatch(/^P[1-3]\/3$/);
    expect(await page.locator('.race-hud-laps').textContent()).toBe('Lap 1/3');
    expect(await page.locator('.race-hud-minimap').isVisible()).toBe(true);
  });

  it('a one-lap race on autopilot reaches the results screen with the player lap time', async () => {
    const { page } = await browser.open({
      ...size,
      query: { ...leanPicture, paused: 1, bots: 1, laps: 1, autopilot: 1 },
    });
    expect((await clientState(page)).ui).toMatchObject({ screen: 'race', autopilot: true });
    // Raced a few simulated seconds at a time (the autopilot decides every tick) until the player is home.
    let state = await clientState(page);
    for (let t = 10; t <= 240 && state.session.results === null; t += 10)
      state = await page.evaluate((time) => window.nvmc!.setTime(time), t);
    const results = state.session.results;
    expect(results).not.toBeNull();
    const mine = results!.find((s) => s.carId === state.session.playerCarId)!;
    expect(mine).toMatchObject({ name: 'You', finished: true, dnf: false });
    expect(mine.lapTicks).toHaveLength(1);
    expect(state.ui!.screen).toBe('results');
    const screen = page.locator('#nvmc-results');
    expect(await screen.isVisible()).toBe(true);
    const row = await screen.locator('tr.results-player').textContent();
    expect(row).toContain('You');
    expect(row).toContain(formatRaceTime(mine.totalTicks));
    expect(row).toContain(formatRaceTime(mine.bestLapTicks));
    // Race again: a new race from the grid, the results gone.
    await screen.locator('button[data-action=race-again]').click();
    // The screens follow the session on the next animation frame after it changed.
    await page.waitForFunction(
      () => window.nvmc!.state().session.results === null && window.nvmc!.state().ui?.screen === 'race',
      undefined,
      waits,
    );
    const again = await clientState(page);
    expect(again.ui!.screen).toBe('race');
    expect(again.tick).toBeLessThan(state.tick);
  });
});
