import { type ChildProcess, spawn } from 'node:child_process';
import { once } from 'node:events';
import { readFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';

// `npm run dev` (Vite's dev server for the client, scripts/vite-dev.config.ts) serves what
// `npm start` serves: the race files, the rooms' WebSockets, health and metrics, next to the client's
// pages and modules. Started as the npm script starts it, on a free port.
const repoRoot = fileURLToPath(new URL('../../', import.meta.url));
const packageJson = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')) as {
  scripts: { dev: string };
};

/** The text without its ANSI colour codes (ESC [ … m). */
function stripAnsi(text: string): string {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: the escape character is what is matched
  return text.replace(/\u001b\[[0-9;]*m/g, '');
}

async function freePort(): Promise<number> {
  const server = createServer();
  server.listen(0, '127.0.0.1');
  await once(server, 'listening');
  const { port } = server.address() as { port: number };
  server.close();
  await once(server, 'close');
  return port;
}

let dev: ChildProcess | undefined;
let base = '';

beforeAll(async () => {
  const port = await freePort();
  // The npm script's own command line, with this Node.
  const [command, ...args] = packageJson.scripts.dev.split(' ');
  expect(command).toBe('node');
  dev = spawn(process.execPath, [...args, '--port', String(port), '--strictPort'], {
    cwd: repoRoot,
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let output = '';
  const ready = new Promise<void>((resolve, reject) => {
    const read = (chunk: Buffer) => {
      output += chunk.toString();
      // Vite colours its banner when CI is set (.ci/run sets it), wrapping the port in escape codes.
      if (stripAnsi(output).includes(`:${port}/`)) resolve();
    };
    dev!.stdout!.on('data', read);
    dev!.stderr!.on('data', read);
    dev!.once('exit', (code) =>
      reject(new Error(`npm run dev exited (${code}) before it was ready:\n${output}`)),
    );
  });
  await ready;
  base = `http://localhost:${port}`;
});

afterAll(async () => {
  if (!dev || dev.exitCode !== null) return;
  dev.kill('SIGTERM');
  await once(dev, 'exit');
});

describe('npm run dev', () => {
  it('serves the client, its modules and the race files', async () => {
    const page = await fetch(`${base}/`);
    expect(page.status).toBe(200);
    expect(await page.text()).toContain('nvmc-canvas');
    const module = await fetch(`${base}/src/main.ts`);
    expect(module.status).toBe(200);
    const race = await fetch(`${base}/races/city.json`);
    expect(race.status).toBe(200);
    expect(race.headers.get('content-type')).toContain('application/json');
    expect(JSON.parse(await race.text())).toBeTypeOf('object');
    expect((await fetch(`${base}/races/no-such-race.json`)).status).toBe(404);
  });

  it('answers health and metrics, and opens the rooms on /ws and the book protocol on /nvmc', async () => {
    const health = await fetch(`${base}/healthz`);
    expect(health.status).toBe(200);
    expect(await health.json()).toMatchObject({ ok: true });
    expect((await fetch(`${base}/metrics`)).status).toBe(200);
    for (const path of ['/ws', '/nvmc']) {
      const socket = new WebSocket(`${base.replace('http', 'ws')}${path}`);
      await once(socket, 'open');
      socket.close();
      await once(socket, 'close');
    }
  });
});
