import { describe, expect, it } from 'vitest';
import { useBrowser } from './helpers/browser-session';
import { testClientDir } from './helpers/client-build';
import { bundleSize, filesBeforeFirstFrame } from './helpers/start-bundle';

// The start bundle (issue 11, item 9): the code and style the browser requested before the client's
// first frame, measured from the page's own Resource Timing (helpers/start-bundle.ts), in bytes, not
// time. bench/bundle.bench.ts prints the same figures; bench/RESULTS.md records them.
const budgetGzipBytes = 150 * 1024;

const browser = useBrowser({ timeoutMs: 30_000 });

describe('the start bundle', () => {
  it('of ?chapter=full is at most 150 KB gzip; the settings panel (lil-gui) and the physics (planck.js) load after the first frame', async () => {
    const { page } = await browser.open({ width: 640, height: 360, query: { chapter: 'full' } });
    const start = bundleSize(testClientDir, await filesBeforeFirstFrame(page));
    expect(start.files.some((file) => file.endsWith('.css'))).toBe(true);
    expect(start.gzipBytes, `start files: ${start.files.join(', ')}`).toBeLessThanOrEqual(budgetGzipBytes);
    // The panel's chunk comes after the first frame: in the page's requests, not in its start.
    await page.locator('.lil-gui.lil-root > .lil-title').waitFor();
    const requested = await page.evaluate(() =>
      performance.getEntriesByType('resource').map((entry) => new URL(entry.name).pathname),
    );
    const panelChunk = requested.find((path) => /\/assets\/settings-panel-[^/]+\.js$/.test(path));
    expect(panelChunk).toBeDefined();
    expect(start.files.some((file) => panelChunk!.endsWith(file))).toBe(false);
    // planck.js (a third of the start before) is its own chunk, fetched after the grid is drawn; once
    // window.nvmc.ready has resolved it is there and the race runs.
    await page.evaluate(() => window.nvmc!.ready);
    const afterReady = await page.evaluate(() =>
      performance.getEntriesByType('resource').map((entry) => new URL(entry.name).pathname),
    );
    const physicsChunk = afterReady.find((path) => /\/assets\/planck-[^/]+\.js$/.test(path));
    expect(physicsChunk, afterReady.join(', ')).toBeDefined();
    expect(start.files.some((file) => physicsChunk!.endsWith(file))).toBe(false);
    const tickBefore = await page.evaluate(() => window.nvmc!.state().tick);
    await page.waitForFunction((before) => window.nvmc!.state().tick > before, tickBefore);
  });

  it("of ?chapter=2 holds the triangle's pass and none of the passes of chapters 3–5", async () => {
    const passChunk = (files: string[], name: string) =>
      files.some((file) => new RegExp(`^assets/${name}-[^/]+\\.js$`).test(file));
    const { page } = await browser.open({ width: 640, height: 360, query: { chapter: 2 } });
    const start = await filesBeforeFirstFrame(page);
    expect(passChunk(start, 'triangle-pass'), start.join(', ')).toBe(true);
    for (const name of [
      'flat-pass',
      'lit-pass',
      'tone-map-pass',
      'wireframe-pass',
      'cockpit-pass',
      'cockpit-mask-pass',
    ])
      expect(passChunk(start, name), `${name} in ${start.join(', ')}`).toBe(false);
    // And the other way round: the full preset (lit, chapter 6) does not download chapter 2's triangle.
    const full = await browser.open({ width: 640, height: 360, query: { chapter: 'full' } });
    const fullStart = await filesBeforeFirstFrame(full.page);
    expect(passChunk(fullStart, 'lit-pass'), fullStart.join(', ')).toBe(true);
    expect(passChunk(fullStart, 'tone-map-pass'), fullStart.join(', ')).toBe(true);
    expect(passChunk(fullStart, 'triangle-pass'), fullStart.join(', ')).toBe(false);
  });
});
