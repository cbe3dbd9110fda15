import { describe, expect, it } from 'vitest';
import { createLogger } from '../src/log';
import { closeOnSignals } from '../src/shutdown';
import { settle } from './helpers/manual-ticks';
import { closeCode, playerInRoom, rawSocket } from './helpers/sockets';
import { startTestServer } from './helpers/test-server';
import { V2TestClient } from './helpers/v2-test-client';

describe('lobby housekeeping and admission', () => {
  it('closes a room nobody is in after the idle time', async () => {
    const server = await startTestServer({ idleRoomMs: 200 });
    try {
      const { client } = await V2TestClient.hello(server.wsUrl, 'Leaver');
      client.send({
        type: 'createRoom',
        name: 'Soon empty',
        raceId: 'city',
        laps: 1,
        carModel: 'arcade',
        maxPlayers: 2,
        bots: 1,
      });
      const joined = await client.next('joined');
      client.send({ type: 'leaveRoom' });
      await client.next('left');
      // Closed by the idle sweep (every 100 ms here) once empty for 200 ms; the wait is a hang guard.
      await settle(() => !server.multiplayer!.context.lobby.find(joined.roomId), 'the idle room closed');
      client.send({ type: 'listRooms' });
      const list = await client.next('roomList');
      expect(list.rooms.some((r) => r.id === joined.roomId)).toBe(false);
      client.close();
    } finally {
      await server.close();
    }
  });

  it('refuses another protocol version and connections over the limit', async () => {
    const server = await startTestServer({ limits: { maxConnections: 1 } });
    try {
      const old = await V2TestClient.connect(server.wsUrl);
      old.send({ type: 'hello', protocol: 3, name: 'Future' });
      expect((await old.next('error')).message).toContain('protocol 3 is not supported');
      expect((await old.closed).code).toBe(4000);
      // The client saw the close; wait (hang guard only) until the server has let the connection go.
      await settle(() => server.multiplayer!.connectionCount === 0, 'the connection released');
      const first = await rawSocket(server.wsUrl);
      await expect(rawSocket(server.wsUrl)).rejects.toThrow('refused');
      first.close();
    } finally {
      await server.close();
    }
  });
});

describe('logs', () => {
  it('writes one JSON object per line for each event', async () => {
    const lines: string[] = [];
    const server = await startTestServer({ log: createLogger({ sink: (line) => lines.push(line) }) });
    try {
      const socket = await rawSocket(server.wsUrl);
      const closed = closeCode(socket);
      socket.send(new Uint8Array([9, 9]));
      expect(await closed).toBe(4000);
      await settle(() => lines.some((line) => line.includes('"connection.closed"')), 'the close logged');
      const events = lines.map((line) => JSON.parse(line));
      for (const event of events) {
        expect(event).toMatchObject({
          time: expect.any(String),
          level: expect.any(String),
          event: expect.any(String),
        });
      }
      const kicked = events.find((e) => e.event === 'connection.kicked');
      expect(kicked).toMatchObject({ level: 'warn', code: 4000, protocol: 'v2' });
      expect(events.map((e) => e.event)).toEqual(
        expect.arrayContaining(['connection.opened', 'connection.kicked', 'connection.closed']),
      );
    } finally {
      await server.close();
    }
  });
});

describe('SIGTERM', () => {
  it('closes rooms and sockets with 1001, then exits 0', async () => {
    const server = await startTestServer();
    const player = await playerInRoom(server, 'Signalled');
    let exitCode: number | undefined;
    const exited = new Promise<void>((resolve) => {
      const remove = closeOnSignals(server, {
        signals: ['SIGTERM'],
        log: () => {},
        exit: (code) => {
          exitCode = code;
          remove();
          resolve();
        },
      });
    });
    process.emit('SIGTERM', 'SIGTERM');
    expect((await player.client.closed).code).toBe(1001);
    await exited;
    expect(exitCode).toBe(0);
    expect(server.http.listening).toBe(false);
  });
});
