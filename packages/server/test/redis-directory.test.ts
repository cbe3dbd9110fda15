import { type ChildProcess, spawn } from 'node:child_process';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { followRedirect, joinAnswer } from './helpers/follow-redirect';
import { freePort, startRedis } from './helpers/redis-server';
import { V2TestClient } from './helpers/v2-test-client';

const nodeScript = new URL('./helpers/redis-node.ts', import.meta.url).pathname;
/** A short registration TTL, so a killed node leaves the lobby within the test. */
const ttlMs = 1500;

interface TestNode {
  child: ChildProcess;
  ws: string;
  number: number;
}

async function startNode(redisUrl: string): Promise<TestNode> {
  const port = await freePort();
  const child = spawn(process.execPath, ['--import', 'tsx', nodeScript], {
    env: { ...process.env, NVMC_REDIS: redisUrl, NVMC_PORT: String(port), NVMC_TTL_MS: String(ttlMs) },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  let err = '';
  child.stderr?.on('data', (chunk) => (err += chunk));
  const number = await new Promise<number>((ready, failed) => {
    child.stdout?.on('data', (chunk) => {
      out += chunk;
      const found = /node (\d+) ready/.exec(out);
      if (found) ready(Number(found[1]));
    });
    child.once('exit', (code) => failed(new Error(`the node exited with ${code}: ${err}`)));
  });
  return { child, ws: `ws://127.0.0.1:${port}/ws`, number };
}

// Two nodes on one machine (two ports, one real Redis), each a process of its own.
describe('two nodes sharing a Redis room directory', () => {
  let redis: Awaited<ReturnType<typeof startRedis>>;
  let a: TestNode;
  let b: TestNode;
  const clients: V2TestClient[] = [];
  const hello = async (url: string, name = 'Tester', token?: Uint8Array) => {
    const result = await V2TestClient.hello(url, name, token);
    clients.push(result.client);
    return result;
  };
  const listedUntil = async (client: V2TestClient, test: (ids: number[]) => boolean) => {
    for (let i = 0; i < 100; i++) {
      client.send({ type: 'listRooms' });
      const ids = (await client.nextNew('roomList')).rooms.map((room) => room.id);
      if (test(ids)) return ids;
      await new Promise((resolve) => setTimeout(resolve, 100));
    }
    throw new Error('the lobby never showed what the test waited for');
  };
  /** Joins (quick-join for 0), following a redirect as the client does; the `joined` and the client. */
  const join = async (url: string, name: string, roomId: number) => {
    const player = await hello(url, name);
    player.client.send({ type: 'joinRoom', roomId, spectate: false });
    const answer = await joinAnswer(player.client);
    if (answer.type === 'joined')
      return { joined: answer, client: player.client, welcome: player.welcome, moved: false };
    if (answer.type !== 'redirect') throw new Error(`join failed: ${answer.message}`);
    const moved = await followRedirect(player.client, answer, url, player.welcome.token, name);
    clients.push(moved.client);
    expect(moved.welcome.playerId).toBe(player.welcome.playerId);
    return {
      joined: await moved.client.next('joined'),
      client: moved.client,
      welcome: moved.welcome,
      moved: true,
    };
  };

  beforeAll(async () => {
    redis = await startRedis();
    [a, b] = await Promise.all([startNode(redis.url), startNode(redis.url)]);
  }, 60_000);
  afterAll(async () => {
    for (const client of clients) client.close();
    for (const node of [a, b]) if (node?.child.exitCode === null) node.child.kill('SIGKILL');
    await redis?.stop();
  });

  it('twenty concurrent quick-joins through both nodes fill rooms exactly to their 8 places', async () => {
    const results = await Promise.all(
      Array.from({ length: 20 }, (_, i) => join(i % 2 === 0 ? a.ws : b.ws, `Quick${i}`, 0)),
    );
    const perRoom = new Map<number, number>();
    for (const { joined } of results) perRoom.set(joined.roomId, (perRoom.get(joined.roomId) ?? 0) + 1);
    expect([...perRoom.values()].sort((x, y) => y - x)).toEqual([8, 8, 4]);
    // Some players were sent to the other node to fill a room there.
    expect(results.some((result) => result.moved)).toBe(true);
    for (const { client } of results) client.send({ type: 'leaveRoom' });
  }, 60_000);

  it("lists a room created on node A in node B's lobby; a client of B joining it is sent to A and races there", async () => {
    const creator = await hello(a.ws, 'Creator');
    creator.client.send({
      type: 'createRoom',
      name: 'on-a',
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 4,
      bots: 0,
    });
    const created = await creator.client.next('joined');
    const watcher = await hello(b.ws, 'Watcher');
    await listedUntil(watcher.client, (ids) => ids.includes(created.roomId));

    const visitor = await join(b.ws, 'Visitor', created.roomId);
    expect(visitor.moved).toBe(true);
    expect(visitor.joined.roomId).toBe(created.roomId);
    // It drives there: the room's snapshots carry its car.
    const snapshot = await visitor.client.next('snapshot', (s) =>
      s.cars.some((car) => car.id === visitor.joined.carId),
    );
    expect(snapshot.cars.length).toBe(2);
  }, 60_000);

  it("drops a killed node's rooms from the other node's lobby within the TTL", async () => {
    const owner = await hello(a.ws, 'Owner');
    owner.client.send({
      type: 'createRoom',
      name: 'dies',
      raceId: 'city',
      laps: 1,
      carModel: 'arcade',
      maxPlayers: 4,
      bots: 0,
    });
    await owner.client.next('joined');
    const watcher = await hello(b.ws, 'Watcher');
    const ofA = (ids: number[]) => ids.filter((id) => Math.floor(id / 1_000_000) === a.number % 4000);
    const before = await listedUntil(watcher.client, (ids) => ofA(ids).length > 0);
    expect(ofA(before).length).toBeGreaterThan(0);
    a.child.kill('SIGKILL');
    const after = await listedUntil(watcher.client, (ids) => ofA(ids).length === 0);
    expect(ofA(after)).toEqual([]);
  }, 60_000);
});
