import { readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { basename } from 'node:path';
import { parseArgs } from 'node:util';
import {
  closeOnSignals,
  createGameServer,
  createLogger,
  defaultWorkerCount,
  ensureClientBuilt,
  type LoadedRace,
  loadRaceText,
  RedisDirectory,
  racesDir,
  startCluster,
} from '@nvmc/server';
import { UsageError } from '../usage-error';
import { issueLines } from './validate';

/**
 * `nvmc start [--port N] [--host H] [--rebuild] [--v1-race FILE] [--snapshot-hz N] [--bots N]
 * [--tls-cert FILE --tls-key FILE] [--metrics-port N [--metrics-host H]] [--allowed-origins LIST]
 * [--source-maps] [--max-per-address N] [--workers N|auto] [--redis URL --public-url URL]`: build the client if it is missing or older than its
 * sources (`--rebuild`: always), and serve the game and its rooms (/ws, /nvmc and /) on one port,
 * over HTTPS/wss when given a certificate. SIGTERM and SIGINT close every room and socket with close
 * code 1001 ("going away") before exiting. `--workers N` runs the rooms on N worker processes
 * behind the one port (`auto`: one per core); `--redis` joins the nodes that share that Redis in
 * one lobby, this node reachable at `--public-url` (docs/scaling.md).
 */
export async function run(args: string[]): Promise<number> {
  let values: {
    port?: string;
    host?: string;
    rebuild?: boolean;
    'v1-race'?: string;
    'snapshot-hz'?: string;
    bots?: string;
    'tls-cert'?: string;
    'tls-key'?: string;
    'metrics-port'?: string;
    'metrics-host'?: string;
    'allowed-origins'?: string;
    'source-maps'?: boolean;
    'max-per-address'?: string;
    workers?: string;
    redis?: string;
    'public-url'?: string;
  };
  try {
    ({ values } = parseArgs({
      args,
      options: {
        port: { type: 'string' },
        host: { type: 'string' },
        rebuild: { type: 'boolean' },
        'v1-race': { type: 'string' },
        'snapshot-hz': { type: 'string' },
        bots: { type: 'string' },
        'tls-cert': { type: 'string' },
        'tls-key': { type: 'string' },
        'metrics-port': { type: 'string' },
        'metrics-host': { type: 'string' },
        'allowed-origins': { type: 'string' },
        'source-maps': { type: 'boolean' },
        'max-per-address': { type: 'string' },
        workers: { type: 'string' },
        redis: { type: 'string' },
        'public-url': { type: 'string' },
      },
      strict: true,
      allowPositionals: false,
    }));
  } catch (error) {
    throw new UsageError((error as Error).message);
  }
  const port = parsePort(values.port ?? process.env.PORT ?? '8080', values.port ? '--port' : 'PORT');
  const snapshotHz = parseInteger(values['snapshot-hz'] ?? '20', '--snapshot-hz', 10, 60);
  // Three bots by default, as in local play (?bots=3): a player alone on a server still has a race; they
  // give their places up as players join.
  const bots = parseInteger(values.bots ?? '3', '--bots', 0, 16);
  const v1Race = values['v1-race'] ? loadV1Race(values['v1-race']) : undefined;
  const tls = loadTls(values['tls-cert'], values['tls-key']);
  if (values['metrics-host'] && !values['metrics-port']) {
    throw new UsageError('--metrics-host needs --metrics-port');
  }
  const metricsAddress = values['metrics-port']
    ? {
        port: parsePort(values['metrics-port'], '--metrics-port'),
        host: values['metrics-host'] ?? '127.0.0.1',
      }
    : undefined;
  // WebSocket connections one IP address may hold (TCP connections: twice that): raise it behind a
  // reverse proxy, where every client has the proxy's address, or for `nvmc bots` on the same machine.
  const perAddress = values['max-per-address']
    ? parseInteger(values['max-per-address'], '--max-per-address', 1, 100_000)
    : undefined;
  const limits = perAddress
    ? { maxSocketsPerAddress: perAddress, maxConnectionsPerAddress: 2 * perAddress }
    : undefined;
  const allowedOrigins = values['allowed-origins']
    ?.split(',')
    .map((origin) => origin.trim())
    .filter((origin) => origin.length > 0);
  if (values.redis && !values['public-url']) {
    throw new UsageError(
      '--redis needs --public-url ws://THIS-NODE:PORT/ws (where other nodes send players)',
    );
  }
  if (values['public-url'] && !values.redis) throw new UsageError('--public-url goes with --redis');
  if (values['public-url'] && !/^wss?:\/\/[^/?#]+\/ws(\?\S*)?$/.test(values['public-url'])) {
    throw new UsageError(`--public-url: "${values['public-url']}" is not a ws://HOST:PORT/ws address`);
  }
  // With --redis one process is one node (run more nodes for more cores).
  const workers = parseWorkers(values.workers ?? (values.redis ? '1' : defaultWorkers));
  if (workers > 1 && values.redis) {
    throw new UsageError(
      `--workers ${workers} with --redis: run one node per core instead (docs/scaling.md)`,
    );
  }
  if (workers > 1 && tls) {
    throw new UsageError(
      `--workers ${workers} with --tls-cert: the primary process routes connections by their request line, which TLS hides; put a TLS proxy in front (README "Deploying behind TLS") or run --workers 1`,
    );
  }
  // The build's notice goes to stderr: stdout is the one line with the address.
  const clientDir = await ensureClientBuilt({ force: values.rebuild, log: (line) => console.error(line) });
  if (workers > 1) {
    return startWorkers(workers, {
      port,
      host: values.host ?? '0.0.0.0',
      metricsAddress,
      server: {
        clientDir,
        racesDir,
        v1Race: v1Race ? { raceId: v1Race.raceId, text: v1Race.text } : undefined,
        bots,
        snapshotHz,
        allowedOrigins,
        limits,
        sourceMaps: values['source-maps'] ?? false,
      },
    });
  }
  let directory: RedisDirectory | undefined;
  if (values.redis) {
    try {
      directory = await RedisDirectory.connect({ url: values.redis, publicUrl: values['public-url']! });
    } catch (error) {
      if (error instanceof RangeError) throw new UsageError(error.message);
      throw error;
    }
  }
  let server: Awaited<ReturnType<typeof createGameServer>>;
  try {
    server = await createGameServer({
      port,
      host: values.host ?? '0.0.0.0',
      clientDir,
      racesDir,
      tls,
      metricsAddress,
      sourceMaps: values['source-maps'] ?? false,
      multiplayer: {
        racesDir,
        v1Race,
        bots,
        rates: { snapshotHz },
        openV1Room: true,
        allowedOrigins,
        limits,
        directory,
        roomIds: directory?.ids,
        playerIds: directory?.ids,
        // The rooms' structured log (JSON lines) goes to stderr: stdout is the one line with the address.
        log: createLogger({ sink: (line) => process.stderr.write(`${line}\n`) }),
      },
    });
  } catch (error) {
    directory?.close();
    if (error instanceof RangeError) throw new UsageError(error.message);
    throw error;
  }
  const multiplayer = server.multiplayer!;
  directory?.start(() => multiplayer.processState());
  if (directory)
    console.log(`Room directory: ${values.redis}, this node ${directory.node} at ${values['public-url']}`);
  console.log(`EnvyMyCar is running at ${server.url} (protocol v2 on /ws, the book's v1 on / and /nvmc)`);
  if (server.metricsUrl) console.log(`Metrics at ${server.metricsUrl}`);
  closeOnSignals(server);
  return -1;
}

/** `--workers` when not given (docs/scaling.md has the measurement behind it). */
const defaultWorkers = String(defaultWorkerCount);

/** `--workers N|auto`: `auto` is one worker per core the system offers this process. */
function parseWorkers(text: string): number {
  if (text === 'auto') return availableParallelism();
  return parseInteger(text, '--workers', 1, 64);
}

async function startWorkers(workers: number, options: Omit<Parameters<typeof startCluster>[0], 'workers'>) {
  const cluster = await startCluster({ workers, ...options });
  console.log(
    `EnvyMyCar is running at ${cluster.url} on ${workers} worker processes (protocol v2 on /ws, the book's v1 on / and /nvmc)`,
  );
  if (cluster.metricsUrl) console.log(`Metrics at ${cluster.metricsUrl}`);
  closeOnSignals({ close: () => cluster.close() });
  return -1;
}

/**
 * The race book clients drive: any race file our reader accepts (the book's format as published,
 * curbs closed explicitly or not). Its warnings go to stderr as `warning: FILE: PATH: REASON`.
 */
export function loadV1Race(file: string): LoadedRace {
  let text: string;
  try {
    text = readFileSync(file, 'utf8');
  } catch (error) {
    throw new UsageError(`--v1-race: cannot read ${file}: ${(error as Error).message}`);
  }
  const raceId =
    basename(file)
      .replace(/\.[^.]*$/, '')
      .toLowerCase()
      .replace(/[^a-z0-9-]/g, '-')
      .slice(0, 40) || 'v1-race';
  let loaded: ReturnType<typeof loadRaceText>;
  try {
    loaded = loadRaceText(raceId, text, file);
  } catch (error) {
    throw new UsageError(`--v1-race: ${file}: ${(error as Error).message}`);
  }
  const { warnings, ...race } = loaded;
  process.stderr.write(issueLines(file, warnings, 'warning'));
  return race;
}

/** The certificate and key of `--tls-cert`/`--tls-key` (both or neither). */
function loadTls(certFile: string | undefined, keyFile: string | undefined) {
  if (!certFile && !keyFile) return undefined;
  if (!certFile || !keyFile) throw new UsageError('--tls-cert and --tls-key go together');
  const read = (file: string, flag: string) => {
    try {
      return readFileSync(file);
    } catch (error) {
      throw new UsageError(`${flag}: cannot read ${file}: ${(error as Error).message}`);
    }
  };
  return { cert: read(certFile, '--tls-cert'), key: read(keyFile, '--tls-key') };
}

function parseInteger(text: string, source: string, min: number, max: number): number {
  const value = Number(text);
  if (!/^\d+$/.test(text) || value < min || value > max) {
    throw new UsageError(`${source}: "${text}" is not an integer in [${min}, ${max}]`);
  }
  return value;
}

function parsePort(text: string, source: string): number {
  const port = Number(text);
  if (!/^\d+$/.test(text) || port < 0 || port > 65535) {
    throw new UsageError(`${source}: "${text}" is not a port number (0–65535)`);
  }
  return port;
}
