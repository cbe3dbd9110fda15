/**
 * `tsx bench/server-frames.bench.ts`: the CPU one message costs its sender on loopback, `ws`'s `send`
 * against the whole frames the server (snapshots) and the bot clients (inputs) now write themselves
 * (issue 19). 64 WebSockets; a child process reads and counts. Each pass writes one 80-byte message
 * to every socket (a snapshot flush), then waits until the reader has them all, so nothing queues
 * in user space; blocks of passes alternate between the two ways and the figure is the sender's
 * process CPU (user + system: the syscall and the kernel's loopback delivery) per message.
 * Options: `--passes N` per block (default 400), `--blocks N` per way (default 5).
 */
import { fork } from 'node:child_process';
import { createServer } from 'node:http';
import type { Duplex } from 'node:stream';
import { fileURLToPath } from 'node:url';
import { WebSocket, WebSocketServer } from 'ws';
import { maskedBinaryFrame } from '../packages/server/src/bots/client-frame';
import { binaryFrame } from '../packages/server/src/endpoints/ws-frame';

const SOCKETS = 64;
const PAYLOAD = 80;

function option(name: string, fallback: number): number {
  const at = process.argv.indexOf(name);
  return at >= 0 ? Number(process.argv[at + 1]) : fallback;
}

interface Pair {
  ws: WebSocket;
  stream: Duplex;
}

const payload = Uint8Array.from({ length: PAYLOAD }, (_, i) => (i * 31) & 0xff);

/** The reader: the other end of each socket, counting the messages it gets; replies to "count?". */
async function reader(): Promise<void> {
  let count = 0;
  const server = new WebSocketServer({ noServer: true });
  const http = createServer();
  http.on('upgrade', (request, socket, head) =>
    server.handleUpgrade(request, socket, head, (ws) => ws.on('message', () => count++)),
  );
  // Two roles: connect out (the server-side sender writes to these) and accept (the client-side
  // sender connects here).
  await new Promise<void>((done) => http.listen(0, '127.0.0.1', done));
  const port = (http.address() as { port: number }).port;
  process.on('message', (message: { connect?: string; count?: boolean }) => {
    if (message.connect) {
      for (let i = 0; i < SOCKETS; i++) new WebSocket(message.connect).on('message', () => count++);
    }
    if (message.count) process.send!({ count });
  });
  process.send!({ port });
}

async function sender(): Promise<void> {
  const passes = option('--passes', 400);
  const blocks = option('--blocks', 5);
  const child = fork(fileURLToPath(import.meta.url), ['--reader'], { execArgv: ['--import', 'tsx'] });
  const messages: ((m: { port?: number; count?: number }) => void)[] = [];
  child.on('message', (m: { port?: number; count?: number }) => messages.shift()?.(m));
  const next = () => new Promise<{ port?: number; count?: number }>((done) => messages.push(done));
  const { port } = await next();

  // Server side: the reader connects to this process; frames go out unmasked.
  const serverPairs: Pair[] = [];
  const wss = new WebSocketServer({ noServer: true });
  const http = createServer();
  http.on('upgrade', (request, socket, head) =>
    wss.handleUpgrade(request, socket, head, (ws) => serverPairs.push({ ws, stream: socket })),
  );
  await new Promise<void>((done) => http.listen(0, '127.0.0.1', done));
  child.send({ connect: `ws://127.0.0.1:${(http.address() as { port: number }).port}` });
  // Client side: this process connects to the reader; frames go out masked.
  const clientPairs = await Promise.all(
    Array.from(
      { length: SOCKETS },
      () =>
        new Promise<Pair>((done) => {
          const ws = new WebSocket(`ws://127.0.0.1:${port}`);
          ws.on('upgrade', (response) => ws.once('open', () => done({ ws, stream: response.socket })));
        }),
    ),
  );
  while (serverPairs.length < SOCKETS) await new Promise((done) => setTimeout(done, 20));

  let expected = 0;
  const drained = async () => {
    for (;;) {
      child.send({ count: true });
      const { count } = await next();
      if (count! >= expected) return;
      await new Promise((done) => setTimeout(done, 1));
    }
  };
  const ways: Record<string, (pairs: Pair[]) => void> = {
    'server ws.send': (pairs) => {
      for (const { ws } of pairs) ws.send(payload);
    },
    'server whole frame': (pairs) => {
      for (const { stream } of pairs) {
        const frame = binaryFrame(PAYLOAD);
        frame.set(payload, 2);
        stream.write(frame);
      }
    },
    'client ws.send': (pairs) => {
      for (const { ws } of pairs) ws.send(payload);
    },
    'client whole frame': (pairs) => {
      for (const { stream } of pairs) stream.write(maskedBinaryFrame(payload));
    },
  };
  const micros: Record<string, number[]> = {};
  for (let block = 0; block < blocks; block++) {
    for (const [way, send] of Object.entries(ways)) {
      const pairs = way.startsWith('server') ? serverPairs : clientPairs;
      const cpu0 = process.cpuUsage();
      for (let pass = 0; pass < passes; pass++) {
        send(pairs);
        expected += SOCKETS;
        // Let the reader take them, as the clients of a room read one snapshot before the next.
        if (pass % 8 === 7) await drained();
      }
      await drained();
      const cpu = process.cpuUsage(cpu0);
      (micros[way] ??= []).push((cpu.user + cpu.system) / (passes * SOCKETS));
    }
  }
  const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  const result: Record<string, unknown> = {
    bench: 'server.frames',
    sockets: SOCKETS,
    payloadBytes: PAYLOAD,
    passes,
    blocks,
  };
  for (const [way, xs] of Object.entries(micros))
    result[way] = {
      cpuMicrosPerMessageMedian: Math.round(median(xs) * 100) / 100,
      blocks: xs.map((x) => Math.round(x * 100) / 100),
    };
  console.log(JSON.stringify(result));
  child.kill();
  process.exit(0);
}

if (process.argv.includes('--reader')) await reader();
else await sender();
