import { World } from '@nvmc/core';
import { afterEach, describe, expect, it } from 'vitest';
import type { WebSocket } from 'ws';
import type { WorldFactory } from '../../src/rooms/room';
import { closeCode, playerInRoom, rawSocket } from '../helpers/sockets';
import { startTestServer } from '../helpers/test-server';
import { V2TestClient } from '../helpers/v2-test-client';
import { healthz, keepsReceivingSnapshots, rawPeer, statusLine, upgradeRequest } from './attack-helpers';

// Issue 20, "Crashes": each of these exact sequences took the process down. Now the attacker gets
// its answer (or close code), /healthz answers and a bystander's snapshots keep coming tick by tick.

type Server = Awaited<ReturnType<typeof startTestServer>>;
let server: Server | undefined;
afterEach(async () => {
  await server?.close();
  server = undefined;
});

describe('finding 1: an upgrade whose target does not parse', () => {
  it('is answered 400 and the server goes on', async () => {
    server = await startTestServer();
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    const attacker = await rawPeer(server.port);
    attacker.socket.write('GET //[ HTTP/1.1\r\nUpgrade: x\r\nConnection: Upgrade\r\n\r\n');
    const answer = await attacker.until((bytes) => bytes.includes('\r\n\r\n'));
    expect(statusLine(answer)).toBe('HTTP/1.1 400 Bad Request');
    await attacker.closed;
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    // The same target on a plain GET (the request chain) is no crash either.
    const plain = await rawPeer(server.port);
    plain.socket.write('GET //[ HTTP/1.1\r\nhost: x\r\nconnection: close\r\n\r\n');
    await plain.closed;
    expect(statusLine(plain.received())).toMatch(/^HTTP\/1.1 (404|400)/);
    bystander.close();
  });
});

describe('finding 2: a refused upgrade followed by a TCP reset', () => {
  it('survives a reset after the 404 of an unknown path', async () => {
    server = await startTestServer();
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    for (let i = 0; i < 20; i++) {
      const attacker = await rawPeer(server.port);
      attacker.socket.write(upgradeRequest('/not-an-endpoint'));
      const answer = await attacker.until((bytes) => bytes.includes('\r\n\r\n'));
      expect(statusLine(answer)).toBe('HTTP/1.1 404 Not Found');
      attacker.socket.resetAndDestroy();
      // And a reset sent before the answer could even be read.
      const hasty = await rawPeer(server.port);
      hasty.socket.write(upgradeRequest('/not-an-endpoint'));
      hasty.socket.resetAndDestroy();
    }
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });

  it('survives a reset after the 503 of a full server', async () => {
    server = await startTestServer({ limits: { maxConnections: 1 } });
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    for (let i = 0; i < 20; i++) {
      const attacker = await rawPeer(server.port);
      attacker.socket.write(upgradeRequest('/ws'));
      const answer = await attacker.until((bytes) => bytes.includes('\r\n\r\n'));
      expect(statusLine(answer)).toBe('HTTP/1.1 503 Service Unavailable');
      attacker.socket.resetAndDestroy();
    }
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });
});

describe('finding 3: names that grow under NFC normalisation', () => {
  // U+FA6C is 3 bytes of UTF-8; NFC makes it U+242EE, 4 bytes: 16 of them are 48 bytes in, 64 out.
  const growing = '\uFA6C'.repeat(16);

  it('cuts a player name to the field limit: no ghost member, rosters still go out', async () => {
    server = await startTestServer();
    const { client: bystander, joined } = await playerInRoom(server, 'Bystander');
    const { client: attacker, welcome } = await V2TestClient.hello(server.wsUrl, growing);
    expect(welcome.type).toBe('welcome');
    attacker.send({ type: 'joinRoom', roomId: joined.roomId, spectate: false });
    await attacker.next('joined');
    const roster = await bystander.next('roster', (r) => r.cars.length === 4);
    const name = roster.cars.find((car) => !car.bot && car.name !== 'Bystander')?.name ?? '';
    expect(Buffer.byteLength(name)).toBeLessThanOrEqual(48);
    expect(name.normalize('NFC')).toBe(name);
    // Leaving works like anyone's: the roster goes out to the room (it threw before) and the room's
    // members and cars are the bystander's and the bots'.
    attacker.send({ type: 'leaveRoom' });
    await bystander.next('roster', (r) => r.cars.length === 3);
    const room = server.multiplayer!.context.lobby.find(joined.roomId)!;
    expect(room.memberCount).toBe(1);
    expect(room.cars().length).toBe(3);
    attacker.close();
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });

  it('cuts a room name too, so listRooms works for everyone', async () => {
    server = await startTestServer();
    const { client: attacker } = await V2TestClient.hello(server.wsUrl, 'Attacker');
    attacker.send({
      type: 'createRoom',
      name: growing,
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 4,
      bots: 1,
    });
    await attacker.next('joined');
    const { client: other } = await V2TestClient.hello(server.wsUrl, 'Other');
    other.send({ type: 'listRooms' });
    const list = await other.next('roomList');
    const listed = list.rooms.find((room) => room.name !== 'Book race');
    expect(listed).toBeDefined();
    expect(Buffer.byteLength(listed!.name)).toBeLessThanOrEqual(48);
    attacker.close();
    other.close();
  });
});

describe('the error boundary', () => {
  /** The core World, except that a car named "Boom" cannot be added and step throws once `failAt` is set. */
  const fragile = { failStep: false, failNextRemove: false };
  const fragileWorld: WorldFactory = (options) => {
    const world = new World({ ...options, countdownTicks: 30 });
    const addCar = world.addCar.bind(world);
    const step = world.step.bind(world);
    const removeCar = world.removeCar.bind(world);
    return Object.assign(world, {
      addCar: (car: Parameters<World['addCar']>[0]) => {
        if (car.name === 'Boom') throw new Error('addCar refused in this test');
        return addCar(car);
      },
      step: () => {
        if (fragile.failStep) throw new Error('step failed in this test');
        step();
      },
      removeCar: (id: number) => {
        if (fragile.failNextRemove) {
          fragile.failNextRemove = false;
          throw new Error('removeCar failed once in this test');
        }
        removeCar(id);
      },
    });
  };

  it('closes only the connection whose handler threw (1011), and rolls Room.join back', async () => {
    server = await startTestServer({ createWorld: fragileWorld });
    const { client: bystander, joined } = await playerInRoom(server, 'Bystander');
    const room = server.multiplayer!.context.lobby.find(joined.roomId)!;
    const before = { cars: room.cars().length, members: room.memberCount, roster: room.roster().length };
    const { client: attacker } = await V2TestClient.hello(server.wsUrl, 'Boom');
    attacker.send({ type: 'joinRoom', roomId: joined.roomId, spectate: false });
    expect((await attacker.closed).code).toBe(1011);
    expect({ cars: room.cars().length, members: room.memberCount, roster: room.roster().length }).toEqual(
      before,
    );
    expect((await healthz(server.port)).ok).toBe(true);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });

  it('rolls a join back when making room for the new car throws (the bot it replaces cannot leave)', async () => {
    server = await startTestServer({ createWorld: fragileWorld });
    const { client: bystander } = await V2TestClient.hello(server.wsUrl, 'Bystander');
    bystander.send({
      type: 'createRoom',
      name: '',
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 2,
      bots: 1,
    });
    const joined = await bystander.next('joined');
    const room = server.multiplayer!.context.lobby.find(joined.roomId)!;
    const before = {
      cars: room.cars().map((car) => car.id),
      roster: room.roster(),
      members: room.memberCount,
    };
    expect(before.cars.length).toBe(2); // the bystander and one bot
    const { client: joiner } = await V2TestClient.hello(server.wsUrl, 'Joiner');
    fragile.failNextRemove = true; // the bot giving its place up throws, after the joiner's car was added
    joiner.send({ type: 'joinRoom', roomId: joined.roomId, spectate: false });
    expect((await joiner.closed).code).toBe(1011);
    expect({
      cars: room.cars().map((car) => car.id),
      roster: room.roster(),
      members: room.memberCount,
    }).toEqual(before);
    await keepsReceivingSnapshots(bystander);
    bystander.close();
  });

  it('closes a room whose tick throws; the process and the other rooms go on', async () => {
    server = await startTestServer({ createWorld: fragileWorld });
    const { client: bystander } = await playerInRoom(server, 'Bystander');
    const lobby = server.multiplayer!.context.lobby;
    fragile.failStep = true;
    const left = await bystander.next('left', () => true, 5000);
    fragile.failStep = false;
    expect(left.type).toBe('left');
    expect(lobby.list().some((room) => room.name !== 'Book race')).toBe(false);
    expect((await healthz(server.port)).ok).toBe(true);
    const { client: next } = await playerInRoom(server, 'Next');
    await keepsReceivingSnapshots(next);
    bystander.close();
    next.close();
  });
});

describe('v1 book clients', () => {
  it('a handler failure on /nvmc closes that socket with 1011, not the process', async () => {
    server = await startTestServer({ limits: { maxPlayersPerRoom: 16 } });
    const v1 = (await rawSocket(server.v1Url)) as WebSocket;
    const code = closeCode(v1);
    // Make the v1 room's roster throw for this one member: its connection fails, the room does not.
    const room = server.multiplayer!.context.v1Room();
    v1.send(JSON.stringify({ c: 1, t: 0, m: {} }));
    await new Promise((done) => v1.once('message', done));
    const cars = room.cars;
    room.cars = () => {
      throw new Error('cars failed in this test');
    };
    v1.send(JSON.stringify({ c: 3, t: 0, m: {} })); // PING is answered without cars; the next STATE is not
    expect(await code).toBe(1011);
    room.cars = cars;
    expect((await healthz(server.port)).ok).toBe(true);
  });
});
