import { type ParsedRace, type ParseRaceOptions, parseRaceValue, readRaceJson } from '@nvmc/core';

/**
 * A race file's text as `parseRace` of @nvmc/core reads it, without loading the JSON5 parser for a
 * file that is strict JSON (every race the server ships): the browser's JSON.parse reads it, and the
 * same schema and geometry checks follow. Any other file (the book's JavaScript, JSON5, or a file
 * with a syntax error) loads the full reader on demand, which accepts it or names what is wrong with
 * it exactly as the server's would. Keeps the start bundle small (issue 11, the bundle item).
 */
export async function readRaceFile(text: string, options: ParseRaceOptions = {}): Promise<ParsedRace> {
  const value = readRaceJson(text);
  if (value !== undefined) return parseRaceValue(value, options);
  // The module itself (a subpath of @nvmc/core), not the package's index: its own chunk, with JSON5.
  const { parseRace } = await import('@nvmc/core/race-reader');
  return parseRace(text, options);
}
