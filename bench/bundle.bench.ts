/**
 * `npm run bench:bundle`: what the browser downloads before the client's first frame (issue 11, item 9).
 * Builds the client into a temporary folder, serves it with the game server, opens `?chapter=full` and
 * `?chapter=2` in headless Chromium, and counts the code and style files each page really requested
 * before its first frame (Resource Timing against the client's `nvmc:first-frame` mark:
 * tests/e2e/helpers/start-bundle.ts): the entry script, its static imports, the style sheet, and every
 * chunk an `import()` fetched before that frame. Prints one JSON line:
 *
 *   {"bench":"bundle","startChunkGzipBytes":…,"startChunkBytes":…,"totalGzipBytes":…,"totalBytes":…,
 *    "chunks":…,"startFiles":[…],"chapter2StartGzipBytes":…,"chapter2StartFiles":[…]}
 *
 * `startChunk…` is `?chapter=full`'s start (the issue's budget: ≤ 150 KB gzip); `total…` is every file of
 * `assets/`. Sizes are gzip level 9 of each file, as a server compressing on the fly would send them.
 */
import { mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createGameServer, racesDir } from '@nvmc/server';
import { launchChromium } from '../tests/e2e/helpers/browser';
import { type BundleSize, bundleSize, filesBeforeFirstFrame } from '../tests/e2e/helpers/start-bundle';

const clientDir = mkdtempSync(join(tmpdir(), 'nvmc-bench-bundle-'));
const { build } = await import('vite');
await build({
  configFile: fileURLToPath(new URL('../packages/client/vite.config.ts', import.meta.url)),
  // stdout carries only the JSON line.
  logLevel: 'error',
  build: { outDir: clientDir, emptyOutDir: true, sourcemap: false },
});
const server = await createGameServer({ port: 0, clientDir, racesDir });
const browser = await launchChromium();
try {
  /** The start of the client at this chapter, in a fresh page (a new context: nothing cached). */
  const startOf = async (chapter: string): Promise<BundleSize> => {
    const page = await browser.newPage({ viewport: { width: 640, height: 360 } });
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    const url = new URL(server.url);
    url.searchParams.set('chapter', chapter);
    await page.goto(url.href);
    try {
      await page.waitForFunction(() => window.nvmc !== undefined);
      await page.evaluate(() => window.nvmc!.ready);
    } catch (error) {
      throw new Error(`bench:bundle: ?chapter=${chapter} did not start: ${(error as Error).message}`);
    }
    const files = await filesBeforeFirstFrame(page);
    await page.close();
    if (errors.length > 0) throw new Error(`bench:bundle: ?chapter=${chapter}: ${errors.join('\n')}`);
    return bundleSize(clientDir, files);
  };
  const full = await startOf('full');
  const chapter2 = await startOf('2');
  const all = bundleSize(
    clientDir,
    readdirSync(join(clientDir, 'assets')).map((name) => `assets/${name}`),
  );
  console.log(
    JSON.stringify({
      bench: 'bundle',
      startChunkGzipBytes: full.gzipBytes,
      startChunkBytes: full.bytes,
      totalGzipBytes: all.gzipBytes,
      totalBytes: all.bytes,
      chunks: all.files.length,
      startFiles: full.files,
      chapter2StartGzipBytes: chapter2.gzipBytes,
      chapter2StartFiles: chapter2.files,
    }),
  );
} finally {
  await browser.close();
  await server.close();
  rmSync(clientDir, { recursive: true, force: true });
}
