import type { IssueCollector } from './race-error';
import { bookRaceKeys } from './schema/book-schema';

/**
 * Top-level keys a file's format does not know. Hand-written book-era files carry notes of their
 * own (`author`, `version`, `laps`…) and newer tools add fields; a strict reader would refuse them,
 * a careless one would drop them. Each is warned about and kept (`Race.extensions`): nvmc-race/2
 * writes them under `extensions`, the book's format back at its top level.
 */

/**
 * Names an extension cannot take: the book writer puts extensions at the top level of the book's
 * file, where one of the book's keys would be overwritten and `format` would make it a v2 file.
 */
const reservedNames: ReadonlySet<string> = new Set([...bookRaceKeys, 'format']);

/** The v2 names of what the book calls `arealigths` and `weather`, for hints. */
const v2NameOfBookKey: Readonly<Record<string, string>> = {
  arealigths: 'areaLights',
  weather: 'environment.weather',
};

function bookSpellingHint(key: string): string {
  return key === 'arealights' || key === 'areaLights' ? ' (the book spells it "arealigths")' : '';
}

function orUndefined(kept: Record<string, unknown>): Record<string, unknown> | undefined {
  return Object.keys(kept).length > 0 ? kept : undefined;
}

/** A book file's unknown top-level keys, each warned about and kept. */
export function bookExtensions(
  c: IssueCollector,
  record: Record<string, unknown>,
  known: readonly string[],
): Record<string, unknown> | undefined {
  const kept: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(record)) {
    if (known.includes(key)) continue;
    c.warn(key, `unknown key, kept as an extension${bookSpellingHint(key)}`);
    kept[key] = value;
  }
  return orUndefined(kept);
}

/**
 * A v2 file's extensions: its `extensions` object (names checked, no warning: they are known to be
 * extensions) and its unknown top-level keys (warned about and kept alongside). A key of the book's
 * format at the top level of a v2 file is warned about and ignored: it cannot be kept (see
 * `reservedNames`) and nvmc-race/2 has its own name for it.
 */
export function v2Extensions(
  c: IssueCollector,
  record: Record<string, unknown>,
  known: readonly string[],
  extensions: Record<string, unknown> | undefined,
): Record<string, unknown> | undefined {
  const kept: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(extensions ?? {})) {
    if (reservedNames.has(key)) {
      const why =
        key === 'format' ? 'it names the format of a file' : "the book's format has a key of that name";
      c.error(`extensions.${key}`, `"${key}" cannot be an extension: ${why}`);
    } else kept[key] = value;
  }
  for (const [key, value] of Object.entries(record)) {
    if (known.includes(key)) continue;
    if (reservedNames.has(key)) {
      const v2Name = v2NameOfBookKey[key];
      c.warn(key, `unknown key, ignored${v2Name ? ` (nvmc-race/2 calls it ${v2Name})` : ''}`);
    } else if (extensions !== undefined && Object.hasOwn(extensions, key)) {
      c.error(key, `also given as extensions.${key}: give it once`);
    } else {
      const hint = key === 'arealights' ? ' (nvmc-race/2 spells it "areaLights")' : '';
      c.warn(key, `unknown key, kept under extensions${hint}`);
      kept[key] = value;
    }
  }
  return orUndefined(kept);
}
