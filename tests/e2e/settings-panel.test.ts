import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';

// The settings panel (packages/client/src/settings/settings-panel.ts) driven as a learner drives it:
// several changes in a row, changes after a camera key, and a page opened on a URL with settings in it.
// Each change is checked where it matters: the settings the client draws with (`state()`), the frame
// it drew (its draw calls), and the URL. A paused race at t = 5 s, so only the settings change a frame.
const size = { width: 480, height: 360 };
const fixedTime = { t: 5, paused: 1 };
const waits = { timeout: 15_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

async function open(query: Record<string, string | number>): Promise<Page> {
  const opened = await browser.open({ ...size, query: { ...fixedTime, ...query } });
  // The panel starts folded to its title bar: unfold it.
  await opened.page.locator('.lil-gui.lil-root > .lil-title').click();
  return opened.page;
}

function checkbox(page: Page, label: string) {
  return page.locator('.lil-controller', { hasText: label }).locator('input[type=checkbox]');
}

function select(page: Page, label: string) {
  return page.locator('.lil-controller', { hasText: label }).locator('select');
}

/**
 * Runs `change`, waits for the frame the paused client draws because of it, and returns the state of a
 * frame certainly drawn after it: setTime at the same time draws one at once (a camera's glide draws
 * every frame, so the first frame counted may have started before the change).
 */
async function afterChange(page: Page, change: () => Promise<unknown>): Promise<ClientState> {
  const frames = await page.evaluate(() => window.nvmc!.frames());
  await change();
  await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
  return page.evaluate((t) => window.nvmc!.setTime(t), fixedTime.t);
}

function urlParam(page: Page, name: string): string | null {
  return new URL(page.url()).searchParams.get(name);
}

/** The panel's controls show exactly the settings the client draws with. */
async function expectPanelShows(page: Page, state: ClientState): Promise<void> {
  expect(await checkbox(page, 'Wireframe').isChecked()).toBe(state.settings.wireframe);
  expect(await checkbox(page, 'Directional shade').isChecked()).toBe(state.settings.directionalLight);
  expect(await checkbox(page, 'Trees and lamps').isChecked()).toBe(state.settings.treesAndLamps);
  expect(await select(page, 'Camera').inputValue()).toBe(state.settings.camera);
}

describe('the settings panel', () => {
  it('takes every change of several in a row: the frame, the URL and state() follow each', async () => {
    const page = await open({ chapter: 4, camera: 'top' });
    const start = await clientState(page);
    expect(start.settings).toMatchObject({ wireframe: true, treesAndLamps: true, directionalLight: true });

    const noWireframe = await afterChange(page, () => checkbox(page, 'Wireframe').click());
    expect(noWireframe.settings.wireframe).toBe(false);
    expect(noWireframe.render.drawCalls).toBeLessThan(start.render.drawCalls);
    expect(urlParam(page, 'wireframe')).toBe('0');

    // The second change is the one that used to be lost.
    const noTrees = await afterChange(page, () => checkbox(page, 'Trees and lamps').click());
    expect(noTrees.settings).toMatchObject({ wireframe: false, treesAndLamps: false });
    expect(noTrees.render.drawCalls).toBeLessThan(noWireframe.render.drawCalls);
    expect(urlParam(page, 'treesAndLamps')).toBe('0');
    expect(urlParam(page, 'wireframe')).toBe('0');

    const unshaded = await afterChange(page, () => checkbox(page, 'Directional shade').click());
    expect(unshaded.settings).toMatchObject({
      wireframe: false,
      treesAndLamps: false,
      directionalLight: false,
    });
    expect(urlParam(page, 'directionalLight')).toBe('0');

    // Back on: the frame is the first one's again, and the URL no longer carries what the preset has.
    const wireframeAgain = await afterChange(page, () => checkbox(page, 'Wireframe').click());
    expect(wireframeAgain.settings.wireframe).toBe(true);
    expect(wireframeAgain.render.drawCalls).toBeGreaterThan(unshaded.render.drawCalls);
    expect(urlParam(page, 'wireframe')).toBeNull();
    const treesAgain = await afterChange(page, () => checkbox(page, 'Trees and lamps').click());
    expect(treesAgain.render.drawCalls).toBe(start.render.drawCalls);
    expect(urlParam(page, 'treesAndLamps')).toBeNull();

    const chase = await afterChange(page, () => select(page, 'Camera').selectOption('chase'));
    expect(chase.settings.camera).toBe('chase');
    expect(chase.render.camera).toBe('chase');
    expect(urlParam(page, 'camera')).toBeNull();
    await expectPanelShows(page, chase);
  });

  it('shows the camera a number key chose, and still takes changes after it', async () => {
    const page = await open({ chapter: 4, camera: 'top' });
    await page.locator('#nvmc-canvas').focus();
    const photographer = await afterChange(page, () => page.keyboard.press('Digit3'));
    expect(photographer.settings.camera).toBe('photographer');
    expect(urlParam(page, 'camera')).toBe('photographer');
    await expectPanelShows(page, photographer);

    const noWireframe = await afterChange(page, () => checkbox(page, 'Wireframe').click());
    expect(noWireframe.settings).toMatchObject({ camera: 'photographer', wireframe: false });
    expect(noWireframe.render.drawCalls).toBeLessThan(photographer.render.drawCalls);
    expect(urlParam(page, 'wireframe')).toBe('0');
    expect(urlParam(page, 'camera')).toBe('photographer');

    // A camera chosen in the panel after the key, then another key: each shown, each in use.
    const top = await afterChange(page, () => select(page, 'Camera').selectOption('top'));
    expect(top.settings).toMatchObject({ camera: 'top', wireframe: false });
    expect(top.render.camera).toBe('top');
    await page.locator('#nvmc-canvas').focus();
    const observer = await afterChange(page, () => page.keyboard.press('Digit4'));
    expect(observer.settings.camera).toBe('observer');
    await expectPanelShows(page, observer);
    const trees = await afterChange(page, () => checkbox(page, 'Trees and lamps').click());
    expect(trees.settings).toMatchObject({ camera: 'observer', wireframe: false, treesAndLamps: false });
  });

  it('shows the settings of the URL it was opened with, and takes changes on top of them', async () => {
    const page = await open({ chapter: 4, camera: 'top' });
    const url = new URL(page.url());
    url.searchParams.set('wireframe', '0');
    url.searchParams.set('camera', 'chase');
    await page.goto(url.href);
    await page.evaluate(() => window.nvmc!.ready);
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    const opened = await clientState(page);
    expect(opened.settings).toMatchObject({ chapter: '4', wireframe: false, camera: 'chase' });
    await expectPanelShows(page, opened);

    const wireframe = await afterChange(page, () => checkbox(page, 'Wireframe').click());
    expect(wireframe.settings).toMatchObject({ wireframe: true, camera: 'chase' });
    expect(wireframe.render.drawCalls).toBeGreaterThan(opened.render.drawCalls);
    expect(urlParam(page, 'wireframe')).toBeNull();
    const shade = await afterChange(page, () => checkbox(page, 'Directional shade').click());
    expect(shade.settings).toMatchObject({ wireframe: true, camera: 'chase', directionalLight: false });
    expect(urlParam(page, 'directionalLight')).toBe('0');
    await expectPanelShows(page, shade);
  });

  it("loads another chapter's preset and takes changes in it", async () => {
    const page = await open({ chapter: 4, camera: 'top', wireframe: 0 });
    const five = await afterChange(page, () => select(page, 'Book chapter').selectOption('5'));
    // The chapter's preset, not the old chapter's changes.
    expect(five.settings).toMatchObject({ chapter: '5', camera: 'driver', wireframe: true, cockpit: true });
    expect(urlParam(page, 'chapter')).toBe('5');
    expect(urlParam(page, 'wireframe')).toBeNull();
    const noCockpit = await afterChange(page, () => checkbox(page, 'Cockpit').click());
    expect(noCockpit.settings).toMatchObject({ chapter: '5', cockpit: false });
    expect(urlParam(page, 'cockpit')).toBe('0');
    const noWireframe = await afterChange(page, () => checkbox(page, 'Wireframe').click());
    expect(noWireframe.settings).toMatchObject({ chapter: '5', cockpit: false, wireframe: false });
    expect(urlParam(page, 'wireframe')).toBe('0');
  });

  it('is remembered by the browser for a visit whose URL names no setting; a URL naming one wins', async () => {
    const page = await open({ chapter: 4, camera: 'top' });
    const noWireframe = await afterChange(page, () => checkbox(page, 'Wireframe').click());
    expect(noWireframe.settings.wireframe).toBe(false);
    // The same browser, a link with no setting in it (only the fixed time): where the player left off.
    const bare = new URL(page.url());
    for (const name of ['chapter', 'camera', 'wireframe']) bare.searchParams.delete(name);
    await page.goto(bare.href);
    await page.evaluate(() => window.nvmc!.ready);
    const back = await clientState(page);
    expect(back.settings).toMatchObject({ chapter: '4', camera: 'top', wireframe: false });
    expect(back.render.drawCalls).toBe(noWireframe.render.drawCalls);
    expect(urlParam(page, 'wireframe')).toBe('0');
    // A shared link naming a setting is shown as it says: chapter 3's preset, wireframe on.
    const shared = new URL(bare.href);
    shared.searchParams.set('chapter', '3');
    await page.goto(shared.href);
    await page.evaluate(() => window.nvmc!.ready);
    expect((await clientState(page)).settings).toMatchObject({ chapter: '3', wireframe: true });
  });
});
