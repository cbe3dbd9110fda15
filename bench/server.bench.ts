/**
 * `npm run bench:server`: the multiplayer server under load on loopback. For each trial a fresh
 * server runs in this process and a child process connects headless bot clients (`BotClient`, the
 * same as `nvmc bots`, 8 per quick-joined room) through protocol v2. Over a measuring window it
 * records every room tick's duration, each room's achieved tick rate, payload bytes in and out, the
 * server's CPU, main-thread busy share and memory, and prints one JSON line per trial (64, 256, 1000
 * clients), then the ceiling (most clients with every room at 60 Hz and tick p99 < 8 ms, searched room
 * by room), then what the book's v1 JSON STATE would need for the same rooms. An unmeasured warm-up
 * trial runs first (`--warmup-seconds`, default 60; see WARMUP_CLIENTS).
 *
 * Options: `--clients N` (one trial only, for profiling), `--warmup-seconds S` (0: none).
 * Issue 19: `--workers 1,2` measures the ceiling for each worker count in one run (`1`: the server
 * in this process as above; more: `nvmc start --workers N`'s primary and worker processes, one
 * cluster kept for all trials of that count so its JIT warms up once), printing
 * `{"bench":"server.ceiling","workers":N,…}`; `--fixed-trials K` then runs the 1000-client trial K
 * times with the default worker count (`server.fixed`); `--search-seconds S` bounds each search
 * (default 270); `--redis-cost` measures the Redis room directory's cost per join and room-second.
 * `--load-cpu-prof-dir DIR` writes the load generator's CPU profiles there (`node --cpu-prof`; profile
 * the server by running this file with `node --cpu-prof`). Each trial reports the load generator's
 * CPU per client and second of play (`loadCpuMsPerClientSecond`) beside the server's per room tick,
 * and the generator notes on stderr how many snapshots its bots found decoded already.
 * `npm run bench:server` runs it with the young generation `npm start` gives the server
 * (`--max-semi-space-size=64`, see packages/cli/bin/nvmc.js); the warm-up line reports the flags.
 * Child role: `tsx bench/server.bench.ts --load URL COUNT` (prints {"ready":…} once connected).
 */
import { type ChildProcess, spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { monitorEventLoopDelay, performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { World } from '@nvmc/core';
import {
  BotClient,
  BotClientShared,
  type Cluster,
  createGameServer,
  defaultWorkerCount,
  racesDir,
  silentLogger,
  startCluster,
  v1StateFrame,
} from '@nvmc/server';
import { measureRedisCost } from './server-redis-cost';

// A full collection before each measuring window, so one trial's garbage is not collected in the next's.
setFlagsFromString('--expose_gc');
const collectGarbage = runInNewContext('gc') as () => void;

const TICK_HZ = 60;
const SNAP_HZ = 20;
const PER_ROOM = 8;
/** After the last client joined, settle this long (and until every room is racing) before measuring. */
const SETTLE_MS = 3000;
/**
 * Before the trials, one unmeasured run of WARMUP_CLIENTS for `--warmup-seconds` (default 60): V8 keeps
 * re-optimising planck's solver for a minute or more (a rare contact path deoptimises a function, its
 * recompilation takes 50–200 ms of a background thread), which a server that has run for a while has
 * long finished. Without it the first trials measure the JIT, not the server (0.65 against 0.42 ms of
 * CPU per room tick at 128 clients). The trials still start every room from the grid.
 */
const WARMUP_CLIENTS = 256;
const MEASURE_MS = 5000;
/** A half-second countdown, so the measured ticks are racing ticks (the real load), not cars on the grid. */
const COUNTDOWN_TICKS = 30;

async function loadGenerator(url: string, count: number): Promise<void> {
  const shared = new BotClientShared();
  const bots: BotClient[] = [];
  // Connect in waves so the handshakes do not all land in one event-loop turn.
  for (let i = 0; i < count; i++) {
    bots.push(new BotClient({ url, name: `Load ${i + 1}`, shared }));
    if (i % 50 === 49) await new Promise((done) => setTimeout(done, 20));
  }
  const timeout = new Promise((done) => setTimeout(done, 60_000));
  const results = await Promise.race([
    Promise.allSettled(bots.map((bot) => bot.ready)),
    timeout.then(() => null),
  ]);
  const ready = results ? results.filter((r) => r.status === 'fulfilled').length : 0;
  process.stdout.write(`${JSON.stringify({ ready, failed: count - ready })}\n`);
  process.once('SIGTERM', () => {
    // How often a bot found its snapshot decoded already by another bot of its room (stderr: a note).
    let snapshots = 0;
    let sharedDecodes = 0;
    for (const bot of bots) {
      snapshots += bot.stats.snapshots;
      sharedDecodes += bot.stats.sharedDecodes;
    }
    process.stderr.write(`${JSON.stringify({ loadGenerator: { snapshots, sharedDecodes } })}\n`);
    for (const bot of bots) bot.close();
    setTimeout(() => process.exit(0), 300);
  });
}

interface Trial {
  workers?: number;
  roomsPerWorker?: number[];
  bench: 'server.load';
  clients: number;
  rooms: number;
  tickHz: number;
  snapHz: number;
  tickMsP50: number;
  tickMsP99: number;
  roomsBelow60Hz: number;
  minRoomTickHz: number;
  downBytesPerClientPerSec: number;
  upBytesPerClientPerSec: number;
  cpuPct: number;
  rssMB: number;
  loadCpuPct: number;
  /**
   * The load generator's CPU per client and second of play (60 room ticks), ms: what a bot client
   * costs, whatever the contention (a slowed room sends fewer snapshots, so the figure is per tick
   * its room ran, not per second of the clock).
   */
  loadCpuMsPerClientSecond: number;
  /** The machine's 1-minute load average during the trial (other work on the shared cores). */
  loadAvg1: number;
  ticksDropped: number;
  /** Event-loop delay over the window (stalls: GC, the OS giving the cores to other jobs), ms. */
  loopDelayP99Ms: number;
  loopDelayMaxMs: number;
  /** Share of the window the server's event loop (the main thread) was busy, 0–1. */
  mainThreadBusy: number;
  /** Server CPU per room tick (sim, snapshots, sockets, everything), ms: what a tick costs whatever the contention. */
  cpuMsPerRoomTick: number;
  clientsReady: number;
  v1DownBytesPerClientPerSec: number;
}

function percentile(sorted: number[], p: number): number {
  if (sorted.length === 0) return 0;
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))];
}

const round = (x: number, digits = 2) => Math.round(x * 10 ** digits) / 10 ** digits;

/** CPU seconds (user + system) a process has used, from /proc (Linux). */
function processCpuSeconds(pid: number): number {
  try {
    const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
    return (Number(fields[11]) + Number(fields[12])) / 100;
  } catch {
    return 0;
  }
}

function waitForLine(child: ChildProcess): Promise<{ ready: number; failed: number }> {
  return new Promise((resolve, reject) => {
    let buffer = '';
    child.stdout?.on('data', (chunk: Buffer) => {
      buffer += chunk.toString();
      const newline = buffer.indexOf('\n');
      if (newline >= 0) resolve(JSON.parse(buffer.slice(0, newline)));
    });
    child.once('exit', (code) => reject(new Error(`load generator exited with ${code}`)));
  });
}

/** The load generator, connected: its process and how many bots joined. */
async function startLoad(url: string, clients: number) {
  const profileDir = option('--load-cpu-prof-dir');
  const child = spawn(
    process.execPath,
    [
      // The young generation nvmc's bin and `npm start` give the server and `nvmc bots` (see bin/nvmc.js).
      '--max-semi-space-size=64',
      ...(profileDir ? ['--cpu-prof', `--cpu-prof-dir=${profileDir}`] : []),
      '--import',
      'tsx',
      fileURLToPath(import.meta.url),
      '--load',
      url,
      String(clients),
    ],
    { stdio: ['ignore', 'pipe', 'inherit'] },
  );
  const { ready } = await waitForLine(child);
  return { child, ready };
}

const benchLimits = {
  maxConnections: 5000,
  maxRooms: 1000,
  maxSocketsPerAddress: 5000,
  maxConnectionsPerAddress: 5000,
  maxSimulatedCars: 8000,
};

/** One cluster per worker count, kept across its trials (rooms of a finished trial close after 1 s empty). */
const clusters = new Map<number, Cluster>();
async function clusterOf(workers: number): Promise<Cluster> {
  const existing = clusters.get(workers);
  if (existing) return existing;
  const cluster = await startCluster({
    workers,
    port: 0,
    log: silentLogger,
    server: {
      clientDir: racesDir,
      racesDir,
      bots: 0,
      snapshotHz: SNAP_HZ,
      sourceMaps: false,
      quiet: true,
      limits: benchLimits,
      countdownTicks: COUNTDOWN_TICKS,
      idleRoomMs: 1000,
      openV1Room: false,
    },
  });
  clusters.set(workers, cluster);
  return cluster;
}

/** `trial` for `workers` > 1: the same load and window, the figures gathered from the worker processes. */
async function clusterTrial(workers: number, clients: number, settleMs = SETTLE_MS): Promise<Trial> {
  const cluster = await clusterOf(workers);
  const rooms = async () => (await cluster.stats(false)).flatMap((stats) => stats.rooms);
  // The previous trial's rooms close once empty.
  const emptyDeadline = performance.now() + 30_000;
  while ((await rooms()).length > 0 && performance.now() < emptyDeadline) {
    await new Promise((done) => setTimeout(done, 200));
  }
  const { child, ready } = await startLoad(`ws://127.0.0.1:${cluster.port}/ws`, clients);
  try {
    await new Promise((done) => setTimeout(done, settleMs));
    const settleDeadline = performance.now() + 30_000;
    while ((await rooms()).some((room) => room.phase !== 'racing') && performance.now() < settleDeadline) {
      await new Promise((done) => setTimeout(done, 100));
    }
    const catchUpDeadline = performance.now() + 5000;
    do {
      await new Promise((done) => setTimeout(done, 100));
    } while ((await rooms()).some((room) => room.owed > 1) && performance.now() < catchUpDeadline);
    const before = await cluster.stats(true);
    const primaryCpu0 = process.cpuUsage();
    const loadCpu0 = processCpuSeconds(child.pid!);
    const t0 = performance.now();
    await new Promise((done) => setTimeout(done, MEASURE_MS));
    const after = await cluster.stats(false);
    const seconds = (performance.now() - t0) / 1000;
    const primaryCpu = process.cpuUsage(primaryCpu0);
    const loadCpu = processCpuSeconds(child.pid!) - loadCpu0;
    const start = new Map(before.flatMap((stats) => stats.rooms.map((room) => [room.id, room])));
    let below = 0;
    let dropped = 0;
    let ticksRun = 0;
    let minHz = Number.POSITIVE_INFINITY;
    let workerCpuMicros = 0;
    let bytesOut = 0;
    let bytesIn = 0;
    let rss = 0;
    const busy: number[] = [];
    const roomsPerWorker: number[] = [];
    const tickSamples: number[] = [];
    for (const stats of after) {
      const earlier = before.find((b) => b.slot === stats.slot);
      if (!earlier) continue;
      workerCpuMicros += stats.cpuMicros - earlier.cpuMicros;
      bytesOut += stats.bytesOut - earlier.bytesOut;
      bytesIn += stats.bytesIn - earlier.bytesIn;
      rss += stats.rssBytes;
      const active = stats.eventLoop.active - earlier.eventLoop.active;
      const idle = stats.eventLoop.idle - earlier.eventLoop.idle;
      busy.push(active / Math.max(1e-9, active + idle));
      roomsPerWorker.push(stats.rooms.length);
      for (const ms of stats.tickMs) tickSamples.push(ms);
      for (const room of stats.rooms) {
        const first = start.get(room.id) ?? { ticks: 0, dropped: 0 };
        dropped += room.dropped - first.dropped;
        ticksRun += room.ticks - first.ticks;
        const hz = (room.ticks - first.ticks) / seconds;
        minHz = Math.min(minHz, hz);
        if (hz < TICK_HZ * 0.98) below++;
      }
    }
    tickSamples.sort((a, b) => a - b);
    const perClient = (bytes: number) => round(bytes / Math.max(1, ready) / seconds, 0);
    const serverCpuMicros = workerCpuMicros + primaryCpu.user + primaryCpu.system;
    return {
      bench: 'server.load',
      workers,
      roomsPerWorker,
      clients,
      rooms: roomsPerWorker.reduce((a, b) => a + b, 0),
      tickHz: TICK_HZ,
      snapHz: SNAP_HZ,
      tickMsP50: round(percentile(tickSamples, 50), 3),
      tickMsP99: round(percentile(tickSamples, 99), 3),
      roomsBelow60Hz: below,
      minRoomTickHz: round(Number.isFinite(minHz) ? minHz : 0, 1),
      downBytesPerClientPerSec: perClient(bytesOut),
      upBytesPerClientPerSec: perClient(bytesIn),
      // Every worker and the primary (which only routes connections and answers the directory).
      cpuPct: round((serverCpuMicros / 1e6 / seconds) * 100, 0),
      rssMB: round(rss / 2 ** 20, 0),
      loadCpuPct: round((loadCpu / seconds) * 100, 0),
      loadCpuMsPerClientSecond: round(
        (loadCpu * 1000) /
          Math.max(
            1e-9,
            (ready * ticksRun) /
              Math.max(
                1,
                roomsPerWorker.reduce((a, b) => a + b, 0),
              ) /
              TICK_HZ,
          ),
        3,
      ),
      loadAvg1: round(loadavg()[0], 1),
      ticksDropped: dropped,
      loopDelayP99Ms: 0,
      loopDelayMaxMs: 0,
      mainThreadBusy: round(Math.max(0, ...busy), 2),
      cpuMsPerRoomTick: round(serverCpuMicros / 1000 / Math.max(1, ticksRun), 3),
      clientsReady: ready,
      v1DownBytesPerClientPerSec: 0,
    } as Trial;
  } finally {
    child.kill('SIGTERM');
    await new Promise((done) => child.once('exit', done));
  }
}

async function trial(clients: number, settleMs = SETTLE_MS, workers = 1): Promise<Trial> {
  if (workers > 1) return clusterTrial(workers, clients, settleMs);
  const tickSamples: number[] = [];
  let measuring = false;
  const server = await createGameServer({
    port: 0,
    host: '127.0.0.1',
    clientDir: racesDir, // nothing of the client is needed; any folder will do
    multiplayer: {
      racesDir,
      log: silentLogger,
      rates: { tickHz: TICK_HZ, snapshotHz: SNAP_HZ },
      // Every bot client connects from loopback: the per-address caps (issue 20) would stop them at 32.
      limits: {
        maxConnections: 5000,
        maxRooms: 1000,
        maxSocketsPerAddress: 5000,
        maxConnectionsPerAddress: 5000,
        maxSimulatedCars: 8000,
      },
      createWorld: ({ race, seed, laps, carModel }) =>
        new World({ race, seed, laps, carModel, countdownTicks: COUNTDOWN_TICKS }),
      onRoomTick: (_room, ms) => {
        if (measuring) tickSamples.push(ms);
      },
    },
  });
  const multiplayer = server.multiplayer!;
  let load: Awaited<ReturnType<typeof startLoad>> | undefined;
  try {
    load = await startLoad(`ws://127.0.0.1:${server.port}/ws`, clients);
    const { child, ready } = load;
    await new Promise((done) => setTimeout(done, settleMs));
    const rooms = multiplayer.context.lobby.all();
    const settleDeadline = performance.now() + 30_000;
    while (rooms.some((room) => room.phase() !== 'racing') && performance.now() < settleDeadline) {
      await new Promise((done) => setTimeout(done, 100));
    }
    collectGarbage();
    // Let the rooms catch up the ticks the collection held back before the window opens: a loaded
    // server has little time to spare for a backlog, so wait until every room is on time (at most
    // one tick owed) or 5 s have passed, rather than a fixed moment.
    const catchUpDeadline = performance.now() + 5000;
    do {
      await new Promise((done) => setTimeout(done, 100));
    } while (
      rooms.some((room) => (multiplayer.loop.owed(room.id) ?? 0) > 1) &&
      performance.now() < catchUpDeadline
    );
    const loopDelay = monitorEventLoopDelay({ resolution: 5 });
    loopDelay.enable();
    const startProgress = new Map(rooms.map((room) => [room.id, multiplayer.loop.progress(room.id)!]));
    const { metrics } = multiplayer.context;
    const bytesOut0 = metrics.bytesOut;
    const bytesIn0 = metrics.bytesIn;
    const cpu0 = process.cpuUsage();
    const busy0 = performance.eventLoopUtilization();
    const loadCpu0 = processCpuSeconds(child.pid!);
    const t0 = performance.now();
    measuring = true;
    // Sample what a v1 STATE of each room would weigh, once a second.
    let v1Bytes = 0;
    let v1Samples = 0;
    const sampler = setInterval(() => {
      for (const room of rooms) {
        v1Bytes += Buffer.byteLength(v1StateFrame(room.cars(), Date.now()));
        v1Samples++;
      }
    }, 1000);
    await new Promise((done) => setTimeout(done, MEASURE_MS));
    measuring = false;
    clearInterval(sampler);
    loopDelay.disable();
    const seconds = (performance.now() - t0) / 1000;
    const cpu = process.cpuUsage(cpu0);
    const busy = performance.eventLoopUtilization(busy0);
    const loadCpu = processCpuSeconds(child.pid!) - loadCpu0;
    let below = 0;
    let dropped = 0;
    let ticksRun = 0;
    let minHz = Number.POSITIVE_INFINITY;
    for (const room of rooms) {
      const progress = multiplayer.loop.progress(room.id);
      const before = startProgress.get(room.id) ?? { ticks: 0, dropped: 0 };
      dropped += progress ? progress.dropped - before.dropped : 0;
      const hz = progress ? (progress.ticks - before.ticks) / seconds : 0;
      ticksRun += progress ? progress.ticks - before.ticks : 0;
      minHz = Math.min(minHz, hz);
      if (hz < TICK_HZ * 0.98) below++;
    }
    tickSamples.sort((a, b) => a - b);
    const perClient = (bytes: number) => round(bytes / Math.max(1, ready) / seconds, 0);
    return {
      bench: 'server.load',
      clients,
      rooms: rooms.length,
      tickHz: TICK_HZ,
      snapHz: SNAP_HZ,
      tickMsP50: round(percentile(tickSamples, 50), 3),
      tickMsP99: round(percentile(tickSamples, 99), 3),
      roomsBelow60Hz: below,
      minRoomTickHz: round(Number.isFinite(minHz) ? minHz : 0, 1),
      downBytesPerClientPerSec: perClient(metrics.bytesOut - bytesOut0),
      upBytesPerClientPerSec: perClient(metrics.bytesIn - bytesIn0),
      cpuPct: round(((cpu.user + cpu.system) / 1e6 / seconds) * 100, 0),
      rssMB: round(process.memoryUsage().rss / 2 ** 20, 0),
      loadCpuPct: round((loadCpu / seconds) * 100, 0),
      loadCpuMsPerClientSecond: round(
        (loadCpu * 1000) / Math.max(1e-9, (ready * ticksRun) / Math.max(1, rooms.length) / TICK_HZ),
        3,
      ),
      loadAvg1: round(loadavg()[0], 1),
      ticksDropped: dropped,
      loopDelayP99Ms: round(loopDelay.percentile(99) / 1e6, 1),
      loopDelayMaxMs: round(loopDelay.max / 1e6, 1),
      mainThreadBusy: round(busy.utilization, 2),
      cpuMsPerRoomTick: round((cpu.user + cpu.system) / 1000 / Math.max(1, ticksRun), 3),
      clientsReady: ready,
      // Every player of a room gets the room's STATE at the snapshot rate.
      v1DownBytesPerClientPerSec: v1Samples ? round((v1Bytes / v1Samples) * SNAP_HZ, 0) : 0,
    };
  } finally {
    if (load) {
      const { child } = load;
      child.kill('SIGTERM');
      await new Promise((done) => child.once('exit', done));
    }
    await server.close();
  }
}

const healthy = (t: Trial) => t.clientsReady === t.clients && t.roomsBelow60Hz === 0 && t.tickMsP99 < 8;

/** `--name VALUE` of the command line, or undefined. */
function option(name: string): string | undefined {
  const at = process.argv.indexOf(name);
  return at >= 0 ? process.argv[at + 1] : undefined;
}

/**
 * The ceiling on whole rooms for one worker count, up to the 1000-client target: a 1000-client probe
 * first (each failed probe gets two retries: other jobs share the cores), then bisection below it
 * for `budgetMs` after that probe.
 */
async function ceilingFor(
  workers: number,
  budgetMs: number,
): Promise<{ low: number; best?: Trial; resolved: boolean; loadAvgs: number[] }> {
  const maxRooms = Math.ceil(1000 / PER_ROOM);
  let best: Trial | undefined;
  const loadAvgs: number[] = [];
  const probe = async (rooms: number): Promise<boolean> => {
    let result = await trial(rooms * PER_ROOM, SETTLE_MS, workers);
    loadAvgs.push(result.loadAvg1);
    console.log(JSON.stringify({ ...result, bench: 'server.ceiling-probe', workers }));
    for (let retry = 1; retry <= 2 && !healthy(result); retry++) {
      result = await trial(rooms * PER_ROOM, SETTLE_MS, workers);
      loadAvgs.push(result.loadAvg1);
      console.log(JSON.stringify({ ...result, bench: 'server.ceiling-probe', workers, retry }));
    }
    if (healthy(result) && (!best || result.clients > best.clients)) best = result;
    return healthy(result);
  };
  if (await probe(maxRooms)) return { low: maxRooms, best, resolved: true, loadAvgs };
  const started = performance.now();
  let low = 0;
  let high = maxRooms;
  while (high - low > 1 && performance.now() - started < budgetMs) {
    const rooms = Math.floor((low + high) / 2);
    if (await probe(rooms)) low = rooms;
    else high = rooms;
  }
  return { low, best, resolved: high - low <= 1, loadAvgs };
}

/** Issue 19's run: the ceiling per worker count, then the fixed 1000-client trials. */
async function workersRun(workerCounts: number[], warmupSeconds: number): Promise<void> {
  const budgetMs = Number(option('--search-seconds') ?? 270) * 1000;
  for (const workers of workerCounts) {
    if (warmupSeconds > 0) {
      const warm = await trial(WARMUP_CLIENTS, warmupSeconds * 1000, workers);
      console.log(JSON.stringify({ ...warm, bench: 'server.warmup', workers, warmupSeconds }));
    }
    const { low, best, resolved, loadAvgs } = await ceilingFor(workers, budgetMs);
    console.log(
      JSON.stringify({
        bench: 'server.ceiling',
        workers,
        clients: low * PER_ROOM,
        rooms: low,
        resolvedToRooms: resolved,
        criterion:
          'every room at 60 Hz (>= 58.8 achieved) and room tick p99 < 8 ms; searched up to 1000 clients',
        cpuMsPerRoomTick: best?.cpuMsPerRoomTick ?? null,
        tickMsP99: best?.tickMsP99 ?? null,
        cpuPct: best?.cpuPct ?? null,
        loadCpuPct: best?.loadCpuPct ?? null,
        roomsPerWorker: best?.roomsPerWorker ?? null,
        // The machine's 1-minute load average in each probe (other jobs on the shared cores).
        loadAvg1: loadAvgs,
      }),
    );
  }
  const fixedTrials = Number(option('--fixed-trials') ?? 0);
  if (fixedTrials > 0) {
    const workers = Number(option('--fixed-workers') ?? defaultWorkerCount);
    if (warmupSeconds > 0 && !workerCounts.includes(workers)) {
      const warm = await trial(WARMUP_CLIENTS, warmupSeconds * 1000, workers);
      console.log(JSON.stringify({ ...warm, bench: 'server.warmup', workers, warmupSeconds }));
    }
    const slowest: number[] = [];
    const loadAvgs: number[] = [];
    let held = 0;
    for (let i = 0; i < fixedTrials; i++) {
      const result = await trial(1000, SETTLE_MS, workers);
      console.log(JSON.stringify({ ...result, bench: 'server.fixed-trial', workers, trial: i + 1 }));
      slowest.push(result.minRoomTickHz);
      loadAvgs.push(result.loadAvg1);
      if (result.clientsReady === 1000 && result.roomsBelow60Hz === 0) held++;
    }
    console.log(
      JSON.stringify({
        bench: 'server.fixed',
        clients: 1000,
        workers,
        trials: fixedTrials,
        held,
        slowestRoomHz: slowest,
        loadAvg1: loadAvgs,
      }),
    );
  }
  for (const cluster of clusters.values()) await cluster.close();
}

async function main(): Promise<void> {
  const warmupAt = process.argv.indexOf('--warmup-seconds');
  const warmupSeconds = warmupAt >= 0 ? Number(process.argv[warmupAt + 1]) : 60;
  if (!Number.isFinite(warmupSeconds) || warmupSeconds < 0)
    throw new Error(`--warmup-seconds: expected a number of seconds >= 0, got ${process.argv[warmupAt + 1]}`);
  if (process.argv.includes('--redis-cost')) {
    for (const line of await measureRedisCost()) console.log(JSON.stringify(line));
    return;
  }
  const workersOption = option('--workers');
  if (workersOption !== undefined && option('--clients') !== undefined) {
    // One trial with the first worker count (for profiling).
    const workers = Number(workersOption.split(',')[0]);
    console.log(JSON.stringify(await trial(Number(option('--clients')), SETTLE_MS, workers)));
    for (const cluster of clusters.values()) await cluster.close();
    return;
  }
  if (workersOption === undefined && option('--fixed-trials') !== undefined) {
    await workersRun([], warmupSeconds);
    return;
  }
  if (workersOption !== undefined) {
    const counts = workersOption.split(',').map(Number);
    if (counts.some((n) => !Number.isInteger(n) || n < 1 || n > 64)) {
      throw new Error(`--workers: expected worker counts like 1,2, got ${workersOption}`);
    }
    await workersRun(counts, warmupSeconds);
    return;
  }
  if (warmupSeconds > 0) {
    const warm = await trial(WARMUP_CLIENTS, warmupSeconds * 1000);
    console.log(
      JSON.stringify({ ...warm, bench: 'server.warmup', warmupSeconds, nodeFlags: process.execArgv }),
    );
  }
  // `--clients N`: one trial only (for profiling).
  const only = process.argv.indexOf('--clients');
  if (only >= 0) {
    console.log(JSON.stringify(await trial(Number(process.argv[only + 1]))));
    return;
  }
  const started = performance.now();
  const results: Trial[] = [];
  for (const clients of [64, 256, 1000]) {
    const result = await trial(clients);
    results.push(result);
    console.log(JSON.stringify(result));
  }
  // The ceiling, on whole rooms: start from the largest healthy trial (a fixed trial that failed may
  // have failed for other jobs on the shared cores, so it does not bound the search), double until a
  // probe fails three times in a row, then bisect. Each failed probe gets two retries.
  const maxRooms = Math.ceil(1000 / PER_ROOM);
  let best: Trial | undefined = results.filter(healthy).sort((a, b) => b.clients - a.clients)[0];
  let low = best ? Math.ceil(best.clients / PER_ROOM) : 0;
  let high: number | undefined;
  const probe = async (rooms: number): Promise<boolean> => {
    let result = await trial(rooms * PER_ROOM);
    console.log(JSON.stringify({ ...result, bench: 'server.ceiling-probe' }));
    for (let retry = 1; retry <= 2 && !healthy(result); retry++) {
      result = await trial(rooms * PER_ROOM);
      console.log(JSON.stringify({ ...result, bench: 'server.ceiling-probe', retry }));
    }
    if (healthy(result)) best = result;
    return healthy(result);
  };
  while (performance.now() - started < 270_000) {
    const rooms =
      high === undefined ? Math.min(maxRooms, Math.max(1, low * 2)) : Math.floor((low + high) / 2);
    if (rooms <= low || (high !== undefined && rooms >= high)) break;
    if (await probe(rooms)) low = rooms;
    else high = rooms;
    if (high === undefined && low >= maxRooms) break;
    if (high !== undefined && high - low <= 1) break;
  }
  console.log(
    JSON.stringify({
      bench: 'server.ceiling',
      clients: low * PER_ROOM,
      rooms: low,
      resolvedToRooms: high === undefined ? low >= maxRooms : high - low <= 1,
      criterion: 'every room at 60 Hz (>= 58.8 achieved) and room tick p99 < 8 ms',
      tickMsP99: best?.tickMsP99 ?? null,
      cpuPct: best?.cpuPct ?? null,
    }),
  );
  // Where the time of the ceiling trial went: the share of the main thread in use, and the CPU of
  // one room tick there (whatever the contention), with what one core could carry at that cost.
  if (best) {
    const projectedRooms = Math.floor(1000 / TICK_HZ / best.cpuMsPerRoomTick);
    console.log(
      JSON.stringify({
        bench: 'server.projection',
        atClients: best.clients,
        mainThreadBusy: best.mainThreadBusy,
        cpuMsPerRoomTick: best.cpuMsPerRoomTick,
        projectedRoomsPerCore: projectedRooms,
        projectedClientsPerCore: projectedRooms * PER_ROOM,
        note: 'the process CPU of a room tick at the ceiling (event loop, GC and JIT threads); a projection, not a measured ceiling',
      }),
    );
  }
  const reference = best ?? results[0];
  console.log(
    JSON.stringify({
      bench: 'server.v1-comparison',
      clients: reference.clients,
      carsPerRoom: PER_ROOM,
      snapHz: SNAP_HZ,
      v2DownBytesPerClientPerSec: reference.downBytesPerClientPerSec,
      v1DownBytesPerClientPerSec: reference.v1DownBytesPerClientPerSec,
      v1OverV2: round(
        reference.v1DownBytesPerClientPerSec / Math.max(1, reference.downBytesPerClientPerSec),
        2,
      ),
    }),
  );
  console.log(
    JSON.stringify({ bench: 'server.total', seconds: round((performance.now() - started) / 1000, 0) }),
  );
}

// Last, so every constant above is initialised before a role runs.
if (process.argv[2] === '--load') {
  await loadGenerator(process.argv[3], Number(process.argv[4]));
} else {
  await main();
}
