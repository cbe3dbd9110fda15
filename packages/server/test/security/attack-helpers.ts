import { randomBytes } from 'node:crypto';
import { connect, type Socket } from 'node:net';
import { type ClientMessage, decodeServerMessage, encodeClientMessage, type ServerMessage } from '@nvmc/core';
import { expect } from 'vitest';
import WebSocket from 'ws';
import type { V2TestClient } from '../helpers/v2-test-client';

/**
 * What the security tests share: raw TCP sockets that send exact bytes (no WebSocket library
 * between the attacker and the server), a minimal WebSocket frame writer and reader for them, and
 * the checks that the server survived (`/healthz`, a bystander's snapshot stream).
 */

export interface RawPeer {
  socket: Socket;
  /** Everything received so far. */
  received(): Buffer;
  /** Resolves when the received bytes pass `test` (or rejects after `timeoutMs`, to catch a hang). */
  until(test: (bytes: Buffer) => boolean, timeoutMs?: number): Promise<Buffer>;
  closed: Promise<void>;
  /** True once the connection has closed. */
  isClosed(): boolean;
}

/** A TCP connection to the server, optionally from another loopback address (127.0.0.2, …). */
export function rawPeer(port: number, localAddress?: string): Promise<RawPeer> {
  return new Promise((resolve, reject) => {
    const socket = connect({ host: '127.0.0.1', port, ...(localAddress ? { localAddress } : {}) });
    const chunks: Buffer[] = [];
    let waiters: (() => void)[] = [];
    socket.on('data', (chunk) => {
      chunks.push(chunk);
      for (const wake of waiters) wake();
    });
    socket.on('error', () => {});
    let hasClosed = false;
    const closed = new Promise<void>((done) =>
      socket.on('close', () => {
        hasClosed = true;
        done();
      }),
    );
    const received = () => Buffer.concat(chunks);
    const until = (test: (bytes: Buffer) => boolean, timeoutMs = 5000) =>
      new Promise<Buffer>((done, fail) => {
        const check = () => {
          if (!test(received())) return false;
          clearTimeout(timer);
          waiters = waiters.filter((w) => w !== wake);
          done(received());
          return true;
        };
        const wake = () => {
          check();
        };
        const timer = setTimeout(
          () => fail(new Error(`no match in: ${received().toString('latin1').slice(0, 200)}`)),
          timeoutMs,
        );
        if (!check()) waiters.push(wake);
        socket.once('close', () => setTimeout(wake, 0));
      });
    socket.once('connect', () => resolve({ socket, received, until, closed, isClosed: () => hasClosed }));
    socket.once('error', reject);
  });
}

/** An upgrade request for `path` with a valid key, as a browser would send it. */
export function upgradeRequest(path: string, extraHeaders: Record<string, string> = {}): string {
  const headers = {
    host: 'localhost',
    upgrade: 'websocket',
    connection: 'Upgrade',
    'sec-websocket-key': randomBytes(16).toString('base64'),
    'sec-websocket-version': '13',
    ...extraHeaders,
  };
  return `GET ${path} HTTP/1.1\r\n${Object.entries(headers)
    .map(([name, value]) => `${name}: ${value}\r\n`)
    .join('')}\r\n`;
}

/** A masked client frame (RFC 6455 §5.2): opcode 1 text, 2 binary, 9 ping, 10 pong. */
export function clientFrame(opcode: number, payload: Uint8Array | string): Buffer {
  const body = typeof payload === 'string' ? Buffer.from(payload) : Buffer.from(payload);
  const mask = randomBytes(4);
  const length = body.length;
  const header =
    length < 126
      ? Buffer.from([0x80 | opcode, 0x80 | length])
      : Buffer.from([0x80 | opcode, 0x80 | 126, length >> 8, length & 0xff]);
  const masked = Buffer.alloc(length);
  for (let i = 0; i < length; i++) masked[i] = body[i] ^ mask[i % 4];
  return Buffer.concat([header, mask, masked]);
}

export interface ServerFrame {
  opcode: number;
  payload: Buffer;
}

/** Server frames (unmasked) in the bytes after the handshake's blank line; an incomplete tail is left out. */
export function serverFrames(bytes: Buffer): ServerFrame[] {
  const start = bytes.indexOf('\r\n\r\n');
  if (start < 0) return [];
  const frames: ServerFrame[] = [];
  let at = start + 4;
  while (at + 2 <= bytes.length) {
    const opcode = bytes[at] & 0x0f;
    let length = bytes[at + 1] & 0x7f;
    let headerLength = 2;
    if (length === 126) {
      if (at + 4 > bytes.length) break;
      length = bytes.readUInt16BE(at + 2);
      headerLength = 4;
    } else if (length === 127) {
      if (at + 10 > bytes.length) break;
      length = Number(bytes.readBigUInt64BE(at + 2));
      headerLength = 10;
    }
    if (at + headerLength + length > bytes.length) break;
    frames.push({ opcode, payload: bytes.subarray(at + headerLength, at + headerLength + length) });
    at += headerLength + length;
  }
  return frames;
}

/** The close code of the first close frame among the server's frames, if one came. */
export function closeCodeIn(bytes: Buffer): number | undefined {
  const close = serverFrames(bytes).find((frame) => frame.opcode === 8);
  return close && close.payload.length >= 2 ? close.payload.readUInt16BE(0) : undefined;
}

export function statusLine(bytes: Buffer): string {
  return bytes.toString('latin1').split('\r\n')[0];
}

/** GET /healthz over a fresh connection; resolves with the parsed JSON. */
export async function healthz(port: number): Promise<{ ok: boolean; rooms?: number; clients?: number }> {
  const peer = await rawPeer(port);
  peer.socket.write('GET /healthz HTTP/1.0\r\nhost: localhost\r\n\r\n');
  await peer.closed;
  const text = peer.received().toString('utf8');
  expect(statusLine(peer.received())).toMatch(/^HTTP\/1.[01] 200 OK$/);
  return JSON.parse(text.slice(text.indexOf('\r\n\r\n') + 4));
}

/**
 * The bystander still races: it receives `count` more snapshots, one every `everyTicks` room ticks
 * with none missing (counted in simulated ticks, not wall-clock time).
 */
export async function keepsReceivingSnapshots(
  client: V2TestClient,
  count = 10,
  everyTicks = 3,
): Promise<void> {
  const from = client.snapshots().length;
  for (let i = 0; i < count; i++) await client.nextNew('snapshot', () => true, 5000);
  const ticks = client
    .snapshots()
    .slice(from)
    .map((snapshot) => snapshot.tick);
  expect(ticks.length).toBeGreaterThanOrEqual(count);
  for (let i = 1; i < ticks.length; i++) expect(ticks[i] - ticks[i - 1]).toBe(everyTicks);
}

/**
 * A protocol v2 client from any loopback address (`localAddress`), for the per-address tests: it
 * never acknowledges snapshots (so every snapshot is full and decodes alone) and keeps every message.
 */
export class AddressClient {
  readonly received: ServerMessage[] = [];
  readonly closed: Promise<number>;
  private constructor(readonly socket: WebSocket) {
    socket.on('message', (data: Buffer) => this.received.push(decodeServerMessage(new Uint8Array(data))));
    this.closed = new Promise((done) => socket.on('close', (code) => done(code)));
  }

  static async hello(url: string, localAddress: string, name = 'Attacker'): Promise<AddressClient> {
    const socket = new WebSocket(url, { localAddress });
    socket.on('error', () => {});
    await new Promise<void>((open, fail) => {
      socket.once('open', () => open());
      socket.once('unexpected-response', (_request, response) =>
        fail(new Error(`HTTP ${response.statusCode}`)),
      );
      socket.once('error', fail);
    });
    const client = new AddressClient(socket);
    client.send({ type: 'hello', protocol: 2, name });
    await client.next('welcome');
    return client;
  }

  send(message: ClientMessage): void {
    if (this.socket.readyState === WebSocket.OPEN) this.socket.send(encodeClientMessage(message));
  }

  /** The first message of `type` after `from` (an index into `received`), waiting for it if needed. */
  async next<T extends ServerMessage['type']>(
    type: T,
    from = 0,
    timeoutMs = 5000,
  ): Promise<Extract<ServerMessage, { type: T }>> {
    const started = Date.now();
    for (;;) {
      const found = this.received.slice(from).find((m) => m.type === type);
      if (found) return found as Extract<ServerMessage, { type: T }>;
      if (Date.now() - started > timeoutMs) throw new Error(`timed out waiting for ${type}`);
      await new Promise((done) => setTimeout(done, 5));
    }
  }

  /** Sends `message` and waits for the first answer of one of `types` to it. */
  async ask(message: ClientMessage, ...types: ServerMessage['type'][]): Promise<ServerMessage> {
    const from = this.received.length;
    this.send(message);
    const started = Date.now();
    for (;;) {
      const found = this.received.slice(from).find((m) => types.includes(m.type));
      if (found) return found;
      if (Date.now() - started > 5000) throw new Error(`no ${types.join('/')} answer`);
      await new Promise((done) => setTimeout(done, 5));
    }
  }

  close(): void {
    this.socket.close();
  }
}

export const createRoomMessage = (maxPlayers = 8, bots = 2): ClientMessage => ({
  type: 'createRoom',
  name: '',
  raceId: 'city',
  laps: 1,
  carModel: 'arcade',
  maxPlayers,
  bots,
});
