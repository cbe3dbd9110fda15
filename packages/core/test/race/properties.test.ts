import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatBookRace } from '../../src/race/format-file';
import { isCounterClockwiseFromAbove } from '../../src/race/geometry';
import type { Race } from '../../src/race/model';
import { type ParsedRace, parseRace } from '../../src/race/parse-race';
import { RaceError } from '../../src/race/race-error';
import { readRaceSource } from '../../src/race/source-text';
import { raceToBookFile } from '../../src/race/to-book';
import { bookRace, closeCurbs, v2Race } from './race-samples';

/** parseRace's contract: a race, or our RaceError with at least one issue; never anything else. */
function raceOrRaceError(input: string | Uint8Array): ParsedRace | RaceError {
  try {
    const parsed = parseRace(input);
    expectSoundRace(parsed.race);
    return parsed;
  } catch (error) {
    if (!(error instanceof RaceError)) throw error;
    expect(error.issues.length).toBeGreaterThan(0);
    expect(error.message).toBe(`race: ${error.issues[0].path}: ${error.issues[0].message}`);
    return error;
  }
}

/** What every loaded race guarantees to its consumers. */
function expectSoundRace(race: Race): void {
  const { track } = race;
  const n = track.centerline.length;
  expect(n).toBeGreaterThanOrEqual(3);
  expect(track.leftCurb).toHaveLength(n);
  expect(track.rightCurb).toHaveLength(n);
  expect(track.widths).toHaveLength(n);
  expect(track.distances).toHaveLength(n);
  expect(Number.isFinite(track.length) && track.length > 0).toBe(true);
  for (const p of [...track.leftCurb, ...track.rightCurb, ...track.centerline]) {
    expect(p.every(Number.isFinite)).toBe(true);
  }
  for (const building of race.buildings) {
    expect(isCounterClockwiseFromAbove(building.outline.map((k) => [k.x, k.y, k.z]))).toBe(true);
  }
  expect(race.checkpoints.length).toBeGreaterThan(0);
  for (const checkpoint of race.checkpoints) expect(checkpoint.index).toBeLessThan(n);
  expect(Number.isFinite(race.startHeading)).toBe(true);
}

/** Replaces the value at a random path of `value` with `replacement`. */
function mutate(value: unknown, choices: number[], replacement: unknown): unknown {
  if (choices.length === 0 || value === null || typeof value !== 'object') return replacement;
  const keys = Object.keys(value);
  if (keys.length === 0) return replacement;
  const [choice, ...rest] = choices;
  // One choice in eight stops here and replaces the whole value.
  if (choice % 8 === 0) return replacement;
  const key = keys[choice % keys.length];
  const copy = (Array.isArray(value) ? [...value] : { ...value }) as Record<string, unknown>;
  copy[key] = mutate(copy[key], rest, replacement);
  return copy;
}

const anyValue = fc.oneof(
  fc.anything(),
  fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, -1, 0, 1e308, -0, [], {}, '', null),
  fc.array(fc.double(), { maxLength: 20 }),
);

/** A simple star-shaped closed track: angles increasing once round, each step under π (so no chord crosses), radii positive. */
const starTrack = fc
  .array(
    fc.record({
      gap: fc.double({ min: 1, max: 1.9, noNaN: true }),
      radius: fc.double({ min: 15, max: 45, noNaN: true }),
    }),
    {
      minLength: 3,
      maxLength: 60,
    },
  )
  .map((points) => {
    const total = points.reduce((sum, p) => sum + p.gap, 0);
    let angle = 0;
    const leftCurb: number[] = [];
    const rightCurb: number[] = [];
    for (const { gap, radius } of points) {
      const [c, s] = [Math.cos(angle), Math.sin(angle)];
      leftCurb.push((radius + 3) * c, 0, (radius + 3) * s);
      rightCurb.push((radius - 3) * c, 0, (radius - 3) * s);
      angle += (2 * Math.PI * gap) / total;
    }
    return { leftCurb, rightCurb };
  });

describe('parseRace on arbitrary input', () => {
  it('any string gives a race or a RaceError', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 200 }), (text) => void raceOrRaceError(text)),
      {
        numRuns: 300,
      },
    );
  });

  it('any bytes give a race or a RaceError', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 200 }), (bytes) => void raceOrRaceError(bytes)),
      { numRuns: 300 },
    );
  });

  it('any JSON value gives a race or a RaceError', () => {
    fc.assert(
      fc.property(fc.jsonValue(), (value) => void raceOrRaceError(JSON.stringify(value) ?? '')),
      { numRuns: 200 },
    );
  });

  it('a valid race with any one value replaced by anything gives a race or a RaceError', () => {
    const bases = [bookRace(), v2Race()];
    fc.assert(
      fc.property(
        fc.constantFrom(0, 1),
        fc.array(fc.nat(), { minLength: 1, maxLength: 6 }),
        anyValue,
        (base, choices, replacement) => {
          const text = JSON.stringify(mutate(bases[base], choices, replacement)) ?? 'undefined';
          raceOrRaceError(text);
          // JSON cannot carry NaN or Infinity; JSON5 can: try the book's own style too.
          raceOrRaceError(text.replace(/null/g, 'NaN'));
        },
      ),
      { numRuns: 400 },
    );
  });

  it('a valid file cut short or with a byte changed gives a race or a RaceError', () => {
    const bytes = new TextEncoder().encode(formatBookRace(bookRace()));
    fc.assert(
      fc.property(
        fc.nat(bytes.length - 1),
        fc.integer({ min: 0, max: 255 }),
        fc.boolean(),
        (at, byte, cut) => {
          const changed = cut ? bytes.slice(0, at) : bytes.slice();
          if (!cut) changed[at] = byte;
          raceOrRaceError(changed);
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('parseRace on valid races', () => {
  it('loads every simple star-shaped track, closed explicitly or not, and writes it back to the same book file', () => {
    fc.assert(
      fc.property(starTrack, (track) => {
        // As the book writes it: each curb's first point repeated at the end.
        const file = bookRace({
          track: closeCurbs(track),
          startPosition: track.leftCurb.slice(0, 3),
          tunnels: [],
        });
        const result = raceOrRaceError(JSON.stringify(file));
        if (result instanceof RaceError) throw result;
        expect(readRaceSource(formatBookRace(raceToBookFile(result.race)))).toEqual(file);
        // The same file with the loop left implicit is the same race.
        const open = raceOrRaceError(JSON.stringify({ ...file, track }));
        if (open instanceof RaceError) throw open;
        expect(open.race).toEqual(result.race);
      }),
      { numRuns: 150 },
    );
  });
});
