import type * as z from 'zod/mini';
import { bookExtensions, v2Extensions } from './extensions';
import { raceFromBook } from './from-book';
import { raceFromV2 } from './from-v2';
import type { Race, RaceSourceFormat, RaceWarning } from './model';
import { IssueCollector, RaceError } from './race-error';
import { bookRaceKeys, bookRaceSchema } from './schema/book-schema';
import { describeValue, raceErrorMap, toRaceIssues } from './schema/common';
import { v2RaceKeys, v2RaceSchema } from './schema/v2-schema';

/**
 * A race file's value (after source-text.ts or race-text.ts) → schema (zod/mini) → geometry and derived
 * data (from-book.ts, from-v2.ts); parse-race.ts puts the text in front. A file with any error loads
 * nothing: `parseRaceValue` throws a RaceError listing every issue found; oddities that do not stop the
 * race are returned as warnings.
 */

export interface ParsedRace {
  race: Race;
  format: RaceSourceFormat;
  warnings: RaceWarning[];
  /**
   * Points per curb as written in the file: a curb that repeats its first point at the end counts
   * it, although the track drops it (the longer curb when only one closes explicitly). For a v2
   * centreline, the sampled points.
   */
  trackPointsAsWritten: number;
}

export interface ParseRaceOptions {
  /** Names a book race (which has no name of its own): `races/oval.js` → "oval". */
  fileName?: string;
}

const v2Format = 'nvmc-race/2';

function validate<T>(schema: z.ZodMiniType<T>, value: unknown): T {
  const result = schema.safeParse(value, { error: raceErrorMap });
  if (!result.success) throw new RaceError(toRaceIssues(result.error));
  return result.data;
}

/** Points per curb as the file writes them (a closing copy of the first point counts); v2 centreline: samples. */
function trackPointsAsWritten(track: { leftCurb?: number[]; rightCurb?: number[] }, race: Race): number {
  if (!track.leftCurb || !track.rightCurb) return race.track.centerline.length;
  return Math.max(track.leftCurb.length, track.rightCurb.length) / 3;
}

/** Validates a race file's parsed value (book format or nvmc-race/2); throws RaceError on any failure. */
export function parseRaceValue(value: unknown, options: ParseRaceOptions = {}): ParsedRace {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new RaceError([{ path: '$', message: `expected an object, got ${describeValue(value)}` }]);
  }
  const record = value as Record<string, unknown>;
  const c = new IssueCollector();
  let race: Race | undefined;
  let format: RaceSourceFormat;
  let track: { leftCurb?: number[]; rightCurb?: number[] };
  if (record.format === v2Format) {
    format = v2Format;
    const file = validate(v2RaceSchema, record);
    track = file.track;
    race = raceFromV2(c, file, v2Extensions(c, record, v2RaceKeys, file.extensions));
  } else if ('format' in record) {
    throw new RaceError([
      {
        path: 'format',
        message: `unknown format ${describeValue(record.format)}: this reader knows "${v2Format}" and the book's (no format key)`,
      },
    ]);
  } else {
    format = 'book';
    const file = validate(bookRaceSchema, record);
    track = file.track;
    race = raceFromBook(c, file, bookExtensions(c, record, bookRaceKeys), options.fileName);
  }
  c.throwIfErrors();
  if (!race) throw new Error('race: internal error: no race and no error');
  return { race, format, warnings: c.warnings, trackPointsAsWritten: trackPointsAsWritten(track, race) };
}
