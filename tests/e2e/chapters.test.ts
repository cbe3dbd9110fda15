import { describe, expect, it } from 'vitest';
import { cockpitColor, dashboardTop } from '../../packages/client/src/render/cockpit-shape';
import { canvasPng, clientState, loseAndRestoreContext } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { compareImages, decodePng, exactTolerance, expectGolden, readPng } from './helpers/golden';
import { chapterViews, type GoldenView } from './helpers/golden-views';

// The book's clients, one preset each (docs/chapters.md), on a 640×360 canvas (the page's log panel
// takes the 120 pixels below it; chapter 8 at night on 320×180) at a fixed time of a paused race (helpers/golden-views.ts).
const size = { width: 640, height: 480 };
const fixedTime = { t: 5, paused: 1 };
/** Only to catch a hang: a wait that is not met in this long has failed. */
const waits = { timeout: 30_000 };

const browser = useBrowser({ timeoutMs: waits.timeout });

async function open(query: Record<string, string | number>) {
  const opened = await browser.open({ ...size, query: { ...fixedTime, ...query } });
  return opened.page;
}

async function openView(view: GoldenView) {
  const opened = await browser.open({ width: view.width, height: view.height, query: view.query });
  return opened.page;
}

/** The pixel of the canvas at normalised device coordinates (x, y), as [r, g, b, a] bytes. */
function pixelAtNdc(image: ReturnType<typeof decodePng>, x: number, y: number): number[] {
  const px = Math.min(image.width - 1, Math.floor(((x + 1) / 2) * image.width));
  const py = Math.min(image.height - 1, Math.floor(((1 - y) / 2) * image.height));
  return image.pixel(px, py);
}

/** The frame's passes without the inspector's picture-in-picture, which runs last in every frame. */
function scenePasses(passes: string[]): string[] {
  return passes.filter((name) => name !== 'inspector');
}

describe("the book's clients, one chapter preset each", () => {
  // Two of the views are drawn twice, in two pages, to see SwiftShader draw the same frame byte for byte
  // (the tolerance then holds its run-to-run differences: there are none so far): the unlit chapter 4 and
  // the game, which has every pass of the lit path. The others are drawn once (suite time).
  const drawnTwice = new Set(['chapter-4', 'chapter-full']);
  for (const view of chapterViews) {
    const twice = drawnTwice.has(view.name);
    it(`${view.name} matches its golden image${twice ? ', drawn twice' : ''}`, async () => {
      const first = await openView(view);
      const state = await clientState(first);
      expect(state.settings.chapter).toBe(view.query.chapter);
      expect(state.canvas).toEqual(view.canvas ?? { width: 640, height: 360 });
      const once = await canvasPng(first);
      expectGolden(view.name, once);
      if (!twice) return;
      const again = await canvasPng(await openView(view));
      expectGolden(view.name, again);
      expect(compareImages(readPng(once), readPng(again), exactTolerance).failures).toEqual([]);
    });
  }

  it('switches cameras with the number keys, and the URL follows', async () => {
    const page = await open({ chapter: 4, cameraTransitionSeconds: 0 });
    const seen = new Map<string, string>();
    const names = ['top', 'chase', 'photographer', 'observer', 'driver', 'front'];
    for (let k = 0; k < names.length; k++) {
      const frames = await page.evaluate(() => window.nvmc!.frames());
      await page.keyboard.press(`Digit${k + 1}`);
      await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
      const state = await clientState(page);
      expect(state.render.camera).toBe(names[k]);
      expect(state.settings.camera).toBe(names[k]);
      seen.set(names[k], state.camera.view.map((v) => v.toFixed(3)).join());
      // Square pixels whatever the camera: a unit across the screen is as many pixels as a unit up it.
      const [sx, sy] = [state.camera.projection[0], state.camera.projection[5]];
      expect((sx * state.canvas.width) / (sy * state.canvas.height)).toBeCloseTo(1, 6);
    }
    // Six different views of the race.
    expect(new Set(seen.values()).size).toBe(names.length);
    expect(new URL(page.url()).searchParams.get('camera')).toBe('front');
  });

  it('prints the frame graph in the log with ?frameGraph=1', async () => {
    const page = await open({ chapter: 5, frameGraph: 1 });
    const log = page.locator('#nvmc-log');
    await expect
      .poll(() => log.textContent(), waits)
      .toContain('1. cockpit-mask: reads nothing; writes screen.stencil');
    expect(await log.textContent()).toContain('4. cockpit: reads screen.stencil; writes screen.color');
  });

  it('explains a bad chapter or setting in the URL on the page', async () => {
    const opened = await browser.open({
      ...size,
      query: { chapter: 99, wireframe: 'maybe' },
      waitReady: false,
    });
    const failure = await opened.page.evaluate(() =>
      window.nvmc!.ready.then(
        () => 'started',
        (e: Error) => e.message,
      ),
    );
    expect(failure).toContain('settings: ?chapter="99" is not one of 2, 3, 4, 5, 6, 7');
    expect(failure).toContain('settings: ?wireframe="maybe"');
    const overlay = opened.page.locator('#nvmc-error');
    await expect.poll(() => overlay.getAttribute('data-kind')).toBe('url');
  });

  it('the full preset opens with chapters 6–9 drawn, no wireframe edges or log panel; ` shows the log', async () => {
    const page = await open({});
    const game = await clientState(page);
    expect(game.settings).toMatchObject({
      chapter: 'full',
      wireframe: false,
      logPanel: false,
      textures: true,
    });
    // Sun shadows (8), the textured lit scene (6, 7), billboard trees (9), the sky (7), tone mapping
    // (6), the lens flares and the speedometer (9).
    expect(scenePasses(game.render.passes)).toEqual([
      'shadowMap',
      'lit',
      'billboard-trees',
      'sky',
      'tone-map',
      'lens-flare',
      'speedometer',
    ]);
    expect(await page.locator('#nvmc-log').isVisible()).toBe(false);
    expect(game.canvas).toEqual({ width: 640, height: 480 });
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await page.locator('#nvmc-canvas').focus();
    await page.keyboard.press('Backquote');
    await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
    expect(await page.locator('#nvmc-log').isVisible()).toBe(true);
    const withLog = await clientState(page);
    expect(withLog.settings.logPanel).toBe(true);
    expect(withLog.canvas).toEqual({ width: 640, height: 360 });
    expect(new URL(page.url()).searchParams.get('logPanel')).toBe('1');
  });

  it('a switch turned off in the settings panel changes the frame and the URL', async () => {
    const page = await open({ chapter: 4 });
    expect(scenePasses((await clientState(page)).render.passes)).toEqual(['flat', 'wireframe']);
    // The panel starts folded: open it, then untick Wireframe.
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    const frames = await page.evaluate(() => window.nvmc!.frames());
    await page.locator('.lil-controller', { hasText: 'Wireframe' }).locator('input[type=checkbox]').click();
    await page.waitForFunction((n) => window.nvmc!.frames() > n, frames, waits);
    const state = await clientState(page);
    expect(state.settings.wireframe).toBe(false);
    expect(scenePasses(state.render.passes)).toEqual(['flat']);
    expect(new URL(page.url()).searchParams.get('wireframe')).toBe('0');
  });

  it('flies the observer with W, and W drives the car only once the camera does not take it', async () => {
    const page = await open({ chapter: 4, camera: 'observer', countdown: 0, paused: 0 });
    const viewBefore = (await clientState(page)).camera.view;
    await page.keyboard.down('KeyW');
    // However slowly the frames come: the camera flies, and the car gets no throttle from the key.
    await page.waitForFunction(
      (before) => window.nvmc!.state().camera.view.some((v, i) => v !== before[i]),
      viewBefore,
      waits,
    );
    const flown = await clientState(page);
    await page.keyboard.up('KeyW');
    expect(flown.input.throttle).toBe(0);
    expect(flown.car.speedKmh).toBeLessThan(0.5);
    await page.keyboard.press('Digit2');
    await page.keyboard.down('KeyW');
    await page.waitForFunction(() => window.nvmc!.state().input.throttle === 1, undefined, waits);
    await page.waitForFunction(() => window.nvmc!.state().car.speedKmh > 2, undefined, waits);
    await page.keyboard.up('KeyW');
  });

  it('draws at the device pixel ratio, capped at 2, with the aspect of the window', async () => {
    const opened = await browser.open({
      width: 300,
      height: 250,
      deviceScaleFactor: 3,
      query: { ...fixedTime, chapter: 4 },
    });
    const state = await clientState(opened.page);
    // 300 × 130 CSS pixels of canvas (the log panel takes 120) at a ratio of 3 capped to 2.
    expect(state.canvas).toEqual({ width: 600, height: 260 });
    const [sx, sy] = [state.camera.projection[0], state.camera.projection[5]];
    expect(sy / sx).toBeCloseTo(600 / 260, 6);
  });

  it("masks the cockpit in the driver's view with the stencil buffer", async () => {
    const page = await open({ chapter: 5 });
    const state = await clientState(page);
    expect(scenePasses(state.render.passes)).toEqual(['cockpit-mask', 'flat', 'wireframe', 'cockpit']);
    const withCockpit = decodePng(await canvasPng(page));
    const bare = await open({ chapter: 5, cockpit: 0 });
    expect(scenePasses((await clientState(bare)).render.passes)).toEqual(['flat', 'wireframe']);
    const without = decodePng(await canvasPng(bare));
    const cockpit = cockpitColor.map((c) => Math.round(c * 255));
    let masked = 0;
    let maskedExpected = 0;
    let throughGlass = 0;
    let glassExpected = 0;
    // Sample a grid: below the dashboard's edge is cockpit colour; the open windshield below its tinted
    // band and away from the pillars shows exactly the scene the bare view shows.
    for (let i = 0; i <= 40; i++)
      for (let j = 0; j <= 40; j++) {
        const x = -0.98 + (1.96 * i) / 40;
        const y = -0.98 + (1.96 * j) / 40;
        const a = pixelAtNdc(withCockpit, x, y);
        const b = pixelAtNdc(without, x, y);
        if (y < dashboardTop(x) - 0.03) {
          maskedExpected++;
          if (a.slice(0, 3).every((v, c) => Math.abs(v - cockpit[c]) <= 1)) masked++;
        } else if (y > dashboardTop(x) + 0.03 && y < 0.45 && Math.abs(x) < 0.6) {
          glassExpected++;
          if (a.join() === b.join()) throughGlass++;
        }
      }
    expect(maskedExpected).toBeGreaterThan(200);
    expect(masked).toBe(maskedExpected);
    expect(glassExpected).toBeGreaterThan(200);
    expect(throughGlass).toBe(glassExpected);
    // The tinted band: darker than the bare view at the top of the windshield.
    const band = pixelAtNdc(withCockpit, 0, 0.78);
    const sky = pixelAtNdc(without, 0, 0.78);
    expect(band.slice(0, 3).join()).not.toBe(sky.slice(0, 3).join());
  });

  it('draws the same chapter-4 frame after losing and restoring the WebGL context', async () => {
    const page = await open({ chapter: 4 });
    const before = await canvasPng(page);
    expect(await loseAndRestoreContext(page)).toBe(true);
    const after = await canvasPng(page);
    // Every program, buffer and texture rebuilt: not one byte of the frame may change.
    expect(compareImages(readPng(before), readPng(after), exactTolerance).failures).toEqual([]);
    expectGolden('chapter-4', after);
  });

  it('draws the whole default race at chapter 4 in at most 60 draw calls, thanks to instancing', async () => {
    const page = await open({ chapter: 4, camera: 'top' });
    const instanced = (await clientState(page)).render;
    expect(instanced.objectsCulled).toBe(0); // the top view sees everything
    expect(instanced.drawCalls).toBeLessThanOrEqual(60);
    const oneByOne = (await clientState(await open({ chapter: 4, camera: 'top', instancing: 0 }))).render;
    // The same objects and triangles, one call per copy: the counter counts what was drawn.
    expect(oneByOne.objectsDrawn).toBe(instanced.objectsDrawn);
    expect(oneByOne.triangles).toBe(instanced.triangles);
    expect(oneByOne.drawCalls).toBeGreaterThan(instanced.drawCalls * 5);
  });

  it('culls what the chase camera does not see and counts it', async () => {
    const page = await open({ chapter: 5, camera: 'chase' });
    const culled = (await clientState(page)).render;
    const all = (await clientState(await open({ chapter: 5, camera: 'chase', frustumCulling: 0 }))).render;
    expect(culled.objectsCulled).toBeGreaterThan(0);
    expect(culled.objectsDrawn + culled.objectsCulled).toBe(all.objectsDrawn);
    expect(culled.triangles).toBeLessThan(all.triangles);
  });
});
