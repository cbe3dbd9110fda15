import { encodeClientMessage } from '@nvmc/core';
import { afterEach, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { createLogger } from '../../src/log';
import { DroppedTicksLog } from '../../src/rooms/dropped-ticks-log';
import { RoomLoop } from '../../src/rooms/room-loop';
import { playerInRoom } from '../helpers/sockets';
import { startTestServer } from '../helpers/test-server';
import {
  AddressClient,
  clientFrame,
  closeCodeIn,
  createRoomMessage,
  healthz,
  keepsReceivingSnapshots,
  type RawPeer,
  rawPeer,
  serverFrames,
  statusLine,
  upgradeRequest,
} from './attack-helpers';

// Issue 20, "Denials": each attack as measured, scaled down by the limits it now meets. The
// attacker is closed with the documented code, /healthz answers, a bystander keeps its snapshots.

type Server = Awaited<ReturnType<typeof startTestServer>>;
let server: Server | undefined;
afterEach(async () => {
  await server?.close();
  server = undefined;
});

const unlimitedRate = { messagesPerSecond: 1e6, messageBurst: 1e6 };

/** A raw /ws connection that has said hello (its welcome read), ready to send frames. */
async function rawV2(port: number): Promise<RawPeer> {
  const peer = await rawPeer(port);
  peer.socket.write(upgradeRequest('/ws'));
  await peer.until((bytes) => bytes.includes('\r\n\r\n'));
  peer.socket.write(clientFrame(2, encodeClientMessage({ type: 'hello', protocol: 2, name: 'Hog' })));
  await peer.until((bytes) => serverFrames(bytes).length > 0); // the welcome
  return peer;
}

const kicks = (server: Server, reason: string) => server.multiplayer!.context.metrics.kicks[reason] ?? 0;

/** A logger that keeps the close codes of `connection.kicked` lines (the server's side of a close). */
function kickLog() {
  const codes: number[] = [];
  const log = createLogger({
    sink: (line) => {
      const entry = JSON.parse(line);
      if (entry.event === 'connection.kicked') codes.push(entry.code);
    },
  });
  return { codes, log };
}

/**
 * The hog, reading again, gets the close frame — or, when this machine is too slow to drain its
 * megabytes within the second the server gives it, the cut; the code is in the server's log either way.
 */
async function closedWith(hog: RawPeer, codes: number[], code: number): Promise<void> {
  hog.socket.resume();
  await Promise.race([hog.until((bytes) => closeCodeIn(bytes) !== undefined, 30_000), hog.closed]);
  const sent = closeCodeIn(hog.received());
  if (sent !== undefined) expect(sent).toBe(code);
  hog.socket.destroy();
  expect(codes).toEqual([code]);
}

async function eventually(test: () => boolean, what: string, timeoutMs = 10_000): Promise<void> {
  const started = Date.now();
  while (!test()) {
    if (Date.now() - started > timeoutMs) throw new Error(`never: ${what}`);
    await new Promise((done) => setTimeout(done, 10));
  }
}

describe('finding 4: an unbounded send queue', () => {
  it('serves resources a bounded number of times, then closes with 1008', async () => {
    const { codes, log } = kickLog();
    server = await startTestServer({ log, limits: { ...unlimitedRate, maxResourceRequests: 32 } });
    const { client: bystander, joined } = await playerInRoom(server, 'Bystander');
    const hog = await rawV2(server.port);
    hog.socket.pause(); // never reads
    const request = clientFrame(2, encodeClientMessage({ type: 'resourceRequest', hash: joined.raceHash }));
    for (let i = 0; i < 100; i++) hog.socket.write(request);
    await eventually(() => kicks(server!, 'resource_flood') === 1, 'the hog is kicked');
    await closedWith(hog, codes, 1008);
    const resources = hog.received().toString('latin1').split(joined.raceHash).length - 1;
    // All 32 when the close frame was read (everything before it was), at most 32 when the socket was cut.
    if (closeCodeIn(hog.received()) !== undefined) expect(resources).toBe(32);
    else expect(resources).toBeLessThanOrEqual(32);
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });

  it('drops droppable messages above sendDropBytes and closes with 1008 above sendCloseBytes', async () => {
    const sendDropBytes = 64 * 1024;
    const sendCloseBytes = 256 * 1024;
    const { codes, log } = kickLog();
    server = await startTestServer({
      log,
      limits: { ...unlimitedRate, maxResourceRequests: 1e6, sendDropBytes, sendCloseBytes },
    });
    const { client: bystander, joined } = await playerInRoom(server, 'Bystander');
    const metrics = server.multiplayer!.context.metrics;
    const hog = await rawV2(server.port);
    hog.socket.pause();
    // ~12 MB of race files asked for: more than the kernel's buffers take, so the server's queue fills.
    const request = clientFrame(2, encodeClientMessage({ type: 'resourceRequest', hash: joined.raceHash }));
    for (let i = 0; i < 600; i++) hog.socket.write(request);
    await eventually(() => metrics.messagesDropped > 0, 'resources are dropped');
    expect(kicks(server, 'send_queue')).toBe(0); // dropping keeps the queue under the close cap
    // Essential messages (joined, roster, left) are never dropped: they fill the queue to the cap.
    const join = clientFrame(
      2,
      encodeClientMessage({ type: 'joinRoom', roomId: joined.roomId, spectate: true }),
    );
    const leave = clientFrame(2, encodeClientMessage({ type: 'leaveRoom' }));
    for (let i = 0; i < 5000 && kicks(server, 'send_queue') === 0; i++) {
      hog.socket.write(Buffer.concat([join, leave]));
      if (i % 100 === 0) await new Promise((done) => setTimeout(done, 1));
    }
    await eventually(() => kicks(server!, 'send_queue') === 1, 'the hog is closed');
    await closedWith(hog, codes, 1008);
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });

  it('counts a pong only while a ping is outstanding: unsolicited pongs keep no one alive', async () => {
    server = await startTestServer({ limits: { ...unlimitedRate, heartbeatMs: 40 } });
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    const liar = new WebSocket(server.wsUrl, { autoPong: false });
    liar.on('error', () => {});
    const closed = new Promise<number>((done) => liar.on('close', (code) => done(code)));
    await new Promise((done) => liar.once('open', done));
    liar.send(encodeClientMessage({ type: 'hello', protocol: 2, name: 'Liar' }));
    const pongs = setInterval(() => liar.readyState === WebSocket.OPEN && liar.pong(), 5);
    await closed; // terminated after two pings with no answer, however many pongs it sent unasked
    clearInterval(pongs);
    expect(kicks(server, 'heartbeat')).toBe(1); // the liar only: the bystander answers its pings
    expect(bystander.socket.readyState).toBe(WebSocket.OPEN);
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });
});

describe('finding 5: idle TCP connections', () => {
  it('destroys connections that send no request within the first-request timeout', async () => {
    server = await startTestServer({ limits: { firstRequestTimeoutMs: 100 } });
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    const silent = await Promise.all(Array.from({ length: 30 }, () => rawPeer(server!.port)));
    await Promise.all(silent.map((peer) => peer.closed));
    for (const peer of silent) expect(peer.received().length).toBe(0);
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    // The bystander's upgraded connection is past its first request: it is not cut.
    expect(bystander.socket.readyState).toBe(WebSocket.OPEN);
    bystander.close();
  });

  it('caps the HTTP server connections (maxConnections); /healthz answers once the idle ones are gone', async () => {
    server = await startTestServer({ limits: { maxHttpConnections: 6, firstRequestTimeoutMs: 60_000 } });
    const { client: bystander } = await playerInRoom(server, 'Bystander'); // one of the six
    const held = await Promise.all(Array.from({ length: 5 }, () => rawPeer(server!.port)));
    const refused = await rawPeer(server.port);
    // Node closes a connection over maxConnections at once (the first-request timeout is a minute).
    await refused.until(() => refused.isClosed(), 5000);
    expect(refused.received().length).toBe(0);
    expect(held.filter((peer) => peer.isClosed())).toEqual([]);
    for (const peer of held) peer.socket.destroy();
    await Promise.all(held.map((peer) => peer.closed));
    // The server has seen them go (only the bystander's connection is left) before /healthz connects.
    for (let count = 6; count > 1; ) {
      count = await new Promise<number>((done) => server!.http.getConnections((_error, n) => done(n)));
      await new Promise((done) => setTimeout(done, 10));
    }
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });
});

describe('finding 6: one address takes every slot', () => {
  it('caps TCP connections per address with 429; other addresses still connect', async () => {
    server = await startTestServer({ limits: { maxConnectionsPerAddress: 3 } });
    const held = await Promise.all(Array.from({ length: 3 }, () => rawPeer(server!.port, '127.0.0.3')));
    const refused = await rawPeer(server.port, '127.0.0.3');
    await refused.closed;
    expect(statusLine(refused.received())).toBe('HTTP/1.1 429 Too Many Requests');
    const { client: bystander } = await playerInRoom(server, 'Bystander'); // from 127.0.0.1
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    for (const peer of held) peer.socket.destroy();
    bystander.close();
  });

  it('caps WebSocket connections per address with 429', async () => {
    server = await startTestServer({ limits: { maxSocketsPerAddress: 4 } });
    const attackers = await Promise.all(
      Array.from({ length: 4 }, () => AddressClient.hello(server!.wsUrl, '127.0.0.3')),
    );
    const refused = await rawPeer(server.port, '127.0.0.3');
    refused.socket.write(upgradeRequest('/ws'));
    await refused.closed;
    expect(statusLine(refused.received())).toBe('HTTP/1.1 429 Too Many Requests');
    // The places come back when the connections close.
    attackers[0].close();
    await attackers[0].closed;
    await eventually(
      () => server!.multiplayer!.context.addresses.socketsOf('127.0.0.3') === 3,
      'a place is free',
    );
    const again = await AddressClient.hello(server.wsUrl, '127.0.0.3');
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    for (const attacker of [...attackers, again]) attacker.close();
    bystander.close();
  });

  it('caps book (v1) logins per address: the next LOGIN closes with 4012', async () => {
    server = await startTestServer({ limits: { maxV1LoginsPerAddress: 2 } });
    const login = JSON.stringify({ c: 1, t: 0, m: {} });
    const v1From = async (localAddress: string) => {
      const socket = new WebSocket(server!.v1Url, { localAddress });
      socket.on('error', () => {});
      const closed = new Promise<number>((done) => socket.on('close', (code) => done(code)));
      const firstMessage = new Promise<string>((done) =>
        socket.once('message', (data) => done(String(data))),
      );
      await new Promise((done) => socket.once('open', done));
      socket.send(login);
      return { socket, closed, firstMessage };
    };
    const first = await v1From('127.0.0.3');
    const second = await v1From('127.0.0.3');
    expect(JSON.parse(await first.firstMessage).c).toBe(1);
    expect(JSON.parse(await second.firstMessage).c).toBe(1);
    const third = await v1From('127.0.0.3');
    expect(await third.closed).toBe(4012);
    const other = await v1From('127.0.0.1');
    expect(JSON.parse(await other.firstMessage).c).toBe(1);
    expect(server.multiplayer!.context.v1Room().players).toBe(3);
    expect((await healthz(server.port)).ok).toBe(true);
    for (const client of [first, second, other]) client.socket.close();
  });

  it('caps open rooms per address, whatever the number of players it opens', async () => {
    server = await startTestServer({ limits: { maxRoomsPerAddress: 2 } });
    const answers = [];
    for (let i = 0; i < 3; i++) {
      const attacker = await AddressClient.hello(server.wsUrl, '127.0.0.3', `Attacker ${i}`);
      answers.push(await attacker.ask(createRoomMessage(), 'joined', 'error'));
    }
    expect(answers.map((answer) => answer.type)).toEqual(['joined', 'joined', 'error']);
    expect(answers[2]).toMatchObject({ type: 'error', code: 4005 });
    const { client: bystander } = await playerInRoom(server, 'Bystander'); // another address may
    await keepsReceivingSnapshots(bystander);
    expect((await healthz(server.port)).ok).toBe(true);
    bystander.close();
  });
});

describe('finding 7: one client fills the room table', () => {
  it('keeps the simulated cars (bots included) within the server budget', async () => {
    server = await startTestServer({
      limits: { maxSimulatedCars: 20, maxRoomsPerPlayer: 10, maxRoomsPerAddress: 10 },
    });
    const attacker = await AddressClient.hello(server.wsUrl, '127.0.0.3');
    const answers = [];
    for (let i = 0; i < 3; i++) answers.push(await attacker.ask(createRoomMessage(8, 8), 'joined', 'error'));
    expect(answers.map((answer) => answer.type)).toEqual(['joined', 'joined', 'error']);
    expect(answers[2]).toMatchObject({ type: 'error', code: 4005 });
    const lobby = server.multiplayer!.context.lobby;
    const cars = lobby.all().reduce((sum, room) => sum + room.cars().length, 0);
    expect(cars).toBeLessThanOrEqual(20);
    expect(lobby.reservedCars).toBe(16);
    expect((await healthz(server.port)).ok).toBe(true);
    attacker.close();
  });

  it('rate-limits createRoom per address with error 4001; the connection stays', async () => {
    server = await startTestServer({
      limits: {
        roomCreationBurst: 3,
        roomCreationsPerMinute: 1,
        maxRoomsPerPlayer: 10,
        maxRoomsPerAddress: 10,
      },
    });
    const attacker = await AddressClient.hello(server.wsUrl, '127.0.0.3');
    const answers = [];
    for (let i = 0; i < 5; i++) answers.push(await attacker.ask(createRoomMessage(2, 0), 'joined', 'error'));
    expect(answers.map((answer) => answer.type)).toEqual(['joined', 'joined', 'joined', 'error', 'error']);
    expect(answers[3]).toMatchObject({ type: 'error', code: 4001 });
    expect(await attacker.ask({ type: 'ping', clientTime: 1 }, 'pong')).toMatchObject({ type: 'pong' });
    attacker.close();
  });

  it('writes at most one dropped-ticks line per second of loop time, with every tick counted', () => {
    let now = 0;
    const lines: string[] = [];
    const log = createLogger({ sink: (line) => lines.push(line) });
    const droppedTicks = new DroppedTicksLog(log, () => now);
    const loop = new RoomLoop({
      tickHz: 60,
      maxCatchUpTicks: 10,
      clock: () => now,
      onDroppedTicks: (room, ticks) => droppedTicks.record(room.id, ticks),
    });
    // 50 rooms whose ticks take 2 ms each: a pass of 50 ticks runs 100 ms, six periods; every room
    // falls behind and drops ticks on every pass.
    for (let id = 1; id <= 50; id++) loop.add({ id, tick: () => (now += 2) });
    let passes = 0;
    while (now < 10_000) {
      loop.runDue();
      now += 1;
      passes++;
    }
    const reports = lines
      .map((line) => JSON.parse(line))
      .filter((entry) => entry.event === 'room.dropped_ticks');
    const seconds = Math.ceil(now / 1000);
    expect(passes).toBeGreaterThan(50);
    expect(reports.length).toBeGreaterThan(0);
    expect(reports.length).toBeLessThanOrEqual(seconds);
    for (let i = 1; i < reports.length; i++) {
      expect(Date.parse(reports[i].time) - Date.parse(reports[i - 1].time)).toBeGreaterThanOrEqual(0);
    }
    const totalDropped = [...Array(50).keys()].reduce(
      (sum, i) => sum + (loop.progress(i + 1)?.dropped ?? 0),
      0,
    );
    droppedTicks.flush(); // the tail since the last line
    now += 1000;
    droppedTicks.flush();
    const reported = lines
      .map((line) => JSON.parse(line))
      .filter((entry) => entry.event === 'room.dropped_ticks')
      .reduce((sum, entry) => sum + entry.ticks, 0);
    expect(reported).toBe(totalDropped);
  });
});
