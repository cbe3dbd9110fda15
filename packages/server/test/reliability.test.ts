import { encodeClientMessage, type NetInput } from '@nvmc/core';
import { afterEach, describe, expect, it, vi } from 'vitest';
import WebSocket from 'ws';
import { ManualTicks, roundTrip } from './helpers/manual-ticks';
import { closeCode, get, playerInRoom, rawSocket, sleep } from './helpers/sockets';
import { startTestServer } from './helpers/test-server';
import { V2TestClient } from './helpers/v2-test-client';

type Server = Awaited<ReturnType<typeof startTestServer>>;

describe('reliability and security', () => {
  let server: Server | undefined;
  afterEach(async () => {
    vi.useRealTimers();
    await server?.close();
    server = undefined;
  });

  it('cuts off flooding, oversized and garbage clients while the others keep receiving at rate', async () => {
    server = await startTestServer();
    const ticks = new ManualTicks(server.multiplayer!);
    const honest = await playerInRoom(server, 'Honest');
    const roomId = honest.joined.roomId;
    await ticks.until(honest.client.next('snapshot'), 3);

    const flooder = await playerInRoom(server, 'Flood', roomId);
    const flooderClosed = flooder.client.closed;
    const ping = encodeClientMessage({ type: 'ping', clientTime: 1 });
    for (let i = 0; i < 1000; i++) flooder.client.socket.send(ping);

    const big = await rawSocket(server.wsUrl);
    const bigClosed = closeCode(big);
    big.send(new Uint8Array(5000));

    const garbage = await rawSocket(server.wsUrl);
    const garbageClosed = closeCode(garbage);
    garbage.send(new Uint8Array([2, 0x06, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff]));

    const text = await rawSocket(server.wsUrl);
    const textClosed = closeCode(text);
    text.send('{"hello":true}');

    const early = await rawSocket(server.wsUrl);
    const earlyClosed = closeCode(early);
    early.send(encodeClientMessage({ type: 'listRooms' }));

    // One simulated second (60 ticks) while the bad clients are cut off.
    const from = honest.client.snapshots().at(-1)!.tick;
    const closes = Promise.all([flooderClosed, bigClosed, garbageClosed, textClosed, earlyClosed]);
    await ticks.until(
      honest.client.next('snapshot', (s) => s.tick >= from + 60),
      70,
    );
    const [flood, bigCode, garbageCode, textCode, earlyCode] = await ticks.until(closes, 600, 'the closes');
    expect(flood.code).toBe(4001);
    expect(bigCode).toBe(1009);
    expect(garbageCode).toBe(4000);
    expect(textCode).toBe(4000);
    expect(earlyCode).toBe(4000);
    // The honest client got every snapshot its room made in that second: 20, one each 3 ticks.
    const received = honest.client
      .snapshots()
      .map((s) => s.tick)
      .filter((tick) => tick > from && tick <= from + 60);
    expect(received).toEqual(Array.from({ length: 20 }, (_, i) => from + 3 * (i + 1)));
    const metrics = await get(server.port, '/metrics');
    expect(metrics).toMatch(/nvmc_kicks_total\{reason="flood"\} 1/);
    expect(metrics).toMatch(/nvmc_kicks_total\{reason="garbage"\} 3/);
    honest.client.close();
  });

  it('rejects inputs stamped ahead of server time and kicks a persistent speed hacker', async () => {
    server = await startTestServer({ limits: { maxRejectedInputs: 20 } });
    const cheat = await playerInRoom(server, 'Cheat');
    const first = await cheat.client.next('snapshot');
    const inputs = (from: number): NetInput[] =>
      Array.from({ length: 8 }, (_, k) => ({
        seq: from + k,
        tick: first.tick + 1000 + from + k,
        throttle: 255,
        brake: 0,
        steer: 0,
        handbrake: false,
        reset: false,
      }));
    for (let i = 0; i < 4; i++)
      cheat.client.send({ type: 'input', ackTick: first.tick, inputs: inputs(1 + 8 * i) });
    expect((await cheat.client.closed).code).toBe(4007);
  });

  it('keeps a dropped player car for the grace period and gives it back with the token', async () => {
    server = await startTestServer({ limits: { reconnectGraceMs: 1500 } });
    const first = await playerInRoom(server, 'Returner');
    const watcher = await playerInRoom(server, 'Watcher', first.joined.roomId);
    first.client.socket.terminate();
    const dropped = await watcher.client.next('roster', (r) =>
      r.cars.some((c) => c.carId === first.joined.carId && !c.connected),
    );
    expect(dropped.cars.length).toBe(4);
    const flagged = await watcher.client.nextNew('snapshot');
    expect(flagged.cars.find((c) => c.id === first.joined.carId)?.flags ?? 0).toBeGreaterThanOrEqual(8);

    const back = await V2TestClient.hello(server.wsUrl, 'Returner', first.welcome.token);
    expect(back.welcome.playerId).toBe(first.welcome.playerId);
    const rejoined = await back.client.next('joined');
    expect(rejoined.roomId).toBe(first.joined.roomId);
    expect(rejoined.carId).toBe(first.joined.carId);
    const snapshot = await back.client.next('snapshot');
    expect(snapshot.baseTick).toBeNull();
    expect(snapshot.cars.some((c) => c.id === first.joined.carId)).toBe(true);
    await watcher.client.next('roster', (r) =>
      r.cars.some((c) => c.carId === first.joined.carId && c.connected),
    );

    // Dropped again and not back within the grace: the car leaves the race.
    back.client.socket.terminate();
    const gone = await watcher.client.next(
      'roster',
      (r) => !r.cars.some((c) => c.carId === first.joined.carId),
      20_000, // hang guard: the grace is 1.5 s of real time (a reconnection timer)
    );
    expect(gone.cars.some((c) => c.carId === first.joined.carId)).toBe(false);
    watcher.client.close();
  });

  it('terminates a socket that stops answering heartbeats and one that never says hello', async () => {
    // The heartbeat is a setInterval: faked, so the test says when each beat happens (timeouts
    // and the sockets stay real).
    vi.useFakeTimers({ toFake: ['setInterval', 'clearInterval'] });
    server = await startTestServer({ limits: { heartbeatMs: 100, helloTimeoutMs: 300 } });
    const silent = await rawSocket(server.wsUrl, { autoPong: false });
    const silentClosed = closeCode(silent);
    let silentOpen = true;
    void silentClosed.then(() => (silentOpen = false));
    silent.send(encodeClientMessage({ type: 'hello', protocol: 2, name: 'Silent' }));
    const alive = await V2TestClient.hello(server.wsUrl, 'Alive');
    const beat = async () => {
      await vi.advanceTimersByTimeAsync(100);
      // The alive client's pong to this beat reaches the server before its next message does.
      await roundTrip(alive.client);
    };
    // Two beats pinged the silent socket without an answer; the third terminates it.
    await beat();
    await beat();
    expect(silentOpen).toBe(true);
    await beat();
    // Terminated by the server: the close reaches the client before two more round trips do.
    const code = await Promise.race([
      silentClosed,
      roundTrip(alive.client).then(() => roundTrip(alive.client)),
    ]);
    expect(silentOpen).toBe(false);
    expect(code).toBe(1006);
    const mute = await rawSocket(server.wsUrl);
    expect(await closeCode(mute)).toBe(4000);
    // Many more beats: a socket that answers them is never terminated.
    for (let i = 0; i < 5; i++) await beat();
    expect(alive.client.socket.readyState).toBe(WebSocket.OPEN);
    alive.client.close();
  });

  it('limits rooms and refuses bad names', async () => {
    server = await startTestServer({ limits: { maxRooms: 3, maxRoomsPerPlayer: 2 } });
    const { client } = await V2TestClient.hello(server.wsUrl, 'Maker');
    const create = {
      type: 'createRoom',
      name: '',
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 2,
      bots: 0,
    } as const;
    client.send(create);
    await client.next('joined');
    client.send({ ...create, raceId: '../etc' });
    expect((await client.next('error')).code).toBe(4009);
    client.send(create);
    await client.next('joined');
    // A third room of the same player: refused (one client may not take every room).
    client.send(create);
    const perPlayer = await client.next('error');
    expect(perPlayer).toMatchObject({ code: 4005, message: expect.stringContaining('a player may have') });
    // Another player may create the last room the server allows, and no more.
    const other = (await V2TestClient.hello(server.wsUrl, 'Other')).client;
    other.send(create);
    await other.next('joined');
    other.send(create);
    const full = await other.next('error');
    expect(full).toMatchObject({ code: 4005, message: expect.stringContaining('maximum of 3 rooms') });
    other.close();
    const bad = await V2TestClient.connect(server.wsUrl);
    bad.send({ type: 'hello', protocol: 2, name: '<> &"/' });
    expect((await bad.next('error')).code).toBe(4006);
    expect((await bad.closed).code).toBe(4006);
    client.close();
  });

  it('takes 32 spectators a room and refuses the 33rd; refuses a connection over the limit with 503', async () => {
    // Every test socket comes from 127.0.0.1: the per-address cap (32, 429; tested in
    // security/denials.test.ts) is raised above maxConnections so the server-wide one applies first.
    server = await startTestServer({ limits: { maxConnections: 40, maxSocketsPerAddress: 41 } });
    const maker = await playerInRoom(server, 'Maker');
    const roomId = maker.joined.roomId;
    const spectators: V2TestClient[] = [];
    for (let i = 0; i < server.multiplayer!.context.limits.maxSpectatorsPerRoom; i++) {
      const { client } = await V2TestClient.hello(server.wsUrl, `S${i}`);
      client.send({ type: 'joinRoom', roomId, spectate: true });
      expect((await client.next('joined')).carId).toBe(0);
      spectators.push(client);
    }
    expect(spectators).toHaveLength(32);
    const late = (await V2TestClient.hello(server.wsUrl, 'Late')).client;
    late.send({ type: 'joinRoom', roomId, spectate: true });
    expect(await late.next('error')).toMatchObject({
      code: 4003,
      message: `room ${roomId} has no place for another spectator`,
    });
    // 1 maker + 32 spectators + 1 late = 34 connections; 6 more reach the limit of 40, the 41st is
    // refused at the upgrade.
    const more = await Promise.all(Array.from({ length: 6 }, () => rawSocket(server!.wsUrl)));
    await expect(rawSocket(server.wsUrl)).rejects.toThrow('refused');
    for (const socket of more) socket.close();
    for (const client of [...spectators, late, maker.client]) client.close();
  });

  it('closes every socket with 1001 on shutdown and reports rooms and clients first', async () => {
    server = await startTestServer();
    const a = await playerInRoom(server, 'A');
    const v1 = await rawSocket(server.v1Url);
    const v1Closed = closeCode(v1);
    const loggedIn = new Promise((done) => v1.once('message', done));
    v1.send(JSON.stringify({ c: 1, t: Date.now(), m: {} }));
    await loggedIn;
    const health = JSON.parse(await get(server.port, '/healthz'));
    expect(health).toMatchObject({ ok: true, clients: 2 });
    expect(health.rooms).toBeGreaterThanOrEqual(2);
    const metrics = await get(server.port, '/metrics');
    expect(metrics).toMatch(/^nvmc_clients 2$/m);
    expect(metrics).toMatch(/^nvmc_tick_seconds_count [1-9]\d*$/m);
    expect(metrics).toMatch(/^nvmc_bytes_out_total [1-9]\d*$/m);
    await server.close();
    server = undefined;
    expect((await a.client.closed).code).toBe(1001);
    expect(await v1Closed).toBe(1001);
  });

  it('keeps no reconnection grace past shutdown', async () => {
    server = await startTestServer();
    const { players } = server.multiplayer!.context;
    const dropped = await playerInRoom(server, 'Dropped');
    dropped.client.socket.terminate();
    // (A hang guard only: the server notices the drop within a few event-loop turns.)
    const deadline = Date.now() + 10_000;
    while (!players.all().some((p) => p.dropTimer) && Date.now() < deadline) await sleep(20);
    expect(players.all().some((p) => p.dropTimer)).toBe(true);
    await server.close();
    server = undefined;
    expect(players.size).toBe(0);
  });
});
