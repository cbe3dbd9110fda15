import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { parseArgs } from 'node:util';
import {
  closeOnSignals,
  createGameServer,
  ensureClientBuilt,
  type LoadedRace,
  loadRaceText,
  racesDir,
} from '@nvmc/server';
import { UsageError } from '../usage-error';

/**
 * `nvmc start [--port N] [--host H] [--rebuild] [--v1-race FILE] [--snapshot-hz N] [--bots N]`:
 * build the client if it is missing or older than its sources (`--rebuild`: always), and serve the
 * game and its rooms (/ws, /nvmc) on one port. SIGTERM and SIGINT close every room and socket with close code 1001 ("going away") before exiting.
 */
export async function run(args: string[]): Promise<number> {
  let values: {
    port?: string;
    host?: string;
    rebuild?: boolean;
    'v1-race'?: string;
    'snapshot-hz'?: string;
    bots?: string;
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
  const clientDir = await ensureClientBuilt({ force: values.rebuild, log: (line) => console.log(line) });
  let server: Awaited<ReturnType<typeof createGameServer>>;
  try {
    server = await createGameServer({
      port,
      host: values.host ?? '0.0.0.0',
      clientDir,
      racesDir,
      multiplayer: { racesDir, v1Race, bots, rates: { snapshotHz }, openV1Room: true },
    });
  } catch (error) {
    if (error instanceof RangeError) throw new UsageError(error.message);
    throw error;
  }
  console.log(`EnvyMyCar is running at ${server.url} (protocol v2 on /ws, the book's v1 on /nvmc)`);
  closeOnSignals(server);
  return -1;
}

/** The race book clients drive: any race file our reader accepts (the book's format as published). */
function loadV1Race(file: string): LoadedRace {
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
  try {
    return loadRaceText(raceId, text, file);
  } catch (error) {
    throw new UsageError(`--v1-race: ${file}: ${(error as Error).message}`);
  }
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
