import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { neutralInput, type RaceEvent, World } from '@nvmc/core';
import { createGameServer, type GameServer, racesDir, silentLogger } from '@nvmc/server';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import {
  RemoteSession,
  type SocketLike,
  type TokenStorage,
  tokenStorageKey,
} from '../../packages/client/src/session/remote-session';

// A real game server on loopback; the sessions speak protocol v2 to it through `ws` sockets.
let server: GameServer;
let wsUrl: string;

/** A game server on a free loopback port with `bots` bots in each room. */
function startServer(bots: number): Promise<GameServer> {
  return createGameServer({
    port: 0,
    host: '127.0.0.1',
    clientDir: mkdtempSync(join(tmpdir(), 'nvmc-client-')),
    multiplayer: {
      racesDir,
      log: silentLogger,
      bots,
      // Half a second of countdown, so the race starts quickly.
      createWorld: ({ race, seed, laps, carModel }) =>
        new World({ race, seed, laps, carModel, countdownTicks: 30 }),
    },
  });
}

beforeAll(async () => {
  server = await startServer(0);
  wsUrl = `ws://127.0.0.1:${server.port}/ws`;
});

afterAll(async () => {
  await server?.close();
});

class MemoryStorage implements TokenStorage {
  readonly items = new Map<string, string>();
  getItem(key: string) {
    return this.items.get(key) ?? null;
  }
  setItem(key: string, value: string) {
    this.items.set(key, value);
  }
}

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

/** Only to catch a hang: a condition not met in this long (a very loaded machine included) has failed. */
const hangMs = 30_000;
/** The server's defaults: 60 ticks and 20 snapshots a second. */
const ticksPerSnapshot = 60 / 20;

/** What came over a session's sockets, counted at the socket (before any ?netsim delay). */
interface Wire {
  /** The tick of every snapshot, per socket in the order they were opened. */
  snapshotTicks: number[][];
  pongs: number;
}

/** An unsigned LEB128 varuint at `offset` (docs/protocol.md, "Types"). */
function readVarUint(bytes: Uint8Array, offset: number): number {
  let value = 0;
  let scale = 1;
  for (let i = offset; i < bytes.length; i++) {
    value += (bytes[i] & 0x7f) * scale;
    if ((bytes[i] & 0x80) === 0) return value;
    scale *= 128;
  }
  throw new Error('test: a varuint runs past the end of the message');
}

/**
 * `ws` sockets that count snapshots and pongs as they arrive: a frame is `[version 2][type]`, then the
 * fields; a snapshot (0x86) starts with its tick (docs/protocol.md).
 */
function countingSockets(wire: Wire): (url: string) => SocketLike {
  return (url) => {
    const socket = new WebSocket(url);
    const ticks: number[] = [];
    wire.snapshotTicks.push(ticks);
    socket.addEventListener('message', (event) => {
      const data = event.data as ArrayBuffer | Buffer;
      const bytes = data instanceof ArrayBuffer ? new Uint8Array(data) : new Uint8Array(data);
      if (bytes[1] === 0x86) ticks.push(readVarUint(bytes, 2));
      else if (bytes[1] === 0x87) wire.pongs++;
    });
    return socket as unknown as SocketLike;
  };
}

function newWire(): Wire {
  return { snapshotTicks: [], pongs: 0 };
}

function connect(options: Partial<Parameters<typeof RemoteSession.connect>[0]> = {}) {
  return RemoteSession.connect({
    url: wsUrl,
    createSocket: (url) => new WebSocket(url) as unknown as SocketLike,
    ...options,
  });
}

/**
 * Runs the sessions' frames (about 60 a second of real time: the server's room runs on its clock)
 * until `done` holds; fails naming `what` after `hangMs`. No test asserts how long that took.
 */
async function runUntil(sessions: RemoteSession[], done: () => boolean, what: string, each?: () => void) {
  const giveUpAt = performance.now() + hangMs;
  let last = performance.now();
  while (!done()) {
    if (performance.now() > giveUpAt) throw new Error(`test: no ${what} after ${hangMs} ms`);
    await sleep(15);
    const now = performance.now();
    for (const session of sessions) session.advance((now - last) / 1000);
    each?.();
    last = now;
  }
}

const distance = (p: readonly number[], q: readonly number[]) => Math.hypot(...p.map((v, i) => v - q[i]));

/** How far a point is from a path of points (the nearest of its segments). */
function distanceToPath(point: readonly number[], path: readonly (readonly number[])[]): number {
  let best = Number.POSITIVE_INFINITY;
  for (let k = 0; k + 1 < path.length; k++) {
    const [a, b] = [path[k], path[k + 1]];
    const ab = b.map((v, i) => v - a[i]);
    const length2 = ab.reduce((sum, v) => sum + v * v, 0);
    const t =
      length2 === 0
        ? 0
        : Math.max(0, Math.min(1, ab.reduce((sum, v, i) => sum + v * (point[i] - a[i]), 0) / length2));
    best = Math.min(
      best,
      distance(
        point,
        a.map((v, i) => v + t * ab[i]),
      ),
    );
  }
  return best;
}

describe('remote session (protocol v2 on a loopback server)', () => {
  it('joins a room with another player, predicts its own car and sees the other one move', async () => {
    const storage = new MemoryStorage();
    const wire = newWire();
    const a = await connect({ name: 'Ann', storage, createSocket: countingSockets(wire) });
    const b = await connect({ name: 'Bob', roomId: a.roomId });
    try {
      expect(b.roomId).toBe(a.roomId);
      expect(a.playerCarId).not.toBe(b.playerCarId);
      expect(a.race.id).toBe('city');
      expect(storage.items.get(tokenStorageKey)).toMatch(/^[0-9a-f]{32}$/);
      await runUntil([a, b], () => a.raceStatus().phase === 'racing', 'start of the race');
      const startA = [...a.playerCar.position];
      a.setInput({ ...neutralInput, throttle: 1 });
      let worstError = 0;
      // Where Ann's own (predicted) car was at each frame: the path Bob must see it on.
      const path: number[][] = [startA];
      const annSeenByBob = () => b.cars().find((car) => car.id === a.playerCarId)!;
      await runUntil(
        [a, b],
        () => distance(a.playerCar.position, startA) > 10 && distance(annSeenByBob().position, startA) > 5,
        'drive of 10 m by Ann, 5 m of it seen by Bob',
        () => {
          worstError = Math.max(worstError, a.stats().predictionErrorMetres);
          path.push([...a.playerCar.position]);
        },
      );
      // Bob sees Ann's car on the path Ann drove (100 ms and the network behind her).
      expect(distanceToPath(annSeenByBob().position, path)).toBeLessThan(0.5);
      // Bob did not drive: his car is where the grid put it.
      expect(b.playerCar.speed).toBeLessThan(0.5);
      // Prediction on loopback: the server agrees with Ann's car to within centimetres.
      expect(worstError).toBeLessThan(0.25);
      // A snapshot every third tick, none skipped (counted, not timed).
      const ticks = wire.snapshotTicks[0];
      expect(ticks.length).toBeGreaterThan(20);
      const gaps = new Set(ticks.slice(1).map((tick, k) => tick - ticks[k]));
      expect([...gaps]).toEqual([ticksPerSnapshot]);
      const stats = a.stats();
      expect(stats.bytesInPerSecond).toBeGreaterThan(0);
      expect(stats.bytesOutPerSecond).toBeGreaterThan(0);
      expect(stats.rttMs).toBeGreaterThan(0);
    } finally {
      a.dispose();
      b.dispose();
    }
  });

  it('reconnects after a dropped socket and resumes the same car with its token', async () => {
    const storage = new MemoryStorage();
    const wire = newWire();
    const a = await connect({ name: 'Cid', storage, createSocket: countingSockets(wire) });
    try {
      const { roomId, playerCarId } = a;
      await runUntil([a], () => wire.snapshotTicks[0].length >= 3, 'three snapshots');
      a.simulateDrop();
      await runUntil([a], () => (wire.snapshotTicks[1]?.length ?? 0) >= 3, 'three snapshots on a new socket');
      expect(wire.snapshotTicks).toHaveLength(2);
      expect(a.roomId).toBe(roomId);
      expect(a.playerCarId).toBe(playerCarId);
      // The room went on: the new socket's snapshots follow the old ones.
      expect(wire.snapshotTicks[1][0]).toBeGreaterThan(wire.snapshotTicks[0].at(-1)!);
      const tick = a.raceStatus().tick;
      await runUntil([a], () => a.raceStatus().tick > tick, 'newer snapshot');
    } finally {
      a.dispose();
    }
  });

  it('adds the simulated latency of ?netsim to the round trip', async () => {
    const wire = newWire();
    const a = await connect({
      name: 'Dee',
      netsim: { latencyMs: 50, jitterPercent: 5 },
      createSocket: countingSockets(wire),
    });
    try {
      // The five quick pings of the start and the first of the one-a-second ones.
      await runUntil([a], () => wire.pongs >= 6, 'sixth pong');
      const { rttMs } = a.stats();
      // At least 50 ms less 5 % each way whatever the machine's load; under a second (a hang bound:
      // the delay is applied once each way, not piled up).
      expect(rttMs).toBeGreaterThan(94);
      expect(rttMs).toBeLessThan(1000);
    } finally {
      a.dispose();
    }
  });

  it('shows the room’s bots, marked as bots, and passes on the race events', async () => {
    const withBots = await startServer(2);
    const a = await connect({ url: `ws://127.0.0.1:${withBots.port}/ws`, name: 'Eve' });
    try {
      const events: RaceEvent[] = [];
      a.onEvent((event) => events.push(event));
      await runUntil(
        [a],
        () =>
          a.cars().length === 3 &&
          events.some((e) => e.kind === 'start') &&
          Math.max(...a.cars().map((car) => car.speed)) > 1,
        'start of the race with three cars, one of them moving',
      );
      const ids = a.cars().map((car) => car.id);
      expect(ids).toHaveLength(3);
      expect(ids.filter((id) => a.isBot(id))).toHaveLength(2);
      expect(a.isBot(a.playerCarId)).toBe(false);
      expect(
        a
          .raceStatus()
          .standings.map((s) => s.carId)
          .sort(),
      ).toEqual([...ids].sort());
      // The bots drive: the one moving is a bot (the player sent no throttle).
      const moving = a.cars().filter((car) => car.speed > 1);
      expect(moving.every((car) => a.isBot(car.id))).toBe(true);
    } finally {
      a.dispose();
      await withBots.close();
    }
  });

  it('fails with a clear error when there is no server', async () => {
    await expect(connect({ url: 'ws://127.0.0.1:9/ws', connectTimeoutMs: 10_000 })).rejects.toThrow(
      /ws:\/\/127\.0\.0\.1:9\/ws/,
    );
  });
});
