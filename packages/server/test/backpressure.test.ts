import { EventEmitter } from 'node:events';
import { createServer } from 'node:http';
import { decodeServerMessage, encodeClientMessage, type ServerMessage } from '@nvmc/core';
import { afterAll, describe, expect, it } from 'vitest';
import type { WebSocket } from 'ws';
import { V2Session } from '../src/endpoints/v2-endpoint';
import { silentLogger } from '../src/log';
import { attachMultiplayer } from '../src/multiplayer';
import { racesDir } from '../src/paths';
import { ManualTicks } from './helpers/manual-ticks';
import { quickStartWorld } from './helpers/test-server';

/** Just enough of a ws WebSocket to see what a session sends and to set how much is queued. */
class FakeSocket extends EventEmitter {
  readonly OPEN = 1;
  readyState = 1;
  bufferedAmount = 0;
  readonly sent: ServerMessage[] = [];
  send(bytes: Uint8Array): void {
    // Full snapshots only (no acks are sent), so no baseline is needed to decode.
    this.sent.push(decodeServerMessage(bytes));
  }
  close(): void {
    this.readyState = 3;
  }
  deliver(bytes: Uint8Array): void {
    this.emit('message', Buffer.from(bytes), true);
  }
}

describe('backpressure', () => {
  const http = createServer();
  const multiplayer = attachMultiplayer(http, { racesDir, log: silentLogger, createWorld: quickStartWorld });
  const ticks = new ManualTicks(multiplayer);
  afterAll(() => multiplayer.close());

  it('skips snapshots while the socket has too much queued, then resumes', async () => {
    const socket = new FakeSocket();
    new V2Session(socket as unknown as WebSocket, 1, multiplayer.context);
    socket.deliver(encodeClientMessage({ type: 'hello', protocol: 2, name: 'Slow' }));
    socket.deliver(
      encodeClientMessage({
        type: 'createRoom',
        name: '',
        raceId: 'city',
        laps: 1,
        carModel: 'arcade',
        maxPlayers: 2,
        bots: 1,
      }),
    );
    const snapshots = () => socket.sent.filter((m) => m.type === 'snapshot').length;
    // Simulated time: 18 ticks = 0.3 s, a snapshot every 3 ticks (20 Hz) = 6 snapshots.
    await ticks.run(18);
    expect(snapshots()).toBe(6);

    socket.bufferedAmount = multiplayer.context.limits.backpressureBytes + 1;
    const before = snapshots();
    const skipped = multiplayer.context.metrics.snapshotsSkipped;
    await ticks.run(24);
    expect(snapshots()).toBe(before);
    expect(multiplayer.context.metrics.snapshotsSkipped - skipped).toBe(8);

    socket.bufferedAmount = 0;
    await ticks.run(18);
    expect(snapshots()).toBe(before + 6);
    // The race start happened while congested or after: its event is delivered either way.
    const events = socket.sent.flatMap((m) => (m.type === 'snapshot' ? m.events : []));
    expect(events.some((e) => e.kind === 'start')).toBe(true);
  });
});
