import { mkdtempSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { World } from '@nvmc/core';
import { createGameServer, type GameServer, racesDir, silentLogger } from '@nvmc/server';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { listRooms } from '../../packages/client/src/lobby/room-list';
import { RemoteSession, type SocketLike } from '../../packages/client/src/session/remote-session';

// The start screen's online lobby against a real game server on loopback: the room list (with a
// ping), a room created from the lobby, another player joining it by id, and a clean refusal when
// no server answers.
let server: GameServer;
let wsUrl: string;
const createSocket = (url: string) => new WebSocket(url) as unknown as SocketLike;

beforeAll(async () => {
  server = await createGameServer({
    port: 0,
    host: '127.0.0.1',
    clientDir: mkdtempSync(join(tmpdir(), 'nvmc-client-')),
    multiplayer: {
      racesDir,
      log: silentLogger,
      bots: 0,
      createWorld: ({ race, seed, laps, carModel }) =>
        new World({ race, seed, laps, carModel, countdownTicks: 30 }),
    },
  });
  wsUrl = `ws://127.0.0.1:${server.port}/ws`;
});

afterAll(async () => {
  await server?.close();
});

/** A loopback port nothing listens on (taken, then given back). */
function freePort(): Promise<number> {
  return new Promise((resolve) => {
    const probe = createServer().listen(0, '127.0.0.1', () => {
      const { port } = probe.address() as { port: number };
      probe.close(() => resolve(port));
    });
  });
}

describe('the online lobby', () => {
  it('lists the rooms, a room created from it, and the players who join it', async () => {
    const before = await listRooms(wsUrl, { createSocket });
    expect(before.rooms).toEqual([]);
    expect(before.pingMs).toBeGreaterThanOrEqual(0);

    const ann = await RemoteSession.connect({
      url: wsUrl,
      name: 'Ann',
      createSocket,
      create: {
        name: "Ann's room",
        raceId: 'countryside',
        laps: 2,
        carModel: 'classic',
        maxPlayers: 4,
        bots: 1,
      },
    });
    try {
      let listed = await listRooms(wsUrl, { createSocket });
      expect(listed.rooms).toHaveLength(1);
      expect(listed.rooms[0]).toMatchObject({
        id: ann.roomId,
        name: "Ann's room",
        raceId: 'countryside',
        players: 1,
        maxPlayers: 4,
        bots: 1,
        laps: 2,
        carModel: 'classic',
      });
      expect(ann.race.id).toBe('countryside');
      const bob = await RemoteSession.connect({ url: wsUrl, name: 'Bob', roomId: ann.roomId, createSocket });
      try {
        expect(bob.roomId).toBe(ann.roomId);
        listed = await listRooms(wsUrl, { createSocket });
        expect(listed.rooms.map((room) => [room.id, room.players])).toEqual([[ann.roomId, 2]]);
      } finally {
        bob.dispose();
      }
    } finally {
      ann.dispose();
    }
  });

  it('says no server answers at an address where none listens', async () => {
    const port = await freePort();
    const url = `ws://127.0.0.1:${port}/ws`;
    await expect(listRooms(url, { createSocket })).rejects.toThrow(`lobby: no game server at ${url}`);
  });
});
