/**
 * `npm run bench:server -- --redis-cost`: what the Redis room directory (`nvmc start --redis`)
 * costs. Two nodes in this process share one real `redis-server` (a free port, no persistence);
 * bot clients quick-join through both in turn, following redirects. Prints the median time from
 * connecting to driving per join with the directory and without it (one node alone, same bots),
 * then, with every room racing, the Redis commands and the redis-server CPU per room-second.
 */
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { performance } from 'node:perf_hooks';
import {
  BotClient,
  BotClientShared,
  createGameServer,
  RedisDirectory,
  racesDir,
  silentLogger,
} from '@nvmc/server';
import { createClient } from 'redis';

const JOINS = 40;
const MEASURE_MS = 5000;

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address() as { port: number };
      probe.close(() => resolve(port));
    });
  });
}

function cpuSeconds(pid: number): number {
  const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return (Number(fields[11]) + Number(fields[12])) / 100;
}

async function node(redisUrl: string | undefined) {
  const port = await freePort();
  const directory = redisUrl
    ? await RedisDirectory.connect({
        url: redisUrl,
        publicUrl: `ws://127.0.0.1:${port}/ws`,
        log: silentLogger,
      })
    : undefined;
  const server = await createGameServer({
    port,
    host: '127.0.0.1',
    clientDir: racesDir,
    multiplayer: {
      racesDir,
      log: silentLogger,
      directory,
      roomIds: directory?.ids,
      playerIds: directory?.ids,
      limits: { maxSocketsPerAddress: 1000, maxConnectionsPerAddress: 2000 },
    },
  });
  const multiplayer = server.multiplayer!;
  directory?.start(() => multiplayer.processState());
  return { server, url: `ws://127.0.0.1:${port}/ws`, rooms: () => multiplayer.context.lobby.size };
}

/**
 * Median ms from connecting to driving over `JOINS` sequential quick-joins through `urls` in turn
 * (the median: each node's first join loads the race and builds a World, hundreds of ms, once).
 */
async function joins(urls: string[]): Promise<{ medianMs: number; p90Ms: number; bots: BotClient[] }> {
  const shared = new BotClientShared();
  const bots: BotClient[] = [];
  const times: number[] = [];
  for (let i = 0; i < JOINS; i++) {
    const started = performance.now();
    const bot = new BotClient({ url: urls[i % urls.length], name: `Join ${i + 1}`, shared });
    await bot.ready;
    times.push(performance.now() - started);
    bots.push(bot);
  }
  times.sort((x, y) => x - y);
  return { medianMs: times[Math.floor(JOINS / 2)], p90Ms: times[Math.floor(JOINS * 0.9)], bots };
}

export async function measureRedisCost(): Promise<Record<string, unknown>[]> {
  const port = await freePort();
  const redis = spawn(
    'redis-server',
    ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
    {
      stdio: ['ignore', 'pipe', 'inherit'],
    },
  );
  await new Promise<void>((ready, failed) => {
    let out = '';
    redis.stdout?.on('data', (chunk) => {
      out += chunk;
      if (out.includes('Ready to accept connections')) ready();
    });
    redis.once('error', failed);
    redis.once('exit', (code) => failed(new Error(`redis-server exited with ${code}`)));
  });
  const redisUrl = `redis://127.0.0.1:${port}`;
  try {
    // Without the directory first: one node, the same bots.
    const alone = await node(undefined);
    const baseline = await joins([alone.url]);
    for (const bot of baseline.bots) bot.close();
    await alone.server.close();

    const a = await node(redisUrl);
    const b = await node(redisUrl);
    const withRedis = await joins([a.url, b.url]);
    const info = createClient({ url: redisUrl });
    await info.connect();
    const commands = async () =>
      Number(/total_commands_processed:(\d+)/.exec(await info.info('stats'))?.[1] ?? 0);
    await new Promise((done) => setTimeout(done, 1000));
    const rooms = a.rooms() + b.rooms();
    const commands0 = await commands();
    const cpu0 = cpuSeconds(redis.pid!);
    const t0 = performance.now();
    await new Promise((done) => setTimeout(done, MEASURE_MS));
    const seconds = (performance.now() - t0) / 1000;
    const commandsRun = (await commands()) - commands0 - 1;
    const redisCpu = cpuSeconds(redis.pid!) - cpu0;
    await info.close();
    for (const bot of withRedis.bots) bot.close();
    await a.server.close();
    await b.server.close();
    const roomSeconds = rooms * seconds;
    return [
      {
        bench: 'server.redis-join',
        joins: JOINS,
        nodes: 2,
        joinMsWithRedis: Math.round(withRedis.medianMs * 100) / 100,
        joinMsAlone: Math.round(baseline.medianMs * 100) / 100,
        directoryMsPerJoin: Math.round((withRedis.medianMs - baseline.medianMs) * 100) / 100,
        joinMsP90WithRedis: Math.round(withRedis.p90Ms * 100) / 100,
        joinMsP90Alone: Math.round(baseline.p90Ms * 100) / 100,
        note: 'connect, hello, quick-join (a Lua script; a redirect and a second hello when the room is on the other node), race fetched, driving',
      },
      {
        bench: 'server.redis-room-second',
        rooms,
        seconds: Math.round(seconds * 10) / 10,
        redisCommandsPerRoomSecond: Math.round((commandsRun / roomSeconds) * 100) / 100,
        redisCpuMicrosPerRoomSecond: Math.round((redisCpu / roomSeconds) * 1e6),
        note: 'steady state: registrations, room lists read every 250 ms by each node, publications when rooms change',
      },
    ];
  } finally {
    redis.kill('SIGTERM');
  }
}
