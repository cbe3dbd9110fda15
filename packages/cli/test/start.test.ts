import { spawn, spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';

const nvmc = new URL('../bin/nvmc.js', import.meta.url).pathname;

describe('nvmc start arguments', () => {
  it('rejects a port that is not a number with usage and exit 2', () => {
    const result = spawnSync(process.execPath, [nvmc, 'start', '--port', 'eighty'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('--port: "eighty" is not a port number');
    expect(result.stderr).toContain('Usage: nvmc');
  });

  it('rejects an unknown option', () => {
    const result = spawnSync(process.execPath, [nvmc, 'start', '--colour'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
  });

  it('rejects a bad --workers, --redis without --public-url, and workers with --redis', () => {
    const run = (...args: string[]) =>
      spawnSync(process.execPath, [nvmc, 'start', ...args], { encoding: 'utf8' });
    const zero = run('--workers', '0');
    expect(zero.status).toBe(2);
    expect(zero.stderr).toContain('--workers: "0" is not an integer in [1, 64]');
    const alone = run('--redis', 'redis://127.0.0.1:6379');
    expect(alone.status).toBe(2);
    expect(alone.stderr).toContain('--redis needs --public-url');
    const both = run('--workers', '2', '--redis', 'redis://127.0.0.1:6379', '--public-url', 'ws://a:1/ws');
    expect(both.status).toBe(2);
    expect(both.stderr).toContain('--workers 2 with --redis');
  });

  it('rejects an unknown command', () => {
    const result = spawnSync(process.execPath, [nvmc, 'fly'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('unknown command "fly"');
  });

  it('runs as an executable: its shebang starts Node with the server flags', () => {
    const result = spawnSync(nvmc, ['fly'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('unknown command "fly"');
  });
});

describe('nvmc start', () => {
  it('serves on a free port: /healthz answers, the client is served, SIGTERM stops it with 0', async () => {
    // --port 0: the system picks a free port, which the start line names. (The client is built
    // first if packages/client/dist has none: seconds, within the hang guard.)
    const child = spawn(
      process.execPath,
      [nvmc, 'start', '--port', '0', '--host', '127.0.0.1', '--bots', '0'],
      {
        stdio: ['ignore', 'pipe', 'pipe'],
      },
    );
    let out = '';
    let err = '';
    child.stdout.on('data', (chunk) => (out += chunk));
    child.stderr.on('data', (chunk) => (err += chunk));
    const exited = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
    try {
      const url = await new Promise<string>((resolve, reject) => {
        const look = () => {
          const found = /EnvyMyCar is running at (http:\/\/\S+\/)/.exec(out);
          if (found) resolve(found[1]);
        };
        child.stdout.on('data', look);
        look();
        void exited.then((code) =>
          reject(new Error(`nvmc start exited with ${code} before serving: ${err}`)),
        );
      });
      expect(url).toMatch(/^http:\/\/(localhost|127\.0\.0\.1):[1-9]\d*\/$/);
      // One line with the address on stdout (a build's notice, if any, went to stderr).
      expect(out.split('\n')[0]).toMatch(/^EnvyMyCar is running at /);
      const health = await (await fetch(new URL('/healthz', url))).json();
      // The v1 room ("Book race") opens with the server; nobody is connected yet.
      expect(health).toMatchObject({ ok: true, rooms: 1, clients: 0 });
      const page = await fetch(url);
      expect(page.status).toBe(200);
      expect(await page.text()).toMatch(/<html/i);
      child.kill('SIGTERM');
      expect(await exited).toBe(0);
      expect(out).toContain('SIGTERM: closing rooms and sockets');
    } finally {
      if (child.exitCode === null) child.kill('SIGKILL');
    }
  });
});
