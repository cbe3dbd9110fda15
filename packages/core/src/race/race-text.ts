import { RaceError } from './race-error';

/**
 * From the bytes of a race file to the text a parser reads: size limit, UTF-8 decoding, the
 * assignment prefix of the book's `.js` files blanked, a nesting limit. Then source-text.ts parses it
 * with a real JSON5 parser (which also reads strict JSON), or `readRaceJson` below with the browser's
 * own JSON.parse when the file is strict JSON, as the shipped races are: the client reads them
 * without loading the JSON5 parser (issue 11, the start bundle).
 */

/** Files larger than this are refused before anything is decoded or parsed. */
export const maxRaceFileBytes = 16 * 1024 * 1024;
/** Deeper nesting than this is refused before JSON5's recursive parser could overflow the stack. */
export const maxNestingDepth = 64;

/** Throws the RaceError of a file that cannot be read at all (path `$`). */
export function fail(message: string): never {
  throw new RaceError([{ path: '$', message }]);
}

/** UTF-8 length of a string without allocating the encoded bytes. */
function utf8Length(text: string): number {
  let bytes = 0;
  for (let i = 0; i < text.length; i++) {
    const unit = text.charCodeAt(i);
    if (unit < 0x80) bytes += 1;
    else if (unit < 0x800) bytes += 2;
    else if (unit >= 0xd800 && unit < 0xdc00 && i + 1 < text.length) {
      bytes += 4; // a surrogate pair is one 4-byte code point
      i++;
    } else bytes += 3;
  }
  return bytes;
}

function lineColumn(text: string, index: number): string {
  let line = 1;
  let lineStart = 0;
  for (let i = 0; i < index; i++) {
    if (text.charCodeAt(i) === 0x0a) {
      line++;
      lineStart = i + 1;
    }
  }
  return `line ${line}, column ${index - lineStart + 1}`;
}

function decode(input: string | Uint8Array): string {
  if (typeof input === 'string') {
    // Most strings are far below the limit; only count bytes when the code units alone do not decide.
    if (
      input.length > maxRaceFileBytes ||
      (input.length * 3 > maxRaceFileBytes && utf8Length(input) > maxRaceFileBytes)
    ) {
      fail(`file is over the ${maxRaceFileBytes / 1024 / 1024} MiB limit`);
    }
    return input.charCodeAt(0) === 0xfeff ? input.slice(1) : input;
  }
  if (input.byteLength > maxRaceFileBytes) {
    fail(`file is ${input.byteLength} bytes, over the ${maxRaceFileBytes / 1024 / 1024} MiB limit`);
  }
  try {
    // Strips a UTF-8 byte-order mark; fatal: a byte sequence that is not UTF-8 is refused, not replaced.
    return new TextDecoder('utf-8', { fatal: true }).decode(input);
  } catch {
    return fail('not text: the bytes are not valid UTF-8');
  }
}

/** Control characters other than JSON5's whitespace mean the file is binary, not text. */
function rejectControlCharacters(text: string): void {
  for (let i = 0; i < text.length; i++) {
    const unit = text.charCodeAt(i);
    if (unit < 0x20 && unit !== 0x09 && unit !== 0x0a && unit !== 0x0b && unit !== 0x0c && unit !== 0x0d) {
      fail(
        `not text: control character U+${unit.toString(16).padStart(4, '0').toUpperCase()} at ${lineColumn(text, i)}`,
      );
    }
  }
}

/** Index of the first character after whitespace and comments from `i`. */
function skipTrivia(text: string, i: number): number {
  while (i < text.length) {
    const c = text[i];
    if (c === ' ' || c === '\t' || c === '\n' || c === '\r' || c === '\v' || c === '\f' || c === '\u00a0')
      i++;
    else if (c === '/' && text[i + 1] === '/') {
      while (i < text.length && text[i] !== '\n') i++;
    } else if (c === '/' && text[i + 1] === '*') {
      const end = text.indexOf('*/', i + 2);
      i = end < 0 ? text.length : end + 2;
    } else break;
  }
  return i;
}

const identifier = /[A-Za-z_$][\w$]*/y;

function readIdentifier(text: string, i: number): { name: string; end: number } | undefined {
  identifier.lastIndex = i;
  const match = identifier.exec(text);
  return match ? { name: match[0], end: identifier.lastIndex } : undefined;
}

/**
 * Where the value starts after an optional assignment prefix: `NVMC.DefaultRace =`,
 * `export const DefaultRace =`, `var race =`, `export default`. Returns 0 when there is no prefix
 * (JSON5 then reads the whole text and reports whatever is wrong with it).
 */
function valueStart(text: string): number {
  let i = skipTrivia(text, 0);
  let word = readIdentifier(text, i);
  if (!word) return 0;
  if (word.name === 'export') {
    i = skipTrivia(text, word.end);
    word = readIdentifier(text, i);
    if (!word) return 0;
    if (word.name === 'default') return word.end;
  }
  if (word.name === 'var' || word.name === 'let' || word.name === 'const') {
    i = skipTrivia(text, word.end);
    word = readIdentifier(text, i);
    if (!word) return 0;
  }
  // A dotted name, `NVMC.DefaultRace`.
  i = skipTrivia(text, word.end);
  while (text[i] === '.') {
    word = readIdentifier(text, skipTrivia(text, i + 1));
    if (!word) return 0;
    i = skipTrivia(text, word.end);
  }
  return text[i] === '=' && text[i + 1] !== '=' ? i + 1 : 0;
}

/**
 * Index just after the object or array starting at `start` (brackets counted outside strings and
 * comments), or -1 when the text ends first. Refuses nesting deeper than `maxNestingDepth`.
 */
function valueEnd(text: string, start: number): number {
  let depth = 0;
  let i = start;
  while (i < text.length) {
    const c = text[i];
    if (c === '"' || c === "'") {
      i++;
      while (i < text.length && text[i] !== c) i += text[i] === '\\' ? 2 : 1;
      i++;
    } else if (c === '/' && (text[i + 1] === '/' || text[i + 1] === '*')) {
      i = skipTrivia(text, i);
    } else {
      if (c === '{' || c === '[') {
        depth++;
        if (depth > maxNestingDepth)
          fail(`nesting deeper than ${maxNestingDepth} levels at ${lineColumn(text, i)}`);
      } else if (c === '}' || c === ']') {
        depth--;
        if (depth === 0) return i + 1;
      }
      i++;
    }
  }
  return -1;
}

/** Blanks text[from, to) but keeps line breaks, so JSON5's line:column still point into the file. */
function blank(text: string, from: number, to: number): string {
  return text.slice(0, from) + text.slice(from, to).replace(/[^\n]/g, ' ') + text.slice(to);
}

/**
 * Reads `-0` (which hand-written files have, e.g. a mirrored `-0, 0, -12`) as 0: the sign of a zero
 * coordinate means nothing, and keeping it would make a file with `-0` a different race from the same
 * file with `0`, and lose the sign when written back as JSON (which prints both as `0`).
 */
export function positiveZero(_key: string, value: unknown): unknown {
  return Object.is(value, -0) ? 0 : value;
}

/**
 * The text of a race file as a parser reads it: limits and decoding checked, the book's assignment
 * prefix and the statement's final `;` blanked (line breaks kept, so line:column still point into the file).
 */
export function raceSourceText(input: string | Uint8Array): string {
  let text = decode(input);
  rejectControlCharacters(text);
  const prefixEnd = valueStart(text);
  const start = skipTrivia(text, prefixEnd);
  if (text[start] === '{' || text[start] === '[') {
    const end = valueEnd(text, start);
    if (end >= 0) {
      // The statement's final `;` (and only that) is not JSON5: blank it.
      const semicolon = skipTrivia(text, end);
      if (text[semicolon] === ';' && skipTrivia(text, semicolon + 1) === text.length) {
        text = blank(text, semicolon, semicolon + 1);
      }
    }
  }
  if (prefixEnd > 0) text = blank(text, 0, prefixEnd);
  return text;
}

/**
 * The value of a race file that is strict JSON, read by JSON.parse (the same value JSON5 reads from
 * it: JSON5 is a superset of JSON); `undefined` when it is not strict JSON (then `readRaceSource`
 * reads it and names what is wrong). A file over the limits throws the same RaceError as there.
 */
export function readRaceJson(input: string | Uint8Array): unknown {
  const text = raceSourceText(input);
  try {
    return JSON.parse(text, positiveZero);
  } catch (error) {
    if (error instanceof SyntaxError) return undefined;
    throw error;
  }
}
