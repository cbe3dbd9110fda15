import { describe, expect, it } from 'vitest';
import { engineTone, idleHz } from '../../packages/client/src/audio/engine-tone';
import { defaultArcadeSpec } from '../../packages/core/src/sim/car-spec';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { leanPicture } from './helpers/lean-picture';

// The sound (issue 18, item 6): no audio before a user gesture, a running context after a key press,
// the player's engine frequency read back from the audio graph (the oscillator's AudioParam). A paused
// race moved by setTime: the car's speed is fixed while the parameter settles on its target, and the
// waits are conditions on the graph (a generous timeout only catches a hang).
const waits = { timeout: 30_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

describe('the sound', () => {
  it('starts on a key press, follows the engine with speed and rivals in 3D, and M mutes', async () => {
    const { page } = await browser.open({
      width: 320,
      height: 180,
      query: { ...leanPicture, paused: 1, bots: 2, autopilot: 1 },
    });
    // The game's extras chunk arrives just after the first frame; no context before a gesture.
    await page.waitForFunction(() => window.nvmc!.state().ui?.audio !== undefined, undefined, waits);
    expect((await clientState(page)).ui).toMatchObject({ audio: 'off', sound: null });
    // The start screen (hidden: the URL jumps into the race) carries the volume and the mute.
    expect(await page.locator('#nvmc-start input[data-control=volume]').count()).toBe(1);
    expect(await page.locator('#nvmc-start input[data-control=mute]').count()).toBe(1);

    await page.keyboard.press('KeyX');
    await page.waitForFunction(() => window.nvmc!.state().ui?.audio === 'running', undefined, waits);
    const engineHz = () => page.evaluate(() => window.nvmc!.state().ui!.sound!.engineHz);
    /** Waits for the graph's engine to settle within 0.5 Hz of what the car's speed gives. */
    const settlesAt = async (hz: number) => {
      await page.waitForFunction(
        (target) => Math.abs(window.nvmc!.state().ui!.sound!.engineHz - target) < 0.5,
        hz,
        waits,
      );
      return engineHz();
    };
    const expectedHz = (speedKmh: number) =>
      engineTone(speedKmh / 3.6, 1, defaultArcadeSpec.engineCutoffSpeed).frequencyHz;

    // On the grid during the countdown: the engine idles.
    const grid = await clientState(page);
    expect(grid.car.speedKmh).toBe(0);
    const idle = await settlesAt(expectedHz(0));
    expect(idle).toBeCloseTo(idleHz, 0);
    // The rivals' engines join the graph at its first animation frame (the idle engine's pitch is there
    // from the start, so the settle above may come first): wait for the two of them.
    await page.waitForFunction(() => window.nvmc!.state().ui!.sound!.rivals === 2, undefined, waits);

    // Raced by the autopilot to a few seconds after the start: faster car, higher engine.
    const racing = await page.evaluate(() => window.nvmc!.setTime(7));
    expect(racing.car.speedKmh).toBeGreaterThan(30);
    const moving = await settlesAt(expectedHz(racing.car.speedKmh));
    expect(moving).toBeGreaterThan(idle + 20);
    const sound = (await clientState(page)).ui!.sound!;
    expect(sound.beeps).toBeGreaterThanOrEqual(1);

    // M mutes (the context suspended) and unmutes; the choice is remembered.
    await page.keyboard.press('KeyM');
    await page.waitForFunction(() => window.nvmc!.state().ui?.audio === 'suspended', undefined, waits);
    expect((await clientState(page)).ui!.sound!.muted).toBe(true);
    expect(await page.evaluate(() => localStorage.getItem('nvmc:sound'))).toContain('"muted":true');
    await page.keyboard.press('KeyM');
    await page.waitForFunction(() => window.nvmc!.state().ui?.audio === 'running', undefined, waits);
  });
});
