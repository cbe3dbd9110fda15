import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Page } from 'playwright-core';
import { firstFrameMark } from '../../../packages/client/src/test-hook';

/** Bytes of some files of a client build, raw and as gzip level 9 (a server compressing on the fly). */
export interface BundleSize {
  files: string[];
  bytes: number;
  gzipBytes: number;
}

/**
 * The client's code and style files (`assets/…` of the build: the entry, its static imports, and every
 * chunk an `import()` fetched) that the page requested before its first frame, in the order requested.
 * Read from the browser's Resource Timing entries against the client's `nvmc:first-frame` mark, so it is
 * what was really loaded, whatever the bundler's graph says. Race files and the page itself are not code.
 */
export function filesBeforeFirstFrame(page: Page): Promise<string[]> {
  return page.evaluate((mark) => {
    const [firstFrame] = performance.getEntriesByName(mark, 'mark');
    if (!firstFrame) throw new Error(`no "${mark}" performance mark: the client has not drawn a frame`);
    const base = new URL('.', window.location.href);
    const files: string[] = [];
    for (const entry of performance.getEntriesByType('resource')) {
      if (entry.startTime > firstFrame.startTime) continue;
      const url = new URL(entry.name);
      if (url.origin !== base.origin || !url.pathname.startsWith(base.pathname)) continue;
      const file = url.pathname.slice(base.pathname.length);
      if (/^assets\/.+\.(js|css)$/.test(file) && !files.includes(file)) files.push(file);
    }
    return files;
  }, firstFrameMark);
}

/** The size of these files of the build in `clientDir`. */
export function bundleSize(clientDir: string, files: readonly string[]): BundleSize {
  let bytes = 0;
  let gzipBytes = 0;
  for (const file of files) {
    const content = readFileSync(join(clientDir, file));
    bytes += content.length;
    gzipBytes += gzipSync(content, { level: 9 }).length;
  }
  return { files: [...files], bytes, gzipBytes };
}
