import { type ClientMessage, decodeServerMessage, encodeClientMessage, type ServerMessage } from '@nvmc/core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import type { GameServer } from '../../src/game-server';
import type { ServerLimits } from '../../src/limits';
import { createLogger } from '../../src/log';
import { playerInRoom } from '../helpers/sockets';
import { startTestServer } from '../helpers/test-server';
import type { V2TestClient } from '../helpers/v2-test-client';
import { healthz, keepsReceivingSnapshots, rawPeer, upgradeRequest } from './attack-helpers';

/**
 * Issue 20's stateful fuzz test: several in-process clients send seeded random sequences of valid,
 * boundary and malformed messages of both protocols — random Unicode names, connections dropped,
 * reset and left unread at random points — to one in-process server. Throughout, every room's
 * cars match its roster and its places, and no socket queues more than the send cap; afterwards
 * the process is alive, /healthz answers, a bystander still gets every snapshot, and once everyone
 * has gone (and the reconnection grace is over) no room holds a player or a member: no ghosts.
 *
 * `NVMC_FUZZ_STEPS` (default 1000, well under a minute in CI) and `NVMC_FUZZ_SEED` (default 20) make it
 * longer or different: `NVMC_FUZZ_STEPS=20000 npx vitest run --project unit packages/server/test/security/fuzz.test.ts`.
 */

const STEPS = Number(process.env.NVMC_FUZZ_STEPS ?? 1000);
const SEED = Number(process.env.NVMC_FUZZ_SEED ?? 20);
const ACTORS = 8;

const limits: Partial<ServerLimits> = {
  heartbeatMs: 250,
  reconnectGraceMs: 400,
  helloTimeoutMs: 1500,
  sendDropBytes: 32 * 1024,
  sendCloseBytes: 128 * 1024,
  maxResourceRequests: 8,
  maxRoomsPerAddress: 4,
  roomCreationBurst: 6,
  maxSimulatedCars: 64,
  maxSocketsPerAddress: 12,
  maxConnectionsPerAddress: 24,
  maxV1LoginsPerAddress: 3,
  firstRequestTimeoutMs: 800,
};

/** mulberry32: a small seeded generator, so a failing run can be replayed with its seed. */
function generator(seed: number) {
  let state = seed >>> 0;
  const next = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (min: number, max: number) => min + Math.floor(next() * (max - min + 1));
  const pick = <T>(items: readonly T[]): T => items[Math.floor(next() * items.length)];
  const bytes = (length: number) => Uint8Array.from({ length }, () => int(0, 255));
  return { next, int, pick, bytes };
}
type Random = ReturnType<typeof generator>;

/** Names from everywhere: markup, controls, bidi marks, characters that grow under NFC, emoji, long runs. */
function randomName(random: Random): string {
  const pieces = [
    'Ann',
    '<b>',
    '\u0000',
    '\u202e',
    '\uFA6C',
    '\uFAD0',
    '\uFA6C'.repeat(16),
    'e\u0301',
    '🏎️',
    '李',
    ' ',
    'ß',
    '\uFEFF',
    'x'.repeat(30),
  ];
  // One name in ten grows past the field under NFC (issue 20, finding 3), as an attacker would send it.
  if (random.next() < 0.1) return random.pick(['\uFA6C', '\uFAD0', '\uFAD5']).repeat(random.int(13, 16));
  let name = '';
  const parts = random.int(0, 8);
  for (let i = 0; i < parts; i++) {
    name += random.next() < 0.7 ? random.pick(pieces) : String.fromCodePoint(random.int(0x20, 0x2ffff));
  }
  // Mostly within the decoder's 48 bytes, sometimes over (the encoder refuses those: sent raw below).
  return name;
}

interface Actor {
  socket?: WebSocket;
  protocol?: 'v1' | 'v2';
  /** Welcome (v2) or LOGIN answer (v1) received on the current socket. */
  greeted: boolean;
  /** Hello (v2) or LOGIN (v1) sent on the current socket. */
  helloSent: boolean;
  tokens: Uint8Array[];
  hashes: string[];
  roomIds: number[];
  seq: number;
}

describe('stateful fuzz of both protocols', () => {
  let server: GameServer & { wsUrl: string; v1Url: string };
  let bystander: V2TestClient;
  const random = generator(SEED);
  const actors: Actor[] = Array.from({ length: ACTORS }, () => ({
    greeted: false,
    helloSent: false,
    tokens: [],
    hashes: [],
    roomIds: [],
    seq: 1,
  }));
  const maxQueued = { bytes: 0 };
  const counts: Record<string, number> = {};
  const kickReasons: Record<string, number> = {};
  /** Errors the server logged (a handler that threw): the fuzz run expects none. */
  const errors: string[] = [];

  beforeAll(async () => {
    server = await startTestServer({
      limits,
      bots: 2,
      log: createLogger({
        sink: (line) => {
          const entry = JSON.parse(line);
          if (entry.event === 'connection.kicked') {
            const reason = String(entry.reason)
              .replace(/[0-9]+/g, 'N')
              .slice(0, 40);
            kickReasons[reason] = (kickReasons[reason] ?? 0) + 1;
          }
          if (entry.level === 'error') errors.push(line);
        },
      }),
    });
    ({ client: bystander } = await playerInRoom(server, 'Bystander'));
  });
  afterAll(async () => {
    bystander?.close();
    await server?.close();
  });

  const sendV2 = (actor: Actor, message: ClientMessage) => {
    if (message.type === 'hello') actor.helloSent = true;
    let bytes: Uint8Array;
    try {
      bytes = encodeClientMessage(message);
    } catch {
      // The encoder refused (a name over 48 bytes, a bad range): mostly the same message with a
      // short name, sometimes random bytes instead.
      try {
        if (random.next() < 0.2 || !('name' in message)) throw new Error('raw');
        bytes = encodeClientMessage({ ...message, name: Array.from(message.name).slice(0, 8).join('') });
      } catch {
        bytes = random.bytes(random.int(1, 64));
      }
    }
    if (random.next() < 0.05) bytes = bytes.subarray(0, random.int(0, bytes.length)); // truncated
    actor.socket!.send(bytes, { binary: random.next() > 0.02 });
  };

  const v2Message = (actor: Actor): ClientMessage => {
    // Mostly what a client in its state would send (hello first, then the rest), sometimes anything.
    const afterHello = [
      'createRoom',
      'joinRoom',
      'joinRoom',
      'leaveRoom',
      'listRooms',
      'input',
      'input',
      'input',
      'input',
      'ping',
      'ack',
      'resourceRequest',
    ] as const;
    const typical = random.next() < 0.97;
    const kind =
      typical && !actor.greeted
        ? 'hello'
        : typical
          ? random.pick(afterHello)
          : random.pick(['hello', ...afterHello] as const);
    switch (kind) {
      case 'hello':
        return {
          type: 'hello',
          protocol: random.next() < 0.05 ? random.int(0, 255) : 2,
          name: randomName(random),
          ...(random.next() < 0.3 && actor.tokens.length
            ? { token: random.pick(actor.tokens) }
            : random.next() < 0.1
              ? { token: random.bytes(16) }
              : {}),
        };
      case 'createRoom':
        return {
          type: 'createRoom',
          name: randomName(random),
          raceId: random.pick(['city', 'countryside', 'city', 'nope', '../etc', '']),
          laps: random.int(0, 12),
          carModel: random.pick(['arcade', 'classic'] as const),
          maxPlayers: random.int(0, 40),
          bots: random.int(0, 40),
        };
      case 'joinRoom':
        return {
          type: 'joinRoom',
          roomId:
            random.next() < 0.6 && actor.roomIds.length ? random.pick(actor.roomIds) : random.int(0, 50),
          spectate: random.next() < 0.3,
        };
      case 'leaveRoom':
        return { type: 'leaveRoom' };
      case 'listRooms':
        return { type: 'listRooms' };
      case 'input': {
        const count = random.int(1, 8);
        const tick = random.int(0, 2000);
        const inputs = Array.from({ length: count }, (_, i) => ({
          seq: actor.seq + i,
          tick: tick + i,
          throttle: random.int(0, 255),
          brake: random.int(0, 255),
          steer: random.int(-127, 127),
          handbrake: random.next() < 0.2,
          reset: random.next() < 0.05,
        }));
        actor.seq += random.next() < 0.9 ? count : -count;
        return { type: 'input', ackTick: random.int(0, 3000), inputs };
      }
      case 'ping':
        return { type: 'ping', clientTime: random.int(0, 1e9) };
      case 'ack':
        return { type: 'ack', tick: random.int(0, 5000) };
      case 'resourceRequest':
        return {
          type: 'resourceRequest',
          hash:
            random.next() < 0.7 && actor.hashes.length
              ? random.pick(actor.hashes)
              : Buffer.from(random.bytes(8)).toString('hex'),
        };
    }
  };

  const v1Text = (actor: Actor): string => {
    const choice = !actor.greeted && random.next() < 0.97 ? 0 : random.int(0, 9);
    if (choice === 0) actor.helloSent = true;
    if (choice === 0) return '{"c":1,"t":0,"m":{}}';
    if (choice <= 4) return JSON.stringify({ c: 6, t: 0, m: { s: random.int(0, 20), r: 0 } });
    if (choice === 5) return JSON.stringify({ c: 3, t: random.int(0, 1e9), m: {} });
    if (choice === 6) return JSON.stringify({ c: 5, t: 0, m: {} });
    if (choice === 7) return JSON.stringify({ c: 2, t: 0, m: {} });
    if (choice === 8) return JSON.stringify({ c: random.int(-5, 40), t: 'x', m: [] });
    return Buffer.from(random.bytes(random.int(0, 40))).toString('latin1');
  };

  const open = (actor: Actor) => {
    const path = random.pick(['/ws', '/ws', '/ws', '/nvmc', '/', '/nope', '/ws?x=%zz']);
    const headers =
      random.next() < 0.1
        ? { origin: random.pick(['https://evil.example', 'null', 'http://localhost:1']) }
        : undefined;
    const socket = new WebSocket(`ws://127.0.0.1:${server.port}${path}`, {
      autoPong: random.next() < 0.85,
      headers,
    });
    socket.binaryType = 'nodebuffer';
    socket.on('error', () => {});
    socket.on('unexpected-response', (_request, response) => {
      counts[`http_${response.statusCode}`] = (counts[`http_${response.statusCode}`] ?? 0) + 1;
      socket.terminate();
    });
    socket.on('close', (code) => {
      counts[`close_${code}`] = (counts[`close_${code}`] ?? 0) + 1;
      if (actor.socket === socket) actor.socket = undefined;
    });
    socket.on('message', (data: Buffer, isBinary) => {
      if (actor.socket !== socket) return;
      if (!isBinary) {
        actor.greeted ||= data.toString().startsWith('{"c":1,');
        return;
      }
      // What later messages reuse: tokens, room ids, resource hashes. (A snapshot delta-encoded
      // against a tick the actor acknowledged at random does not decode without its baseline: skipped.)
      let message: ServerMessage;
      try {
        message = decodeServerMessage(new Uint8Array(data));
      } catch {
        return;
      }
      counts[message.type] = (counts[message.type] ?? 0) + 1;
      if (message.type === 'welcome') {
        actor.greeted = true;
        if (actor.tokens.length < 4) actor.tokens.push(message.token);
      }
      if (message.type === 'joined') {
        actor.roomIds.push(message.roomId);
        actor.hashes.push(message.raceHash, message.carSpecsHash);
      }
      if (message.type === 'roomList') actor.roomIds.push(...message.rooms.map((room) => room.id));
      actor.roomIds.splice(0, Math.max(0, actor.roomIds.length - 16));
      actor.hashes.splice(0, Math.max(0, actor.hashes.length - 8));
    });
    actor.socket = socket;
    actor.greeted = false;
    actor.helloSent = false;
    actor.protocol = path === '/ws' || path.startsWith('/ws?') ? 'v2' : 'v1';
  };

  const audit = () => {
    const multiplayer = server.multiplayer!;
    const { lobby } = multiplayer.context;
    const connections = multiplayer.connections();
    let members = 0;
    for (const room of lobby.all()) {
      const rosterIds = room
        .roster()
        .map((entry) => entry.carId)
        .sort((a, b) => a - b);
      const carIds = room
        .cars()
        .map((car) => car.id)
        .sort((a, b) => a - b);
      expect(carIds, `room ${room.id}: cars and roster`).toEqual(rosterIds);
      expect(room.players, `room ${room.id}: players within places`).toBeLessThanOrEqual(room.maxPlayers);
      expect(carIds.length, `room ${room.id}: cars within places`).toBeLessThanOrEqual(room.maxPlayers);
      members += room.memberCount;
    }
    expect(members, 'room members are live connections').toBeLessThanOrEqual(connections.length);
    expect(lobby.reservedCars).toBeLessThanOrEqual(limits.maxSimulatedCars!);
    for (const connection of connections) {
      maxQueued.bytes = Math.max(maxQueued.bytes, connection.socket.bufferedAmount);
      // The cap plus one message (a race file is ~20 KB) — never an unbounded queue.
      expect(connection.socket.bufferedAmount).toBeLessThanOrEqual(limits.sendCloseBytes! + 64 * 1024);
    }
  };

  it(`keeps rooms, sessions and queues consistent over ${STEPS} random steps (seed ${SEED})`, async () => {
    for (let step = 0; step < STEPS; step++) {
      const actor = random.pick(actors);
      const action = random.next();
      if (!actor.socket || actor.socket.readyState === WebSocket.CLOSED) {
        open(actor);
      } else if (actor.socket.readyState !== WebSocket.OPEN) {
        // still connecting
      } else if (actor.helloSent && !actor.greeted && random.next() < 0.98) {
        // waiting for its welcome (or LOGIN answer), as a client would
      } else if (action < 0.7) {
        if (actor.protocol === 'v2') sendV2(actor, v2Message(actor));
        else actor.socket.send(v1Text(actor), { binary: random.next() < 0.03 });
      } else if (action < 0.75) {
        actor.socket.close(random.pick([1000, 1001, 4000, 3000]));
      } else if (action < 0.8) {
        actor.socket.terminate();
      } else if (action < 0.83) {
        // A TCP reset mid-session.
        (actor.socket as unknown as { _socket?: { resetAndDestroy(): void } })._socket?.resetAndDestroy();
      } else if (action < 0.86) {
        // Stops reading for good: the server's caps must hold its queue.
        (actor.socket as unknown as { _socket?: { pause(): void } })._socket?.pause();
      } else if (action < 0.9) {
        // Raw bytes at the port: bad upgrade targets, junk, resets before or after the answer.
        const peer = await rawPeer(server.port);
        const junk = random.pick([
          'GET //[ HTTP/1.1\r\nUpgrade: x\r\nConnection: Upgrade\r\n\r\n',
          upgradeRequest('/nowhere'),
          upgradeRequest('/ws', { 'sec-websocket-key': 'short' }),
          Buffer.from(random.bytes(random.int(1, 200))).toString('latin1'),
          '',
        ]);
        if (junk) peer.socket.write(junk, 'latin1');
        if (random.next() < 0.5) peer.socket.resetAndDestroy();
        else setTimeout(() => peer.socket.destroy(), random.int(0, 50));
      } else {
        for (let i = 0; i < random.int(1, 20) && actor.socket.readyState === WebSocket.OPEN; i++) {
          if (actor.protocol === 'v2') sendV2(actor, v2Message(actor));
          else actor.socket.send(v1Text(actor));
          if (!actor.greeted) break; // a burst after the greeting, as a client in a race sends
        }
      }
      if (step % 10 === 0) await new Promise((done) => setTimeout(done, random.int(0, 8)));
      else await new Promise((done) => setImmediate(done));
      if (step % 50 === 0) audit();
    }
    audit();

    // The process is alive and serving; the bystander's race went on tick by tick.
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);

    // Everyone leaves: after the reconnection grace no room holds a player or a member (no ghost).
    for (const actor of actors) actor.socket?.terminate();
    const multiplayer = server.multiplayer!;
    const started = Date.now();
    while (multiplayer.connectionCount > 1 && Date.now() - started < 10_000) {
      await new Promise((done) => setTimeout(done, 20));
    }
    expect(multiplayer.connectionCount).toBe(1); // the bystander
    await new Promise((done) => setTimeout(done, limits.reconnectGraceMs! + 300));
    audit();
    const { lobby, players, addresses } = multiplayer.context;
    for (const room of lobby.all()) {
      const humans = room
        .roster()
        .filter((entry) => !entry.bot)
        .map((entry) => entry.name);
      expect(humans, `room ${room.id}: players left`).toEqual(
        room.name === 'Book race' || !humans.includes('Bystander') ? [] : ['Bystander'],
      );
      expect(room.memberCount, `room ${room.id}: members left`).toBe(humans.length);
    }
    expect(players.size).toBe(1);
    expect(addresses.socketsOf('127.0.0.1')).toBe(1);
    expect((await healthz(server.port)).ok).toBe(true);
    // What the run did, for whoever reads the log of a failing seed.
    console.log(
      JSON.stringify({
        steps: STEPS,
        seed: SEED,
        maxQueuedBytes: maxQueued.bytes,
        counts,
        kickReasons,
      }),
    );
    // Bad input is refused by validation, not by the error boundary: no handler threw.
    expect(errors).toEqual([]);
  });
});
