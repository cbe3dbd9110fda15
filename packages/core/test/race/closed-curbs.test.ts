import { describe, expect, it } from 'vitest';
import type { BookRaceFile } from '../../src/race/book-document';
import { formatBookRace, formatV2Race } from '../../src/race/format-file';
import { parseRace } from '../../src/race/parse-race';
import { readRaceSource } from '../../src/race/source-text';
import { raceToBookFile } from '../../src/race/to-book';
import { raceToV2File } from '../../src/race/to-v2';
import { bookRace, circleCurbs, closeCurbs, fixture, issueLines, openCurbs, v2Race } from './race-samples';

/**
 * Curbs that close their loop explicitly, the last point a copy of the first, as the book's own
 * published races do (issue 10): read as the same track as without the copies, one warning per curb.
 */

const closedWarning = 'the last point repeats the first; the loop is closed once';
const closedFile = () => readRaceSource(fixture('book-closed-curbs.js')) as BookRaceFile;

/** The fixture without the closing copies, otherwise the same file. */
function withoutDuplicates(): BookRaceFile {
  const file = closedFile();
  return { ...file, track: openCurbs(file.track) };
}

describe('a book file whose curbs repeat their first point at the end', () => {
  it('reads as the same race as the same file without the duplicates, one warning per curb', () => {
    const closed = parseRace(fixture('book-closed-curbs.js'), { fileName: 'closed.js' });
    const open = parseRace(JSON.stringify(withoutDuplicates()), { fileName: 'closed.js' });
    expect(closed.race.track.leftCurb).toHaveLength(16);
    expect(closed.race.track).toEqual(open.race.track);
    // Nothing else differs either, the id included: the race is the same, only the file's spelling is not.
    expect(closed.race).toEqual(open.race);
    expect(closed.warnings).toEqual([
      { path: 'track.leftCurb', message: closedWarning },
      { path: 'track.rightCurb', message: closedWarning },
    ]);
    expect(open.warnings).toEqual([]);
    // The points as written: 17 triples per curb in the file, 16 without the copies.
    expect(closed.trackPointsAsWritten).toBe(17);
    expect(open.trackPointsAsWritten).toBe(16);
  });

  it('accepts a closing point within 1 mm of the first and says how close it was', () => {
    const track = circleCurbs(12);
    const near = closeCurbs(track);
    near.leftCurb[near.leftCurb.length - 1] += 0.0006;
    const { race, warnings } = parseRace(JSON.stringify(bookRace({ track: near })));
    expect(race.track).toEqual(parseRace(JSON.stringify(bookRace({ track }))).race.track);
    expect(warnings).toEqual([
      {
        path: 'track.leftCurb',
        message: 'the last point repeats the first (within 0.6 mm); the loop is closed once',
      },
      { path: 'track.rightCurb', message: closedWarning },
    ]);
  });

  it('keeps a last point 2 mm from the first: a short segment, not a copy', () => {
    const track = closeCurbs(circleCurbs(12));
    // Outwards (+x at the first point), so that the short closing segment does not fold back.
    track.leftCurb[track.leftCurb.length - 3] += 0.002;
    track.rightCurb[track.rightCurb.length - 3] += 0.002;
    const { race, warnings } = parseRace(JSON.stringify(bookRace({ track })));
    expect(race.track.leftCurb).toHaveLength(13);
    expect(warnings).toEqual([]);
  });

  it('accepts one curb closed and the other open when the counts match once the copy is dropped', () => {
    const track = circleCurbs(12);
    const mixed = { leftCurb: closeCurbs(track).leftCurb, rightCurb: track.rightCurb };
    const { race, warnings, trackPointsAsWritten } = parseRace(JSON.stringify(bookRace({ track: mixed })));
    expect(race.track).toEqual(parseRace(JSON.stringify(bookRace({ track }))).race.track);
    expect(warnings).toEqual([{ path: 'track.leftCurb', message: closedWarning }]);
    expect(trackPointsAsWritten).toBe(13);
  });

  it('refuses one curb closed and the other open with the same count: the points would not face', () => {
    const track = circleCurbs(12);
    const mixed = { leftCurb: closeCurbs(track).leftCurb, rightCurb: circleCurbs(13).rightCurb };
    expect(issueLines(bookRace({ track: mixed }))).toEqual([
      'track.rightCurb: 13 points but track.leftCurb has 12 points besides its closing point (the curbs must face point by point)',
    ]);
  });

  it('still refuses a zero-length segment inside a curb, naming its index in the file', () => {
    const file = closedFile();
    // Point 5 of the left curb written twice (points 5 and 6 the same), the closing copy kept.
    const left = file.track.leftCurb;
    const right = file.track.rightCurb;
    file.track = {
      leftCurb: [...left.slice(0, 18), ...left.slice(15, 18), ...left.slice(21)],
      rightCurb: right,
    };
    expect(issueLines(file)).toEqual(['track.leftCurb[5]: zero-length segment: point 6 is the same point']);
  });

  it('refuses a curb that repeats its first point twice at the end: one copy is dropped, not two', () => {
    const track = closeCurbs(closeCurbs(circleCurbs(12)));
    expect(issueLines(bookRace({ track }))).toEqual([
      'track.leftCurb[12]: zero-length segment: the last point repeats the first (the loop closes by itself)',
      'track.rightCurb[12]: zero-length segment: the last point repeats the first (the loop closes by itself)',
    ]);
  });

  it('does the same for the curbs of an nvmc-race/2 file', () => {
    const track = circleCurbs(12);
    const base = { tunnels: [], startPosition: [40, 0, 0] };
    const closed = parseRace(JSON.stringify(v2Race({ ...base, track: closeCurbs(track) })));
    const open = parseRace(JSON.stringify(v2Race({ ...base, track })));
    expect(closed.race).toEqual(open.race);
    expect(closed.warnings.map((w) => `${w.path}: ${w.message}`)).toEqual([
      `track.leftCurb: ${closedWarning}`,
      `track.rightCurb: ${closedWarning}`,
    ]);
    expect(closed.trackPointsAsWritten).toBe(13);
  });
});

describe('writing curbs', () => {
  it('writes the book format as the book does, the first point repeated: the fixture comes back exactly', () => {
    const { race } = parseRace(fixture('book-closed-curbs.js'));
    const book = raceToBookFile(race);
    expect(book).toEqual(closedFile());
    expect(readRaceSource(formatBookRace(book))).toEqual(closedFile());
    expect(JSON.parse(formatBookRace(book, { style: 'json' }))).toEqual(closedFile());
  });

  it('closes the curbs of a file that left the loop implicit, and of a v2 spline race', () => {
    const open = parseRace(JSON.stringify(withoutDuplicates())).race;
    expect(raceToBookFile(open).track).toEqual(closedFile().track);
    const spline = parseRace(JSON.stringify(v2Race())).race;
    const { leftCurb } = raceToBookFile(spline).track;
    expect(leftCurb).toHaveLength((32 + 1) * 3);
    expect(leftCurb.slice(-3)).toEqual(leftCurb.slice(0, 3));
    // Tunnels are open strips: their curbs are written as they are.
    expect(raceToBookFile(open).tunnels).toEqual(closedFile().tunnels);
  });

  it('writes nvmc-race/2 without the duplicate, and book → v2 → book gives the book file back', () => {
    const { race } = parseRace(fixture('book-closed-curbs.js'));
    const v2 = raceToV2File(race);
    expect(v2.track.leftCurb).toEqual(withoutDuplicates().track.leftCurb);
    expect(v2.track.rightCurb).toEqual(withoutDuplicates().track.rightCurb);
    const fromV2 = parseRace(formatV2Race(v2));
    expect(fromV2.warnings).toEqual([]);
    expect(fromV2.trackPointsAsWritten).toBe(16);
    expect(fromV2.race.track).toEqual(race.track);
    expect(raceToBookFile(fromV2.race)).toEqual(closedFile());
    expect(fromV2.race.id).toBe(race.id);
  });
});
