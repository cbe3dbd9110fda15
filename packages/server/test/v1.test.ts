import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { errorCodes } from '@nvmc/core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { racesDir } from '../src/paths';
import { loadRaceText } from '../src/rooms/lobby';
import { BookClient, type Frame } from './helpers/book-client';
import { ManualTicks } from './helpers/manual-ticks';
import { startTestServer } from './helpers/test-server';
import { V2TestClient } from './helpers/v2-test-client';

type Server = Awaited<ReturnType<typeof startTestServer>>;

const LOGIN = 1;
const LOGOUT = 2;
const PING = 3;
const PONG = 4;
const JOIN = 5;
const INPUT = 6;
const LEAVE = 6;
const STATE = 7;

describe('the book protocol (v1) on /nvmc', () => {
  let server: Server;
  // Simulated time: the test runs the rooms' ticks (STATE every 3 ticks, 20 Hz).
  let ticks: ManualTicks;
  beforeAll(async () => {
    server = await startTestServer({ bots: 2 });
    ticks = new ManualTicks(server.multiplayer!);
  });
  afterAll(() => server.close());

  it('logs in, receives JOIN and STATE, answers PING, and moves its own car with INPUT', async () => {
    const book = await BookClient.open(server.v1Url);
    book.send(LOGIN);
    const login = await book.next(LOGIN);
    const me = String(login.m.p);
    expect(login.m.s).toEqual({
      m: expect.any(Number),
      f: expect.any(Number),
      b: expect.any(Number),
      l: expect.any(Number),
      s: expect.any(Number),
    });
    expect(login.m.d.p).toHaveLength(3);
    expect(login.m.i).toEqual({ s: 0 });
    // JOIN lists everyone already in the race: the two bots.
    const join = await book.next(JOIN);
    expect(Object.keys(join.m.p)).toHaveLength(2);
    for (const record of Object.values(join.m.p) as Frame['m'][]) expect(record.d.p).toHaveLength(3);

    // `t` is the server's wall clock (Unix ms) when it sent the frame: no earlier than the moment
    // before the test ran the tick that made it, no later than its arrival.
    const beforeTick = Date.now();
    const state = await ticks.until(book.next(STATE), 3);
    expect(Object.keys(state.m.s.p).sort()).toEqual([me, ...Object.keys(join.m.p)].sort());
    expect(state.t).toBeGreaterThanOrEqual(beforeTick);
    expect(state.t).toBeLessThanOrEqual(Date.now());

    const pingTime = Date.now() - 5;
    book.socket.send(JSON.stringify({ c: PING, t: pingTime, m: {} }));
    const pong = await book.next(PONG);
    expect(pong.m.r).toBe(pingTime);
    expect(pong.t).toBeGreaterThanOrEqual(pingTime + 5);
    expect(pong.t).toBeLessThanOrEqual(Date.now());

    // Run the countdown (30 ticks in these tests) out, then accelerate for 42 ticks (0.7 s) and see
    // the own car move while its input bits come back in STATE.
    await ticks.run(33);
    await book.roundTrip();
    const before = book.latest(STATE)!.m.s.p[me].d.p as number[];
    book.send(INPUT, { s: 1, r: Date.now() });
    await book.roundTrip();
    await ticks.run(42);
    await book.roundTrip();
    const after = book.latest(STATE)!;
    expect(after.m.s.p[me].i.s).toBe(1);
    const p = after.m.s.p[me].d.p as number[];
    expect(Math.hypot(p[0] - before[0], p[2] - before[2])).toBeGreaterThan(0.5);
    book.send(INPUT, { s: 0, r: Date.now() });

    // STATE comes at the snapshot rate (20 Hz): exactly 10 in half a simulated second.
    const count = book.count(STATE);
    await ticks.run(30);
    await book.roundTrip();
    expect(book.count(STATE) - count).toBe(10);

    book.send(LOGOUT);
    await book.next(LOGOUT);
    expect(await book.closed).toBe(1000);
  });

  it('races book clients and v2 players in the same room: JOIN and LEAVE follow them', async () => {
    const book = await BookClient.open(server.v1Url);
    book.send(LOGIN);
    await book.next(LOGIN);
    await book.next(JOIN);
    const { client } = await V2TestClient.hello(server.wsUrl, 'Modern');
    client.send({ type: 'listRooms' });
    const bookRoom = (await client.next('roomList')).rooms.find(
      (r) => r.carModel === 'classic' && r.name === 'Book race',
    );
    expect(bookRoom).toBeDefined();
    client.send({ type: 'joinRoom', roomId: bookRoom!.id, spectate: false });
    const joined = await client.next('joined');
    const joinOfV2 = await book.next(JOIN, (f) => String(joined.carId) in f.m.p);
    expect(joinOfV2.m.p[joined.carId].d.p).toHaveLength(3);
    const seen = await ticks.until(
      client.next('snapshot', (s) => s.cars.length >= 2),
      6,
    );
    expect(seen.cars.some((c) => c.id === joined.carId)).toBe(true);
    client.send({ type: 'leaveRoom' });
    const leave = await book.next(
      LEAVE,
      (f) => String(joined.carId) in f.m.p && !('d' in f.m.p[joined.carId]),
    );
    expect(leave.m.p[joined.carId]).toEqual({});
    client.close();
    book.socket.close();
  });

  it('refuses what is not the book protocol, closing with 4000 (4002 for INPUT before LOGIN) and the precise error', async () => {
    // Each malformed frame (shared/formats/book-protocol-v1.md: {"c": integer, "t": number, "m":
    // object}) closes its socket with 4000 and a reason naming what was wrong.
    const table: [string | Buffer, string, number?][] = [
      ['not json', 'v1: frame is not JSON'],
      ['{"c":1', 'v1: frame is not JSON'],
      ['null', 'v1: frame is not an object'],
      ['[1,0,{}]', 'v1: frame is not an object'],
      ['"LOGIN"', 'v1: frame is not an object'],
      ['{"t":1,"m":{}}', 'v1: "c" is not an integer code'],
      ['{"c":"1"}', 'v1: "c" is not an integer code'],
      ['{"c":1.5}', 'v1: "c" is not an integer code'],
      ['{"c":3,"t":"now"}', 'v1: "t" is not a finite number'],
      ['{"c":3,"t":1e999}', 'v1: "t" is not a finite number'],
      ['{"c":3,"t":null}', 'v1: "t" is not a finite number'],
      ['{"c":3,"t":1,"m":[]}', 'v1: "m" is not an object'],
      ['{"c":3,"t":1,"m":"x"}', 'v1: "m" is not an object'],
      ['{"c":3,"t":1,"m":null}', 'v1: "m" is not an object'],
      ['{"c":4,"t":1,"m":{}}', 'v1: PONG "m.r" is not a finite number'],
      ['{"c":4,"t":1,"m":{"r":"1"}}', 'v1: PONG "m.r" is not a finite number'],
      ['{"c":6,"t":1,"m":{}}', 'v1: INPUT "m.s" is not a bit mask in [0, 15]'],
      ['{"c":6,"t":1,"m":{"s":16}}', 'v1: INPUT "m.s" is not a bit mask in [0, 15]'],
      ['{"c":6,"t":1,"m":{"s":99}}', 'v1: INPUT "m.s" is not a bit mask in [0, 15]'],
      ['{"c":6,"t":1,"m":{"s":-1}}', 'v1: INPUT "m.s" is not a bit mask in [0, 15]'],
      ['{"c":6,"t":1,"m":{"s":1.5}}', 'v1: INPUT "m.s" is not a bit mask in [0, 15]'],
      ['{"c":6,"t":1,"m":{"s":"1"}}', 'v1: INPUT "m.s" is not a bit mask in [0, 15]'],
      ['{"c":6,"t":1,"m":{"s":1,"r":"x"}}', 'v1: INPUT "m.r" is not a finite number'],
      ['{"c":6,"t":1,"m":{"s":1}}', 'INPUT before LOGIN', errorCodes.notInRoom],
      ['{"c":7,"t":1,"m":{}}', 'v1: code 7 is not a client message'],
      ['{"c":42,"t":1,"m":{}}', 'v1: code 42 is not a client message'],
      ['{"c":-1,"t":1,"m":{}}', 'v1: code -1 is not a client message'],
      [Buffer.from('{"c":1,"t":1,"m":{}}'), 'v1 frames are JSON text'],
    ];
    for (const [frame, reason, closeWith = errorCodes.badMessage] of table) {
      const socket = new WebSocket(server.v1Url);
      await new Promise((done) => socket.once('open', done));
      const closed = new Promise<[number, string]>((done) =>
        socket.once('close', (code, why) => done([code, why.toString()])),
      );
      socket.send(frame, { binary: Buffer.isBuffer(frame) });
      const [code, why] = await closed;
      expect(code, String(frame)).toBe(closeWith);
      expect(why, String(frame)).toBe(reason);
    }
    // At the edges of what is valid: nothing closes (a PING still gets its PONG after them).
    const book = await BookClient.open(server.v1Url);
    book.send(LOGIN);
    await book.next(LOGIN);
    for (const frame of [
      '{"c":6,"t":1,"m":{"s":15}}',
      '{"c":6,"m":{"s":0}}',
      '{"c":0}',
      '{"c":6,"t":0,"m":{"s":0,"r":1}}',
    ]) {
      book.socket.send(frame);
    }
    await book.roundTrip();
    book.send(LOGOUT);
    expect(await book.closed).toBe(1000);
  });
});

describe('the v1 race named by the operator (nvmc start --v1-race)', () => {
  it('puts book clients on a book-format race file as published', async () => {
    const file = join(racesDir, 'book', 'countryside.js');
    const v1Race = loadRaceText('countryside-book', readFileSync(file, 'utf8'), file);
    const server = await startTestServer({ v1Race });
    try {
      const book = await BookClient.open(server.v1Url);
      book.send(LOGIN);
      const login = await book.next(LOGIN);
      const [x, , z] = login.m.d.p as number[];
      const [sx, , sz] = v1Race.race.startPosition;
      // The first grid slot is at the race's start, give or take the grid layout.
      expect(Math.hypot(x - sx, z - sz)).toBeLessThan(20);
      const { client } = await V2TestClient.hello(server.wsUrl, 'Peek');
      client.send({ type: 'listRooms' });
      const room = (await client.next('roomList')).rooms.find((r) => r.name === 'Book race');
      expect(room).toMatchObject({ raceId: 'countryside-book', carModel: 'classic', players: 1 });
      client.send({ type: 'joinRoom', roomId: room!.id, spectate: true });
      expect((await client.next('joined')).raceHash).toBe(v1Race.hash);
      client.close();
      book.socket.close();
    } finally {
      await server.close();
    }
  });
});

describe('the v1 room opened at start (nvmc start)', () => {
  it('is in the lobby for v2 players before any book client, and book clients land in it', async () => {
    const server = await startTestServer({ openV1Room: true });
    try {
      const { client } = await V2TestClient.hello(server.wsUrl, 'Early');
      client.send({ type: 'listRooms' });
      const room = (await client.next('roomList')).rooms.find((r) => r.name === 'Book race');
      expect(room).toMatchObject({ carModel: 'classic', players: 0 });
      client.send({ type: 'joinRoom', roomId: room!.id, spectate: false });
      const joined = await client.next('joined');
      expect(joined.roomId).toBe(room!.id);
      const book = await BookClient.open(server.v1Url);
      book.send(LOGIN);
      await book.next(LOGIN);
      // The v2 player already driving is announced to the book client.
      const join = await book.next(JOIN, (f) => String(joined.carId) in f.m.p);
      expect(join.m.p[joined.carId].d.p).toHaveLength(3);
      client.close();
      book.socket.close();
    } finally {
      await server.close();
    }
  });
});
