import { dequantisePosition, type NetInput, quantiseUnit } from '@nvmc/core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ManualTicks, roundTrip } from './helpers/manual-ticks';
import { startTestServer } from './helpers/test-server';
import { V2TestClient } from './helpers/v2-test-client';

type Server = Awaited<ReturnType<typeof startTestServer>>;

/**
 * Queues `ticks` inputs (throttle or not) for the ticks after `fromTick`, in bundles of 8 as the
 * protocol allows, and waits until the server has them: the test then runs those ticks.
 */
async function sendInputs(
  client: V2TestClient,
  fromTick: number,
  ticks: number,
  throttle: number,
  seq0: number,
) {
  const inputs: NetInput[] = Array.from({ length: ticks }, (_, k) => ({
    seq: seq0 + k,
    tick: fromTick + 1 + k,
    throttle: quantiseUnit(throttle),
    brake: 0,
    steer: 0,
    handbrake: false,
    reset: false,
  }));
  const ack = client.snapshots().at(-1)?.tick ?? 0;
  for (let k = 0; k < inputs.length; k += 8) {
    client.send({ type: 'input', ackTick: ack, inputs: inputs.slice(k, k + 8) });
  }
  await roundTrip(client);
  return seq0 + ticks;
}

describe('rooms over /ws (protocol v2)', () => {
  let server: Server;
  // Simulated time: the test runs the rooms' ticks (a snapshot every 3 ticks at 20 Hz).
  let ticks: ManualTicks;
  beforeAll(async () => {
    server = await startTestServer({ idleRoomMs: 60_000 });
    ticks = new ManualTicks(server.multiplayer!);
  });
  afterAll(() => server.close());

  it('welcomes, lists, creates, joins and leaves a room', async () => {
    const { client, welcome } = await V2TestClient.hello(server.wsUrl, 'Ada <b>', undefined, '#1E90FF');
    expect(welcome.playerId).toBeGreaterThan(0);
    expect(welcome.token.length).toBe(16);
    expect(welcome.snapshotRate).toBe(20);
    client.send({
      type: 'createRoom',
      name: 'Test room',
      raceId: 'city',
      laps: 2,
      carModel: 'arcade',
      maxPlayers: 4,
      bots: 2,
    });
    const joined = await client.next('joined');
    expect(joined.carId).toBeGreaterThan(0);
    expect(joined.laps).toBe(2);
    const roster = await client.next('roster');
    // Cleaned name (no markup) and bots filling the empty places up to 2.
    expect(roster.cars.find((c) => c.carId === joined.carId)?.name).toBe('Ada b');
    expect(roster.cars.filter((c) => c.bot).length).toBe(2);
    // The colour of the hello paints the player's car for everyone; bots wear their ids' paints.
    expect(roster.cars.find((c) => c.carId === joined.carId)?.colour).toBe('#1e90ff');
    expect(roster.cars.filter((c) => c.bot).map((c) => c.colour)).toEqual([undefined, undefined]);
    const full = await ticks.until(client.next('snapshot'), 3);
    expect(full.cars.map((c) => c.id)).toContain(joined.carId);
    // The race and car specs are fetched by the hashes joined named.
    client.send({ type: 'resourceRequest', hash: joined.raceHash });
    const race = await client.next('resource');
    expect(race.kind).toBe('race');
    expect(JSON.parse(race.body).format).toBe('nvmc-race/2');
    client.send({ type: 'resourceRequest', hash: joined.carSpecsHash });
    expect((await client.next('resource')).kind).toBe('carSpecs');

    client.send({ type: 'listRooms' });
    const list = await client.next('roomList');
    const mine = list.rooms.find((r) => r.id === joined.roomId);
    expect(mine).toMatchObject({ name: 'Test room', players: 1, bots: 2, maxPlayers: 4, raceId: 'city' });

    client.send({ type: 'leaveRoom' });
    await client.next('left');
    client.send({ type: 'listRooms' });
    const after = (await client.next('roomList')).rooms.find((r) => r.id === joined.roomId);
    expect(after?.players).toBe(0);
    client.close();
  });

  it('two clients in one room see each other; inputs move only their own car', async () => {
    const a = (await V2TestClient.hello(server.wsUrl, 'A')).client;
    const b = (await V2TestClient.hello(server.wsUrl, 'B')).client;
    a.send({
      type: 'createRoom',
      name: '',
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 2,
      bots: 0,
    });
    const joinedA = await a.next('joined');
    b.send({ type: 'joinRoom', roomId: joinedA.roomId, spectate: false });
    const joinedB = await b.next('joined');
    expect(joinedB.roomId).toBe(joinedA.roomId);
    const seenByA = await ticks.until(
      a.next('snapshot', (s) => s.cars.length === 2),
      6,
    );
    const seenByB = await ticks.until(
      b.next('snapshot', (s) => s.cars.length === 2),
      6,
    );
    expect(seenByA.cars.map((c) => c.id).sort()).toEqual([joinedA.carId, joinedB.carId].sort());
    expect(seenByB.cars.map((c) => c.id).sort()).toEqual([joinedA.carId, joinedB.carId].sort());

    // Run the countdown (30 ticks in these tests) out, then only A drives, for 45 ticks.
    const racing = await ticks.until(
      a.next('snapshot', (s) => s.status.phase === 'racing'),
      40,
    );
    const startA = racing.cars.find((c) => c.id === joinedA.carId)!;
    const startB = racing.cars.find((c) => c.id === joinedB.carId)!;
    await sendInputs(a, racing.tick, 45, 1, 1);
    const later = await ticks.until(
      a.next('snapshot', (s) => s.tick >= racing.tick + 45),
      50,
    );
    const endA = later.cars.find((c) => c.id === joinedA.carId)!;
    const endB = later.cars.find((c) => c.id === joinedB.carId)!;
    const moved = (p: typeof startA, q: typeof startA) =>
      Math.hypot(dequantisePosition(q.x - p.x), dequantisePosition(q.z - p.z));
    expect(moved(startA, endA)).toBeGreaterThan(1);
    expect(moved(startB, endB)).toBeLessThan(0.01);
    // Inputs seq 1…45 are stamped racing.tick + 1…45; an input stamped T drives the step to T + 1, so
    // the snapshot of racing.tick + 45 has applied them up to seq 44.
    expect(later.lastInputSeq).toBe(44);
    a.close();
    b.close();
  }, 9000);

  it('delta snapshots rebuild exactly the full state a fresh full snapshot shows', async () => {
    const { client } = await V2TestClient.hello(server.wsUrl, 'Delta');
    client.send({
      type: 'createRoom',
      name: '',
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 8,
      bots: 7,
    });
    const joined = await client.next('joined');
    const first = await ticks.until(client.next('snapshot'), 3);
    expect(first.baseTick).toBeNull();
    // Deltas against acknowledged snapshots follow.
    const delta = await ticks.until(
      client.next('snapshot', (s) => s.baseTick !== null),
      12,
    );
    expect(delta.tick).toBeGreaterThan(first.tick);
    // A second client that never acknowledges gets every snapshot in full: compare tick by tick.
    const { client: watcher } = await V2TestClient.hello(server.wsUrl, 'Watcher');
    watcher.autoAck = false;
    watcher.send({ type: 'joinRoom', roomId: joined.roomId, spectate: true });
    await watcher.next('joined');
    await ticks.until(watcher.next('snapshot'), 3);
    let compared = 0;
    while (compared < 20) {
      const full = await ticks.until(watcher.next('snapshot'), 3);
      expect(full.baseTick).toBeNull();
      const rebuilt =
        client.baselines.get(full.tick) ??
        (await ticks.until(
          client.next('snapshot', (s) => s.tick === full.tick),
          3,
        ));
      expect(client.snapshots().find((s) => s.tick === full.tick)?.baseTick).not.toBeNull();
      expect({ tick: rebuilt.tick, status: rebuilt.status, cars: rebuilt.cars }).toEqual({
        tick: full.tick,
        status: full.status,
        cars: full.cars,
      });
      compared++;
    }
    expect(compared).toBe(20);
    // Delta frames are smaller than full ones.
    const deltaBytes = client.snapshotBytes.slice(2);
    const fullBytes = watcher.snapshotBytes.slice(1);
    const median = (xs: number[]) => [...xs].sort((p, q) => p - q)[Math.floor(xs.length / 2)];
    expect(median(deltaBytes)).toBeLessThan(median(fullBytes));
    client.close();
    watcher.close();
  }, 9000);

  it('quick join puts players together; a full room refuses one more', async () => {
    const first = (await V2TestClient.hello(server.wsUrl, 'Q1')).client;
    first.send({
      type: 'createRoom',
      name: 'Tiny',
      raceId: 'city',
      laps: 1,
      carModel: 'classic',
      maxPlayers: 1,
      bots: 0,
    });
    const joined = await first.next('joined');
    expect(joined.carModel).toBe('classic');
    const second = (await V2TestClient.hello(server.wsUrl, 'Q2')).client;
    second.send({ type: 'joinRoom', roomId: joined.roomId, spectate: false });
    const refused = await second.next('error');
    expect(refused.code).toBe(4003);
    second.send({ type: 'joinRoom', roomId: 999_999, spectate: false });
    expect((await second.next('error')).code).toBe(4004);
    second.send({ type: 'joinRoom', roomId: 0, spectate: false });
    const quick = await second.next('joined');
    const third = (await V2TestClient.hello(server.wsUrl, 'Q3')).client;
    third.send({ type: 'joinRoom', roomId: 0, spectate: false });
    expect((await third.next('joined')).roomId).toBe(quick.roomId);
    for (const c of [first, second, third]) c.close();
  });
});

describe('snapshot rate', () => {
  it('is configurable from 10 to 60 Hz and refuses other values', async () => {
    await expect(startTestServer({ rates: { snapshotHz: 7 } })).rejects.toThrow(/snapshotHz 7/);
    const server = await startTestServer({ rates: { snapshotHz: 60 } });
    const ticks = new ManualTicks(server.multiplayer!);
    try {
      const { client, welcome } = await V2TestClient.hello(server.wsUrl, 'Fast');
      expect(welcome.snapshotRate).toBe(60);
      client.send({ type: 'joinRoom', roomId: 0, spectate: false });
      const first = await ticks.until(client.next('snapshot'), 2);
      // One snapshot per tick: half a simulated second (30 ticks) gives 30 more, on consecutive ticks.
      await ticks.until(
        client.next('snapshot', (s) => s.tick === first.tick + 30),
        35,
      );
      const received = client
        .snapshots()
        .map((s) => s.tick)
        .filter((tick) => tick <= first.tick + 30);
      expect(received).toEqual(Array.from({ length: 31 }, (_, i) => first.tick + i));
      client.close();
    } finally {
      await server.close();
    }
  });
});
