import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { RaceError } from '../../src/race/race-error';
import { readRaceJson } from '../../src/race/race-text';
import { maxNestingDepth, maxRaceFileBytes, readRaceSource } from '../../src/race/source-text';
import { issueLines } from './race-samples';

function messageOf(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(RaceError);
    return (error as Error).message;
  }
  throw new Error('expected a RaceError');
}

describe('reading the text of a race file', () => {
  it('reads strict JSON', () => {
    expect(readRaceSource('{"a": [1, 2.5, -0.75]}')).toEqual({ a: [1, 2.5, -0.75] });
  });

  it.each([
    ['NVMC.DefaultRace = { a: 1, };', 'the book assignment'],
    ['export const DefaultRace = {a:1}\n', 'an ES module export'],
    ['var race = { a : 1 } ;  ', 'a var'],
    ['let race={a:1};', 'a let'],
    ['export default { a: 1 };', 'a default export'],
    [
      '\uFEFF// comment\n/* block */ NVMC . DefaultRace = {a: 1,} // trailing comment\n',
      'BOM, comments and spaces',
    ],
  ])('reads %j (%s)', (text) => {
    expect(readRaceSource(text)).toEqual({ a: 1 });
  });

  it('strips a UTF-8 byte-order mark from bytes', () => {
    const bytes = new Uint8Array([0xef, 0xbb, 0xbf, ...new TextEncoder().encode('{a: 1}')]);
    expect(readRaceSource(bytes)).toEqual({ a: 1 });
  });

  it('keeps JSON5 line and column numbers pointing into the file after the assignment prefix', () => {
    expect(messageOf(() => readRaceSource('NVMC.DefaultRace = {\n  a: 1,\n  b: @,\n};'))).toBe(
      "race: $: not valid JSON5: invalid character '@' at 3:6",
    );
  });

  it('refuses a truncated file', () => {
    expect(messageOf(() => readRaceSource('NVMC.DefaultRace = { track: { leftCurb: [1, 2,'))).toMatch(
      /^race: \$: not valid JSON5: invalid end of input at 1:\d+$/,
    );
  });

  it('refuses text after the object', () => {
    expect(messageOf(() => readRaceSource('{a: 1}; {b: 2}'))).toMatch(/^race: \$: not valid JSON5/);
  });

  it('refuses binary garbage: control characters', () => {
    expect(messageOf(() => readRaceSource(new Uint8Array([0x7b, 0x00, 0x01, 0x02])))).toBe(
      'race: $: not text: control character U+0000 at line 1, column 2',
    );
  });

  it('refuses binary garbage: bytes that are not UTF-8', () => {
    expect(messageOf(() => readRaceSource(new Uint8Array([0x7b, 0xff, 0xfe, 0x7d])))).toBe(
      'race: $: not text: the bytes are not valid UTF-8',
    );
  });

  it('refuses a file over 16 MiB before parsing it (bytes)', () => {
    // Valid JSON, so only the size can be the reason.
    const bytes = new Uint8Array(maxRaceFileBytes + 1).fill(0x20);
    bytes[0] = 0x31;
    expect(messageOf(() => readRaceSource(bytes))).toBe(
      `race: $: file is ${maxRaceFileBytes + 1} bytes, over the 16 MiB limit`,
    );
  });

  it('refuses a string whose UTF-8 encoding is over 16 MiB, and accepts one just under', () => {
    const threeByteChar = '€';
    const over = `"${threeByteChar.repeat(Math.ceil(maxRaceFileBytes / 3))}"`;
    expect(messageOf(() => readRaceSource(over))).toBe('race: $: file is over the 16 MiB limit');
    const under = `"${'a'.repeat(1000)}"`;
    expect(readRaceSource(under)).toHaveLength(1000);
  });

  it(`accepts nesting to ${maxNestingDepth} levels and refuses deeper`, () => {
    const nested = (depth: number) => '['.repeat(depth) + ']'.repeat(depth);
    expect(() => readRaceSource(nested(maxNestingDepth))).not.toThrow();
    expect(messageOf(() => readRaceSource(nested(maxNestingDepth + 1)))).toBe(
      `race: $: nesting deeper than ${maxNestingDepth} levels at line 1, column ${maxNestingDepth + 1}`,
    );
  });

  it('refuses very deep nesting with a RaceError, never a stack overflow', () => {
    const depth = 200_000;
    expect(messageOf(() => readRaceSource(`NVMC.R = ${'{a:'.repeat(depth)}1${'}'.repeat(depth)};`))).toMatch(
      /nesting deeper than 64 levels/,
    );
  });

  it('does not count brackets inside strings and comments', () => {
    const text = `{ s: "[[[[{{{{", t: '}}]]', /* [[[[ */ u: 1 } // {{{{`;
    expect(readRaceSource(text)).toEqual({ s: '[[[[{{{{', t: '}}]]', u: 1 });
  });

  it('refuses a top level that is not an object', () => {
    expect(issueLines('[1, 2, 3]')).toEqual(['$: expected an object, got an array']);
    expect(issueLines('42')).toEqual(['$: expected an object, got 42']);
  });
});

describe('reading a strict-JSON race file without JSON5 (readRaceJson, for the browser)', () => {
  it('reads what readRaceSource reads from strict JSON, -0 as 0, and the shipped races the same', () => {
    const text = '{"a": [1, 2.5, -0.75, -0], "b": {"c": "d\\u00e9"}, "e": null}';
    expect(readRaceJson(text)).toEqual(readRaceSource(text));
    expect(Object.is((readRaceJson(text) as { a: number[] }).a[3], 0)).toBe(true);
    for (const name of ['city', 'countryside']) {
      const file = readFileSync(new URL(`../../../../races/${name}.json`, import.meta.url));
      expect(readRaceJson(file)).toEqual(readRaceSource(file));
    }
  });

  it('reads the book assignment around strict JSON, and says undefined for JSON5 it leaves to JSON5', () => {
    expect(readRaceJson('NVMC.DefaultRace = {"a": 1};')).toEqual({ a: 1 });
    expect(readRaceJson('NVMC.DefaultRace = { a: 1, };')).toBeUndefined();
    expect(readRaceJson('{"a": 1} // comment')).toBeUndefined();
    expect(readRaceJson('{"a": @}')).toBeUndefined();
  });

  it('refuses what is over the limits with the same errors as readRaceSource', () => {
    const deep = `${'['.repeat(maxNestingDepth + 1)}${']'.repeat(maxNestingDepth + 1)}`;
    expect(messageOf(() => readRaceJson(deep))).toBe(messageOf(() => readRaceSource(deep)));
    const binary = new Uint8Array([0x7b, 0x00, 0x7d]);
    expect(messageOf(() => readRaceJson(binary))).toBe(messageOf(() => readRaceSource(binary)));
  });
});
