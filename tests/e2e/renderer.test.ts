import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { dashboardTop } from '../../packages/client/src/render/cockpit-shape';
import { clientState, loseAndRestoreContext } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { decodePng } from './helpers/golden';

// The frame graph in the browser (docs/renderer.md): its targets and views in state(), programs compiled
// on first use, the inspector reading the real off-screen targets, and a context loss rebuilding them.
const size = { width: 640, height: 480 };
const waits = { timeout: 15_000 };
const browser = useBrowser({ timeoutMs: waits.timeout });

async function open(query: Record<string, string | number>): Promise<Page> {
  const opened = await browser.open({ ...size, query: { t: 5, paused: 1, ...query } });
  await opened.page.evaluate(() => {
    // The HUD would cover canvas pixels in nothing here (toDataURL), but keep it out of the way.
    const hud = document.getElementById('nvmc-hud');
    if (hud) hud.style.visibility = 'hidden';
  });
  return opened.page;
}

async function canvasImage(page: Page) {
  const url = await page.evaluate(() =>
    (document.getElementById('nvmc-canvas') as HTMLCanvasElement).toDataURL('image/png'),
  );
  return decodePng(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
}

const screen = {
  name: 'screen',
  width: 640,
  height: 360,
  formats: ['rgba8', 'depth24-stencil8'],
  kind: '2d',
  samples: 0,
};

describe('the renderer: frame graph, views, programs on first use', () => {
  it('?chapter=2 compiles one program and culls no view; the scene is drawn off-screen', async () => {
    const render = (await clientState(await open({ chapter: 2 }))).render;
    expect(render.programs).toEqual(['triangle']);
    expect(render.views).toEqual([]);
    expect(render.targets).toEqual([screen]);
  });

  it('reports the targets and the views of the frame, the camera view with its own counts', async () => {
    const render = (await clientState(await open({ chapter: 5 }))).render;
    expect(render.targets).toEqual([screen]);
    expect(render.views).toEqual([
      { name: 'camera', objectsDrawn: render.objectsDrawn, objectsCulled: render.objectsCulled },
    ]);
    expect(render.objectsDrawn).toBeGreaterThan(0);
    // Only what chapter 5 draws was compiled: no inspector, no one-draw-per-copy variant.
    expect([...render.programs].sort()).toEqual(
      ['cockpit', 'flat[DIRECTIONAL_LIGHT,INSTANCED]', 'windshield-band', 'wireframe[INSTANCED]'].sort(),
    );
  });

  it("shows the scene's depth from the off-screen target: black behind the cockpit, where the mask kept the scene out", async () => {
    const plain = (await clientState(await open({ chapter: 5 }))).render;
    const page = await open({ chapter: 5, inspector: 'depth' });
    const state = await clientState(page);
    // No depth drawn again: the same targets, the frame's own draws, one draw of the inspector's.
    expect(state.render.targets).toEqual([screen]);
    expect(state.render.drawCalls).toBe(plain.drawCalls);
    expect(state.render.inspectorDrawCalls).toBe(1);
    const image = await canvasImage(page);
    const { width, height } = state.canvas;
    const [w, h] = [Math.round(width / 3), Math.round(height / 3)];
    /** The picture's pixel showing the canvas point at NDC (x, y). */
    const pip = (x: number, y: number) =>
      image.pixel(
        width - 8 - w + Math.floor(((x + 1) / 2) * (w - 1)),
        height - 8 - h + Math.floor(((1 - y) / 2) * (h - 1)),
      );
    let behindCockpit = 0;
    let black = 0;
    const greys = new Set<number>();
    for (let i = 0; i <= 20; i++)
      for (let j = 0; j <= 20; j++) {
        const x = -0.95 + (1.9 * i) / 20;
        const y = -0.95 + (1.9 * j) / 20;
        const [r, g, b] = pip(x, y);
        expect(r).toBe(g);
        expect(g).toBe(b);
        if (y < dashboardTop(x) - 0.08) {
          behindCockpit++;
          if (r === 0) black++;
        } else if (y > dashboardTop(x) + 0.08 && y < 0.4 && Math.abs(x) < 0.5) greys.add(r);
      }
    expect(behindCockpit).toBeGreaterThan(50);
    expect(black).toBe(behindCockpit);
    // Through the windshield: the scene's depth, many shades.
    expect(greys.size).toBeGreaterThan(8);
  });

  it('rebuilds every target after a context loss and draws the same frame', async () => {
    const page = await open({ chapter: 5, inspector: 'stencil' });
    const before = await clientState(page);
    expect(before.render.targets.map((t) => t.name)).toEqual(['screen', 'inspector.mask']);
    const pixelsBefore = await canvasImage(page);
    expect(await loseAndRestoreContext(page)).toBe(true);
    const after = await clientState(page);
    expect(after.render.targets).toEqual(before.render.targets);
    const pixelsAfter = await canvasImage(page);
    let differing = 0;
    for (let y = 0; y < pixelsBefore.height; y++)
      for (let x = 0; x < pixelsBefore.width; x++)
        if (pixelsBefore.pixel(x, y).join() !== pixelsAfter.pixel(x, y).join()) differing++;
    expect(differing).toBe(0);
  });

  it('captions the picture: the buffer, its format and what the colours mean, or why it is empty', async () => {
    const depth = await open({ chapter: 5, inspector: 'depth' });
    const caption = (await clientState(depth)).render.inspectorCaption;
    expect(caption).toBe(
      'screen.depth (depth24-stencil8, 640×360): distance from the camera, linearised: near white, far black, nothing drawn black',
    );
    await expect.poll(() => depth.locator('#nvmc-inspector-caption').textContent()).toBe(caption);
    // Chapter 4 draws no cockpit: its stencil is empty by design, and nothing is drawn for it.
    const stencil = await open({ chapter: 4, inspector: 'stencil' });
    const state = await clientState(stencil);
    expect(state.render.inspectorCaption).toContain('screen.stencil: empty by design');
    expect(state.render.inspectorDrawCalls).toBe(0);
    expect(state.render.targets.map((t) => t.name)).toEqual(['screen']);
  });

  it('?frameClock=20 advances the race by three ticks an animation frame, however long the frame took', async () => {
    const page = await open({ chapter: 2, paused: 0, frameClock: 20 });
    const read = () =>
      page.evaluate(() => ({ frames: window.nvmc!.frames(), tick: window.nvmc!.state().tick }));
    const first = await read();
    await page.waitForFunction((from) => window.nvmc!.frames() >= from + 20, first.frames, waits);
    const last = await read();
    expect(last.frames - first.frames).toBeGreaterThanOrEqual(20);
    expect(last.tick - first.tick).toBe(3 * (last.frames - first.frames));
  });
});
