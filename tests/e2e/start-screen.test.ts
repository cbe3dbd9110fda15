import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { decodePng } from './helpers/golden';
import { leanPicture } from './helpers/lean-picture';

// The start screen (issue 18 item 1): a page opened with no parameters shows it over a live race;
// Race now jumps into a race with a countdown; a race file is validated as `nvmc validate` does.
// The URL names no setting; the browser remembers the game's picture less chapters 7–9 (what this test
// reads does not depend on them, and on SwiftShader they double every frame of the attract mode).
const size = { width: 640, height: 480, rememberedSettings: leanPicture };
const waits = { timeout: 60_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

/** Drops a file with this text on the page, as a drag from the desktop does. */
async function dropFile(page: import('playwright-core').Page, name: string, text: string) {
  await page.evaluate(
    ([fileName, content]) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([content], fileName, { type: 'application/json' }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, cancelable: true }));
    },
    [name, text] as const,
  );
}

/** Pixels of the canvas in the picked magenta's hue, lit or shaded: red and blue well over green. */
async function magentaPixels(page: import('playwright-core').Page): Promise<number> {
  const image = decodePng(await canvasPng(page));
  let count = 0;
  for (let y = 0; y < image.height; y++)
    for (let x = 0; x < image.width; x++) {
      const [r, g, b] = image.pixel(x, y);
      if (r > 60 && b > 60 && g < 0.5 * Math.min(r, b)) count++;
    }
  return count;
}

describe('the start screen', () => {
  it('shows over the live race with no URL parameters; Race now starts a race with a countdown', async () => {
    const { page } = await browser.open({ ...size });
    const start = await clientState(page);
    expect(start.ui).toMatchObject({ screen: 'start', autopilot: true });
    expect(await page.locator('#nvmc-start').isVisible()).toBe(true);
    // Attract mode: the race runs behind the screen (its clock moves on its own).
    await page.waitForFunction((tick) => window.nvmc!.state().tick > tick + 30, start.tick, waits);
    await page.locator('#nvmc-start label', { hasText: 'Your name' }).locator('input').fill('Ada');
    await page
      .locator('#nvmc-start label', { hasText: 'Your name' })
      .locator('input')
      .dispatchEvent('change');
    await page.locator('#nvmc-start label', { hasText: 'Laps' }).locator('input').fill('1');
    await page.locator('#nvmc-start label', { hasText: 'Bots' }).locator('input').fill('2');
    await page.locator('#nvmc-start label', { hasText: 'Bot skill' }).locator('select').selectOption('hard');
    // A colour no car or building of the city wears: the player's car is painted in it.
    const colour = page.locator('#nvmc-start label', { hasText: 'Car colour' }).locator('input');
    await colour.fill('#ff00ff');
    await colour.dispatchEvent('change');
    // The Online part asks the server that served the page for its rooms. The tests' server has no
    // multiplayer (tests/integration/lobby.test.ts lists a real one's): the lobby says so, names the
    // address, and Race now still races locally.
    await page.waitForFunction(() => window.nvmc!.state().ui!.lobby?.status === 'offline', undefined, waits);
    const { host } = new URL(page.url());
    expect((await clientState(page)).ui!.lobby).toMatchObject({ rooms: [], pingMs: null });
    expect((await clientState(page)).ui!.lobby!.problem).toContain(`ws://${host}/ws`);
    expect(await page.locator('#nvmc-lobby button[data-action=create-room]').isDisabled()).toBe(true);
    await page.locator('button[data-action=race-now]').click();
    await page.waitForURL(/laps=1/, waits);
    expect(new URL(page.url()).searchParams.get('botSkill')).toBe('1');
    await page.evaluate(() => window.nvmc!.ready);
    const race = await clientState(page);
    expect(race.ui).toMatchObject({ screen: 'race', autopilot: false });
    expect(race.session.laps).toBe(1);
    expect(race.cars).toHaveLength(3);
    // The name was remembered: the standings carry it.
    expect(race.cars.find((car) => car.id === race.session.playerCarId)!.name).toBe('Ada');
    await page.waitForFunction(() => window.nvmc!.state().ui!.countdown !== null, undefined, waits);
    expect(['3', '2', '1', 'GO']).toContain((await clientState(page)).ui!.countdown);
    // The colour was remembered too: the car on the grid, seen by the chase camera, is magenta (the
    // model's own paint is red, the bots' yellow and blue).
    expect(await magentaPixels(page)).toBeGreaterThan(500);
  });

  it("refuses a broken race file with the validator's message, and races a good one dropped on the page", async () => {
    const { page } = await browser.open({ ...size });
    await dropFile(page, 'broken.json', '{"format": "nvmc-race/2", "name": 5}');
    const problem = page.locator('#nvmc-start .start-problem');
    await expect.poll(() => problem.textContent(), waits).toMatch(/^error: broken\.json: /);
    expect((await clientState(page)).ui!.screen).toBe('start');
    const countryside = readFileSync(new URL('../../races/countryside.json', import.meta.url), 'utf8');
    await dropFile(page, 'countryside.json', countryside);
    await page.waitForFunction(() => window.nvmc!.state().ui!.screen === 'race', undefined, waits);
    const state = await clientState(page);
    expect(state.race.id).toBe('countryside');
    expect(state.tick).toBeLessThan(60);
  });
});
