import { type ParsedRace, type ParseRaceOptions, parseRaceValue } from './race-value';
import { readRaceSource } from './source-text';

/**
 * Reading a race file, whichever format: text → value (source-text.ts, JSON5) → schema, geometry and
 * derived data (race-value.ts). The browser client reads strict-JSON files without the JSON5 parser
 * (race-text.ts `readRaceJson`, then `parseRaceValue`), and comes here only for the others.
 */

export type { ParsedRace, ParseRaceOptions } from './race-value';

/** Parses and validates a race file (book format or nvmc-race/2); throws RaceError on any failure. */
export function parseRace(input: string | Uint8Array, options: ParseRaceOptions = {}): ParsedRace {
  return parseRaceValue(readRaceSource(input), options);
}
