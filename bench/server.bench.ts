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
  createGameServer,
  racesDir,
  silentLogger,
  v1StateFrame,
} from '@nvmc/server';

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
    for (const bot of bots) bot.close();
    setTimeout(() => process.exit(0), 300);
  });
}

interface Trial {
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

async function trial(clients: number, settleMs = SETTLE_MS): Promise<Trial> {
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
  const child = spawn(
    process.execPath,
    [
      // The young generation nvmc's bin and `npm start` give the server and `nvmc bots` (see bin/nvmc.js).
      '--max-semi-space-size=64',
      '--import',
      'tsx',
      fileURLToPath(import.meta.url),
      '--load',
      `ws://127.0.0.1:${server.port}/ws`,
      String(clients),
    ],
    { stdio: ['ignore', 'pipe', 'inherit'] },
  );
  try {
    const { ready } = await waitForLine(child);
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
    child.kill('SIGTERM');
    await new Promise((done) => child.once('exit', done));
    await server.close();
  }
}

const healthy = (t: Trial) => t.clientsReady === t.clients && t.roomsBelow60Hz === 0 && t.tickMsP99 < 8;

async function main(): Promise<void> {
  const warmupAt = process.argv.indexOf('--warmup-seconds');
  const warmupSeconds = warmupAt >= 0 ? Number(process.argv[warmupAt + 1]) : 60;
  if (!Number.isFinite(warmupSeconds) || warmupSeconds < 0)
    throw new Error(`--warmup-seconds: expected a number of seconds >= 0, got ${process.argv[warmupAt + 1]}`);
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
