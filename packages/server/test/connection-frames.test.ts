import { EventEmitter } from 'node:events';
import { PassThrough } from 'node:stream';
import { describe, expect, it } from 'vitest';
import type { WebSocket } from 'ws';
import { Connection } from '../src/endpoints/connection';
import { binaryFrame } from '../src/endpoints/ws-frame';
import { defaultLimits } from '../src/limits';
import { silentLogger } from '../src/log';
import { ServerMetrics } from '../src/metrics';

/** Just enough of a ws WebSocket: its state, the extensions it negotiated, what went through `send`. */
class FakeSocket extends EventEmitter {
  readonly OPEN = 1;
  readyState = 1;
  bufferedAmount = 0;
  readonly sent: Uint8Array[] = [];
  constructor(readonly extensions: string) {
    super();
  }
  send(bytes: Uint8Array): void {
    this.sent.push(bytes);
  }
}

function frameOf(payload: number[]): Buffer {
  const frame = binaryFrame(payload.length);
  frame.set(payload, 2);
  return frame;
}

function connection(extensions: string, stream?: PassThrough) {
  const socket = new FakeSocket(extensions);
  const metrics = new ServerMetrics();
  const conn = new Connection(
    socket as unknown as WebSocket,
    1,
    'v2',
    defaultLimits,
    metrics,
    silentLogger,
    '',
    stream,
  );
  return { socket, metrics, conn };
}

describe('Connection.sendFrame', () => {
  it('writes whole frames to the upgraded socket and counts their payload', () => {
    const stream = new PassThrough();
    const { socket, metrics, conn } = connection('', stream);
    expect(conn.sendFrame(frameOf([1, 2, 3]))).toBe(true);
    expect(conn.sendFrame(frameOf([4]))).toBe(true);
    expect(socket.sent).toHaveLength(0);
    expect([...stream.read()]).toEqual([0x82, 3, 1, 2, 3, 0x82, 1, 4]);
    expect(metrics.bytesOut).toBe(4);
  });

  it('leaves the framing to ws when it negotiated an extension, or has no socket to write to', () => {
    for (const { extensions, stream } of [
      { extensions: 'permessage-deflate', stream: new PassThrough() },
      { extensions: '', stream: undefined },
    ]) {
      const { socket, conn } = connection(extensions, stream);
      expect(conn.sendFrame(frameOf([7, 8]))).toBe(true);
      expect(socket.sent.map((bytes) => [...bytes])).toEqual([[7, 8]]);
      expect(stream?.read() ?? null).toBeNull();
    }
  });

  it('sends nothing once the socket is closing', () => {
    const stream = new PassThrough();
    const { socket, conn } = connection('', stream);
    socket.readyState = 2;
    expect(conn.sendFrame(frameOf([1]))).toBe(false);
    expect(stream.read()).toBeNull();
  });
});
