import { join } from 'node:path';
import { beforeEach, describe, expect, it, vi } from 'vitest';

// What `nvmc start` does before serving: build the browser client with Vite unless a build is
// there. The file system's answer and Vite are replaced here (a real build takes seconds and writes
// packages/client/dist, which a developer may be serving); the decision and the call are real.
const fs = vi.hoisted(() => ({ built: new Set<string>() }));
const vite = vi.hoisted(() => ({
  build: vi.fn(async (_config: { configFile: string; logLevel: string }) => {}),
}));
vi.mock('node:fs', async (original) => ({
  ...(await original<typeof import('node:fs')>()),
  existsSync: (path: string) => fs.built.has(path),
}));
vi.mock('vite', () => ({ build: vite.build }));

const { ensureClientBuilt } = await import('@nvmc/server');
const { clientDist, clientRoot } = await import('../../server/src/paths');

describe('ensureClientBuilt', () => {
  beforeEach(() => {
    fs.built.clear();
    vite.build.mockClear();
  });

  it('builds the client with its Vite config when there is no build, and says so', async () => {
    const lines: string[] = [];
    expect(await ensureClientBuilt({ log: (line) => lines.push(line) })).toBe(clientDist);
    expect(vite.build).toHaveBeenCalledTimes(1);
    expect(vite.build).toHaveBeenCalledWith({
      configFile: join(clientRoot, 'vite.config.ts'),
      logLevel: 'warn',
    });
    expect(lines).toEqual(['building the client (vite)…']);
  });

  it('keeps a build that is there (dist/index.html) and logs nothing', async () => {
    fs.built.add(join(clientDist, 'index.html'));
    const log = vi.fn();
    expect(await ensureClientBuilt({ log })).toBe(clientDist);
    expect(vite.build).not.toHaveBeenCalled();
    expect(log).not.toHaveBeenCalled();
  });

  it('does not take a dist folder without index.html for a build', async () => {
    fs.built.add(clientDist);
    await ensureClientBuilt();
    expect(vite.build).toHaveBeenCalledTimes(1);
  });

  it('rebuilds over an existing build when forced (nvmc start --rebuild)', async () => {
    fs.built.add(join(clientDist, 'index.html'));
    await ensureClientBuilt({ force: true });
    expect(vite.build).toHaveBeenCalledTimes(1);
  });

  it('passes a failed build on instead of serving nothing', async () => {
    vite.build.mockRejectedValueOnce(new Error('syntax error in main.ts'));
    await expect(ensureClientBuilt()).rejects.toThrow('syntax error in main.ts');
  });
});
