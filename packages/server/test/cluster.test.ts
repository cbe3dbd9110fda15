import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { followRedirect, joinAnswer, ticksPerServerSecond } from './helpers/follow-redirect';
import { startTestCluster, type TestCluster } from './helpers/test-cluster';
import { V2TestClient } from './helpers/v2-test-client';

// `nvmc start --workers 2` as a library: one port, two worker processes, the primary's directory.
describe('two workers behind one port', () => {
  let cluster: TestCluster;
  let ws: string;
  const clients: V2TestClient[] = [];
  const hello = async (url: string, name = 'Tester', token?: Uint8Array) => {
    const result = await V2TestClient.hello(url, name, token);
    clients.push(result.client);
    return result;
  };
  const createRoom = (client: V2TestClient, name: string) =>
    client.send({
      type: 'createRoom',
      name,
      raceId: 'city',
      laps: 3,
      carModel: 'arcade',
      maxPlayers: 8,
      bots: 0,
    });
  const listed = async (client: V2TestClient) => {
    client.send({ type: 'listRooms' });
    return (await client.nextNew('roomList')).rooms;
  };
  /**
   * Polls a client's room list until `test` holds (the directory spreads within ~0.2 s; up to 300
   * polls only to catch a hang: a loaded machine may keep a worker waiting for seconds).
   */
  const listedUntil = async (client: V2TestClient, test: (names: string[]) => boolean) => {
    for (let i = 0; i < 300; i++) {
      const names = (await listed(client)).map((room) => room.name);
      if (test(names)) return names;
      await new Promise((resolve) => setTimeout(resolve, 100));
    }
    throw new Error('the lobby never showed the rooms');
  };

  beforeAll(async () => {
    cluster = await startTestCluster({ restartDelayMs: 100 });
    ws = cluster.wsUrl;
  }, 60_000);
  afterAll(async () => {
    for (const client of clients) client.close();
    await cluster?.close();
  });

  it('lists the rooms of both workers in one lobby, moves a player between them, ticks both at 60 Hz', async () => {
    const one = await hello(`${ws}?worker=1`, 'One');
    const two = await hello(`${ws}?worker=2`, 'Two');
    createRoom(one.client, 'on-one');
    const roomOne = await one.client.next('joined');
    createRoom(two.client, 'on-two');
    const roomTwo = await two.client.next('joined');
    // Ids of the workers' own series never collide.
    expect(roomOne.roomId).not.toBe(roomTwo.roomId);
    const names = await listedUntil(two.client, (seen) => seen.includes('on-one') && seen.includes('on-two'));
    expect(names).toEqual(expect.arrayContaining(['Book race', 'on-one', 'on-two']));

    // A third player reaches worker 2 and asks for worker 1's room: sent there, same player, in the room.
    const three = await hello(`${ws}?worker=2`, 'Three');
    three.client.send({ type: 'joinRoom', roomId: roomOne.roomId, spectate: false });
    const answer = await joinAnswer(three.client);
    expect(answer).toMatchObject({ type: 'redirect', url: '/ws?worker=1', roomId: roomOne.roomId });
    if (answer.type !== 'redirect') return;
    const moved = await followRedirect(three.client, answer, ws, three.welcome.token, 'Three');
    clients.push(moved.client);
    expect(moved.welcome.playerId).toBe(three.welcome.playerId);
    expect((await moved.client.next('joined')).roomId).toBe(roomOne.roomId);
    // The token that moved is spent: the welcome there carried a new one.
    expect(Buffer.from(moved.welcome.token).equals(Buffer.from(three.welcome.token))).toBe(false);

    // Each worker's room loop runs at the tick rate (room ticks per second of that worker's clock):
    // never faster, and at 60 Hz in at least one of two 1.5 s windows (the other may hold a wait of
    // the loaded machine's, in which the loop dropped ticks).
    const rates = await Promise.all([
      ticksPerServerSecond(one.client, { windowMs: 1500, windows: 2 }),
      ticksPerServerSecond(two.client, { windowMs: 1500, windows: 2 }),
    ]);
    for (const windows of rates) {
      expect(Math.max(...windows), `ticks per second: ${windows.join(', ')}`).toBeGreaterThan(57);
      for (const rate of windows) expect(rate).toBeLessThan(62);
    }
  }, 60_000);

  it('quick-join fills the fullest room across workers to its 8 places and never past them', async () => {
    const joined: number[] = [];
    await Promise.all(
      Array.from({ length: 10 }, async (_, i) => {
        const player = await hello(`${ws}?worker=${(i % 2) + 1}`, `Quick${i}`);
        player.client.send({ type: 'joinRoom', roomId: 0, spectate: false });
        let answer = await joinAnswer(player.client);
        if (answer.type === 'redirect') {
          const moved = await followRedirect(player.client, answer, ws, player.welcome.token, `Quick${i}`);
          clients.push(moved.client);
          answer = await moved.client.next('joined');
        }
        expect(answer.type).toBe('joined');
        if (answer.type === 'joined') joined.push(answer.roomId);
      }),
    );
    const perRoom = new Map<number, number>();
    for (const room of joined) perRoom.set(room, (perRoom.get(room) ?? 0) + 1);
    // The rooms created above have places too; quick-join takes the fullest first: theirs fill up
    // ('on-one' has 2 players, 'on-two' 1, the Book race 0) before a new room opens.
    expect([...perRoom.values()].reduce((a, b) => a + b, 0)).toBe(10);
    const lobby = await listed(clients[0]);
    for (const room of lobby) expect(room.players).toBeLessThanOrEqual(room.maxPlayers);
    expect(lobby.find((room) => room.name === 'on-one')?.players).toBe(8);
  }, 60_000);

  it('labels /metrics by worker and counts both workers in /healthz', async () => {
    const metrics = await (await fetch(new URL('/metrics', cluster.url))).text();
    expect(metrics).toMatch(/^nvmc_rooms\{worker="1"\} \d+$/m);
    expect(metrics).toMatch(/^nvmc_rooms\{worker="2"\} \d+$/m);
    expect(metrics).toMatch(/^nvmc_tick_seconds_bucket\{worker="2",le="\+Inf"\} \d+$/m);
    // One HELP line per family, not one per worker.
    expect(metrics.match(/^# HELP nvmc_rooms /gm)).toHaveLength(1);
    const health = await (await fetch(new URL('/healthz', cluster.url))).json();
    expect(health).toMatchObject({ ok: true, workers: 2 });
  });

  it('restarts a worker that dies; its players get the lobby and a clear message, the other worker goes on', async () => {
    const survivor = await hello(`${ws}?worker=1`, 'Survivor');
    createRoom(survivor.client, 'survives');
    await survivor.client.next('joined');
    const victim = await hello(`${ws}?worker=2`, 'Victim');
    createRoom(victim.client, 'dies');
    const lost = await victim.client.next('joined');
    await listedUntil(survivor.client, (seen) => seen.includes('dies'));
    const pid = cluster.workerPid(2)!;
    process.kill(pid, 'SIGKILL');
    await victim.client.closed;

    // The lobby drops the dead worker's rooms; the survivor's room keeps ticking.
    const names = await listedUntil(survivor.client, (seen) => !seen.includes('dies'));
    expect(names).toContain('survives');
    const before = survivor.client.snapshots().length;
    await survivor.client.nextNew('snapshot', (snapshot) => snapshot.tick > 0);
    expect(survivor.client.snapshots().length).toBeGreaterThan(before);

    // The victim reconnects as its client would (same address, its token): the same player, told
    // the room is gone, in the lobby. Until worker 2 is back the primary answers 503; then it serves.
    await cluster.workerReady(2);
    expect(cluster.workerPid(2)).not.toBe(pid);
    const back = await hello(`${ws}?worker=2`, 'Victim', victim.welcome.token);
    expect(back.welcome.playerId).toBe(victim.welcome.playerId);
    const told = await back.client.next('error');
    expect(told.message).toContain(`room ${lost.roomId} is gone`);
    expect(told.code).toBe(4004);
  }, 60_000);
});
