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
  it('of ?chapter=full is at most 150 KB gzip; the settings panel (lil-gui) loads after the first frame', async () => {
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
  });
});
