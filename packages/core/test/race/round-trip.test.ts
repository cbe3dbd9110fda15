import { describe, expect, it } from 'vitest';
import type { BookRaceFile } from '../../src/race/book-document';
import { formatBookRace, formatV2Race } from '../../src/race/format-file';
import { parseRace } from '../../src/race/parse-race';
import { readRaceSource } from '../../src/race/source-text';
import { raceToBookFile } from '../../src/race/to-book';
import { raceToV2File } from '../../src/race/to-v2';
import { bookRace, circleCurbs, closeCurbs, fixture, v2Race } from './race-samples';

const bookSources = {
  'book-synthetic.js': fixture('book-synthetic.js'),
  'book-oval.js': fixture('book-oval.js'),
  'book-closed-curbs.js': fixture('book-closed-curbs.js'),
  'a generated circle with every field': new TextEncoder().encode(JSON.stringify(bookRace())),
  'a generated circle closing its curbs': new TextEncoder().encode(
    JSON.stringify(bookRace({ track: closeCurbs(circleCurbs(32)) })),
  ),
};

/**
 * The book file as our writer gives it back: the same, except that the track's curbs close their loop
 * explicitly as the book's published files do (a file that leaves it implicit gains the copies).
 */
function asTheBookWrites(source: Uint8Array): BookRaceFile {
  const file = readRaceSource(source) as BookRaceFile;
  const { leftCurb } = file.track;
  const closed = leftCurb.slice(0, 3).every((v, i) => v === leftCurb[leftCurb.length - 3 + i]);
  return closed ? file : { ...file, track: closeCurbs(file.track) };
}

describe('book → v2 → book', () => {
  it.each(Object.entries(bookSources))('gives back every field and value of %s', (name, source) => {
    const original = asTheBookWrites(source);
    const fromBook = parseRace(source, { fileName: name }).race;
    const v2Text = formatV2Race(raceToV2File(fromBook));
    const fromV2 = parseRace(v2Text);
    expect(fromV2.format).toBe('nvmc-race/2');
    const book = raceToBookFile(fromV2.race);
    // The same values, field by field: winding and sun direction as written, not as normalised.
    expect(book).toEqual(original);
    // And as text, in both of the book's styles.
    expect(readRaceSource(formatBookRace(book, { style: 'js' }))).toEqual(original);
    expect(JSON.parse(formatBookRace(book, { style: 'json' }))).toEqual(original);
  });

  it('keeps the id of a book race through the conversion and back', () => {
    const first = parseRace(bookSources['book-oval.js']).race;
    const v2 = parseRace(formatV2Race(raceToV2File(first))).race;
    const back = parseRace(formatBookRace(raceToBookFile(v2))).race;
    expect(v2.id).toBe(first.id);
    expect(back.id).toBe(first.id);
  });

  it('gives different ids to different races', () => {
    const a = parseRace(bookSources['book-oval.js']).race;
    const b = parseRace(bookSources['book-synthetic.js']).race;
    expect(a.id).not.toBe(b.id);
  });

  it('writes the js style as the book publishes it', () => {
    const text = formatBookRace(raceToBookFile(parseRace(bookSources['book-synthetic.js']).race));
    expect(text.startsWith('NVMC.DefaultRace = {\n  startPosition : [ 0, 0, -20 ],\n')).toBe(true);
    expect(text.endsWith('},\n};\n')).toBe(true);
    expect(text).toContain('arealigths : [');
  });
});

describe('v2 → race → v2', () => {
  const withEverything = v2Race({
    description: 'everything set',
    seed: 42,
    checkpoints: [0, 10, 20],
    startGrid: { slots: 4, rowSpacing: 7, columnSpacing: 3.5 },
    groundSurface: 'dirt',
    materials: { dirt: { grip: 0.65 } },
    environment: { timeOfDay: 7.25, weather: { sunLightDirection: [1, 1, 0], cloudDensity: 0.5 } },
    buildings: [{ outline: [60, 0, 60, 9, 70, 0, 60, 9, 70, 0, 70, 9] }],
  });

  it.each([
    ['a spline race with defaults', v2Race()],
    ['a spline race with every field', withEverything],
  ])('reads back to the same race: %s', (_, file) => {
    const first = parseRace(JSON.stringify(file)).race;
    const written = raceToV2File(first);
    const second = parseRace(formatV2Race(written)).race;
    expect(second).toEqual(first);
    // Writing again gives the same file: the conversion is idempotent.
    expect(raceToV2File(second)).toEqual(written);
  });

  it('keeps tunnels as track ranges and the spline as a spline', () => {
    const written = raceToV2File(parseRace(JSON.stringify(v2Race())).race);
    expect(written.tunnels).toEqual([{ height: 6, from: 30, to: 2 }]);
    expect(written.track.centerline?.widths).toBe(10);
    expect(written.track.leftCurb).toBeUndefined();
  });

  it('writes a spline race as a book race with sampled curbs', () => {
    const race = parseRace(JSON.stringify(v2Race())).race;
    const book = raceToBookFile(race);
    expect(book.track.leftCurb).toHaveLength((32 + 1) * 3);
    expect(book.tunnels?.[0].leftCurb).toHaveLength(5 * 3);
    const reread = parseRace(formatBookRace(book)).race;
    expect(reread.track.centerline).toHaveLength(32);
    expect(reread.track.length).toBeCloseTo(race.track.length, 9);
  });
});
