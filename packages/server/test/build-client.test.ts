import { mkdirSync, mkdtempSync, rmSync, utimesSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { clientBuildOutdated, clientSourcePaths } from '../src/build-client';

// `npm start` rebuilds the client when a source is newer than the build (a learner's new client is
// served without --rebuild). Files get explicit times, so no test waits on the clock.
const folders: string[] = [];

function folder(): string {
  const path = mkdtempSync(join(tmpdir(), 'nvmc-build-'));
  folders.push(path);
  return path;
}

function file(path: string, seconds: number): void {
  mkdirSync(join(path, '..'), { recursive: true });
  writeFileSync(path, 'x');
  utimesSync(path, seconds, seconds);
}

afterEach(() => {
  for (const path of folders.splice(0)) rmSync(path, { recursive: true, force: true });
});

describe('whether the client build is out of date', () => {
  it('is when there is no build, and a dist folder without index.html is none', () => {
    const root = folder();
    file(join(root, 'src', 'main.ts'), 1000);
    expect(clientBuildOutdated(join(root, 'dist'), [join(root, 'src')])).toMatch(/^no build in /);
    file(join(root, 'dist', 'assets', 'main.js'), 2000);
    expect(clientBuildOutdated(join(root, 'dist'), [join(root, 'src')])).toMatch(/^no build in /);
  });

  it('is when a source file, however deep, is newer than the build, and names it', () => {
    const root = folder();
    file(join(root, 'dist', 'index.html'), 2000);
    file(join(root, 'src', 'main.ts'), 1000);
    file(join(root, 'src', 'book-clients', 'my-client.ts'), 1000);
    const sources = [join(root, 'src'), join(root, 'index.html'), join(root, 'missing')];
    expect(clientBuildOutdated(join(root, 'dist'), sources)).toBeNull();
    file(join(root, 'src', 'book-clients', 'my-client.ts'), 3000);
    expect(clientBuildOutdated(join(root, 'dist'), sources)).toContain(
      'my-client.ts changed since the last build',
    );
    // A newer build makes it current again.
    file(join(root, 'dist', 'index.html'), 4000);
    expect(clientBuildOutdated(join(root, 'dist'), sources)).toBeNull();
  });

  it("watches the client's, the scene's and the core's sources", () => {
    expect(clientSourcePaths).toEqual(
      expect.arrayContaining(['packages/client/src', 'packages/scene/src', 'packages/core/src']),
    );
  });
});
