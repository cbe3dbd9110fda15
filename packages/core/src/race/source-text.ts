import JSON5 from 'json5';
import { fail, positiveZero, raceSourceText } from './race-text';

/**
 * A race file's text (race-text.ts: limits, decoding, the book's assignment prefix) parsed by a real
 * JSON5 parser, which also reads strict JSON. The book publishes its races as JavaScript
 * (`NVMC.DefaultRace = { … };`, unquoted keys, trailing commas; see shared/formats/book-race-format.md);
 * hand-written files add comments, `var race = { … }` and `export const … = { … }` wrappers, numbers
 * such as `.5`, `5.`, `+1` and `-0`.
 */

export { maxNestingDepth, maxRaceFileBytes } from './race-text';

/** Parses a race file (JSON, JSON5, or the book's JavaScript assignment) into a plain value. */
export function readRaceSource(input: string | Uint8Array): unknown {
  const text = raceSourceText(input);
  try {
    return JSON5.parse(text, positiveZero);
  } catch (error) {
    if (error instanceof SyntaxError) fail(`not valid JSON5: ${error.message.replace(/^JSON5: /, '')}`);
    // JSON5 recurses per nesting level; a stack overflow is a file too deeply nested, not our bug.
    if (error instanceof RangeError) fail('nesting too deep');
    throw error;
  }
}
