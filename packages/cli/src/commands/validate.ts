import { readFile, stat } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { maxRaceFileBytes, type ParsedRace, parseRace, RaceError, raceIssueLines } from '@nvmc/core';
import { UsageError } from '../usage-error';

/**
 * `nvmc validate FILE…`: checks race files (book format or nvmc-race/2). For each valid file one JSON
 * line on stdout (counts, track length, warnings as `{ path, message }`); for an invalid one
 * `error: FILE: PATH: REASON` lines on stderr. Exit code 0 only when every file is valid, warnings or not.
 */

/** Reads and parses one race file, refusing files over the size limit before reading them. */
export async function loadRaceFile(file: string): Promise<ParsedRace> {
  let size: number;
  try {
    size = (await stat(file)).size;
  } catch (error) {
    throw new RaceError([
      { path: '$', message: `cannot read: ${(error as NodeJS.ErrnoException).code ?? error}` },
    ]);
  }
  if (size > maxRaceFileBytes) {
    throw new RaceError([
      { path: '$', message: `file is ${size} bytes, over the ${maxRaceFileBytes / 1024 / 1024} MiB limit` },
    ]);
  }
  let bytes: Uint8Array;
  try {
    bytes = await readFile(file);
  } catch (error) {
    throw new RaceError([
      { path: '$', message: `cannot read: ${(error as NodeJS.ErrnoException).code ?? error}` },
    ]);
  }
  return parseRace(bytes, { fileName: file });
}

/** `error: FILE: PATH: REASON`, one line per issue (core's raceIssueLines: the client's picker says the same). */
export const issueLines = raceIssueLines;

function summary(file: string, { race, format, warnings, trackPointsAsWritten }: ParsedRace) {
  return {
    file,
    ok: true,
    format,
    counts: {
      // Points per curb as the file writes them (a curb repeating its first point at the end counts
      // it), sampled centreline points for a v2 centreline.
      trackPoints: trackPointsAsWritten,
      tunnels: race.tunnels.length,
      buildings: race.buildings.length,
      trees: race.trees.length,
      lamps: race.lamps.length,
      areaLights: race.areaLights.length,
    },
    trackLength: race.track.length,
    warnings,
  };
}

export async function run(args: string[]): Promise<number> {
  let files: string[];
  try {
    ({ positionals: files } = parseArgs({ args, options: {}, strict: true, allowPositionals: true }));
  } catch (error) {
    throw new UsageError((error as Error).message);
  }
  if (files.length === 0) throw new UsageError('validate needs at least one FILE');
  let allValid = true;
  for (const file of files) {
    try {
      const parsed = await loadRaceFile(file);
      process.stdout.write(`${JSON.stringify(summary(file, parsed))}\n`);
    } catch (error) {
      if (!(error instanceof RaceError)) throw error;
      allValid = false;
      process.stderr.write(issueLines(file, error.issues));
    }
  }
  return allValid ? 0 : 1;
}
