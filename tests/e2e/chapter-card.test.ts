import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { presets } from '../../packages/client/src/settings/presets';
import { settingsShownIn, specOf } from '../../packages/client/src/settings/settings';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { leanPicture } from './helpers/lean-picture';

// The chapter card (packages/client/src/ui/chapter-card.ts): what the preset on screen is, shown the
// first time a preset is opened, C to hide and show it. 480×360: the canvas is 480×240 above the log.
const size = { width: 480, height: 360 };
const waits = { timeout: 15_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

function card(page: Page) {
  return page.locator('#nvmc-chapter-card');
}

async function cardText(page: Page): Promise<string> {
  return (await card(page).textContent()) ?? '';
}

describe('the chapter card', () => {
  it("shows the preset's title, book client, sections, keys, switches and files on first load", async () => {
    const { page } = await browser.open({ ...size, query: { chapter: 4, camera: 'top', t: 5, paused: 1 } });
    expect(await card(page).isVisible()).toBe(true);
    const text = await cardText(page);
    const preset = presets['4'];
    expect(text).toContain(`Chapter 4: ${preset.title}`);
    expect(await card(page).locator('[data-row="book-client"]').textContent()).toBe(
      `Book client: ${preset.bookClients}`,
    );
    for (const section of preset.sections) expect(text).toContain(section);
    for (const path of preset.sources) expect(text).toContain(path);
    // Every switch of the chapter with its one-line help.
    const switches = card(page).locator('[data-list="switches"]');
    for (const name of settingsShownIn('4')) {
      expect(await switches.textContent()).toContain(specOf(name).label);
      expect(await switches.textContent()).toContain(specOf(name).help);
    }
    // The keys the source alone used to tell: the observer's T and the photographer's L.
    const keys = (await card(page).locator('[data-list="keys"]').textContent()) ?? '';
    expect(keys).toMatch(/T.*observer.*trackball/);
    expect(keys).toMatch(/L \/ U.*photographer.*lock the view onto the car/);
    // Over the log panel, not the picture.
    const cardBox = await card(page).boundingBox();
    const canvasBox = await page.locator('#nvmc-canvas').boundingBox();
    expect(cardBox!.y).toBeGreaterThanOrEqual(canvasBox!.y + canvasBox!.height - 1);
  });

  it('C hides and shows it, the × hides it, and the client still takes its keys', async () => {
    const { page } = await browser.open({ ...size, query: { chapter: 3, t: 5, paused: 1 } });
    expect(await card(page).isVisible()).toBe(true);
    await page.locator('#nvmc-canvas').focus();
    await page.keyboard.press('c');
    expect(await card(page).isVisible()).toBe(false);
    await page.keyboard.press('c');
    expect(await card(page).isVisible()).toBe(true);
    expect(await cardText(page)).toContain(presets['3'].title);
    await card(page).getByRole('button', { name: 'Hide the chapter card' }).click();
    expect(await card(page).isVisible()).toBe(false);
    // The HUD key still works next to the card's.
    const hud = page.locator('#nvmc-hud');
    const hudShown = await hud.isVisible();
    await page.keyboard.press('h');
    expect(await hud.isVisible()).toBe(!hudShown);
  });

  it('opens by itself only the first time a preset is shown, and follows a chapter change', async () => {
    const { page } = await browser.open({ ...size, query: { chapter: 4, t: 5, paused: 1 } });
    expect(await card(page).isVisible()).toBe(true);
    await page.reload();
    await page.evaluate(() => window.nvmc!.ready);
    expect(await card(page).isVisible()).toBe(false);
    await page.keyboard.press('c');
    expect(await cardText(page)).toContain(presets['4'].title);
    await page.keyboard.press('c');
    expect(await card(page).isVisible()).toBe(false);

    // Chapter 5 from the panel: its card, open because it is new to this browser.
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    await page.locator('.lil-controller', { hasText: 'Book chapter' }).locator('select').selectOption('5');
    await expect.poll(async () => (await clientState(page)).settings.chapter).toBe('5');
    expect(await card(page).isVisible()).toBe(true);
    const text = await cardText(page);
    expect(text).toContain(`Chapter 5: ${presets['5'].title}`);
    expect(text).toContain('Cockpit');
    expect(text).not.toContain(presets['4'].title);
  });

  it('stays closed over the game (full) on a first visit, and C shows its card', async () => {
    const { page } = await browser.open({
      ...size,
      query: { chapter: 'full', ...leanPicture, t: 5, paused: 1 },
    });
    expect(await card(page).isVisible()).toBe(false);
    await page.locator('#nvmc-canvas').focus();
    await page.keyboard.press('c');
    expect(await card(page).isVisible()).toBe(true);
    expect(await cardText(page)).toContain(`All chapters: ${presets.full.title}`);
  });
});
