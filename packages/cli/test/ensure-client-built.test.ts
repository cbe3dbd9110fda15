import { join } from 'node:path';
import { beforeEach, describe, expect, it, vi } from 'vitest';

// What `nvmc start` does before serving: build the browser client with Vite when there is no build
// or a client source is newer than it (the rule itself, on real files, is in
// packages/server/test/build-client.test.ts). The file system and Vite are replaced here (a real
// build takes seconds and writes packages/client/dist, which a developer may be serving); the
// decision, the paths it watches and the call are real. The fake file system holds files only, each
// with its modification time; a folder is there when a file is under it.
const fs = vi.hoisted(() => ({ files: new Map<string, number>() }));
const vite = vi.hoisted(() => ({
  build: vi.fn(async (_config: { configFile: string; logLevel: string }) => {}),
}));
vi.mock('node:fs', async (original) => {
  const real = await original<typeof import('node:fs')>();
  const { sep } = await import('node:path');
  const isFolder = (path: string) => [...fs.files.keys()].some((file) => file.startsWith(path + sep));
  const known = (path: string) => fs.files.has(path) || isFolder(path);
  return {
    ...real,
    existsSync: known,
    statSync: ((path: string, ...rest: never[]) =>
      known(path)
        ? { isDirectory: () => isFolder(path), mtimeMs: fs.files.get(path) ?? 0 }
        : real.statSync(path, ...rest)) as typeof real.statSync,
    readdirSync: ((path: string, ...rest: never[]) =>
      isFolder(path)
        ? [
            ...new Set(
              [...fs.files.keys()]
                .filter((file) => file.startsWith(path + sep))
                .map((file) => file.slice(path.length + 1).split(sep)[0]),
            ),
          ]
        : real.readdirSync(path, ...rest)) as typeof real.readdirSync,
  };
});
vi.mock('vite', () => ({ build: vite.build }));

const { ensureClientBuilt } = await import('@nvmc/server');
const { clientDist, clientRoot, repoRoot } = await import('../../server/src/paths');

const builtAt = (ms: number) => fs.files.set(join(clientDist, 'index.html'), ms);
const source = (path: string, ms: number) => fs.files.set(join(repoRoot, path), ms);

describe('ensureClientBuilt', () => {
  beforeEach(() => {
    fs.files.clear();
    vite.build.mockClear();
    source('packages/client/src/main.ts', 1000);
    source('packages/core/src/world.ts', 1000);
  });

  it('builds the client with its Vite config when there is no build, and says why', async () => {
    const lines: string[] = [];
    expect(await ensureClientBuilt({ log: (line) => lines.push(line) })).toBe(clientDist);
    expect(vite.build).toHaveBeenCalledTimes(1);
    expect(vite.build).toHaveBeenCalledWith({
      configFile: join(clientRoot, 'vite.config.ts'),
      // Quiet (nvmc start prints one line): the bundler's warnings are not shown, its errors are.
      logLevel: 'error',
    });
    expect(lines).toEqual([`building the client (vite): no build in ${clientDist}…`]);
  });

  it('keeps a build newer than every source and logs nothing', async () => {
    builtAt(2000);
    const log = vi.fn();
    expect(await ensureClientBuilt({ log })).toBe(clientDist);
    expect(vite.build).not.toHaveBeenCalled();
    expect(log).not.toHaveBeenCalled();
  });

  it('rebuilds when a client, scene or core source is newer than the build, and names it', async () => {
    builtAt(2000);
    for (const path of [
      'packages/client/src/book-clients/my-client.ts',
      'packages/scene/src/camera.ts',
      'packages/core/src/world.ts',
    ]) {
      vite.build.mockClear();
      source(path, 3000);
      const lines: string[] = [];
      await ensureClientBuilt({ log: (line) => lines.push(line) });
      expect(vite.build).toHaveBeenCalledTimes(1);
      expect(lines).toEqual([`building the client (vite): ${path} changed since the last build…`]);
      source(path, 1000);
    }
  });

  it('ignores a newer file outside the client sources (a server file, a test)', async () => {
    builtAt(2000);
    source('packages/server/src/multiplayer.ts', 3000);
    source('packages/client/test/loop.test.ts', 3000);
    await ensureClientBuilt();
    expect(vite.build).not.toHaveBeenCalled();
  });

  it('rebuilds over a current build when forced (nvmc start --rebuild)', async () => {
    builtAt(2000);
    const lines: string[] = [];
    await ensureClientBuilt({ force: true, log: (line) => lines.push(line) });
    expect(vite.build).toHaveBeenCalledTimes(1);
    expect(lines).toEqual(['building the client (vite): --rebuild…']);
  });

  it('passes a failed build on instead of serving nothing', async () => {
    vite.build.mockRejectedValueOnce(new Error('syntax error in main.ts'));
    await expect(ensureClientBuilt()).rejects.toThrow('syntax error in main.ts');
  });
});
