import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { bookExport } from '../../../../scripts/races/book-export';
import { parseRace } from '../../src/index';
import { readRace, roadStrip } from './road-strip';

function readBook(id: string): string {
  return readFileSync(fileURLToPath(new URL(`../../../../races/book/${id}.js`, import.meta.url)), 'utf8');
}

describe.each(['city', 'countryside'])('loading the shipped race %s', (id) => {
  const { text, race: file } = readRace(id);

  it('parses as nvmc-race/2 with no warnings, sampled as the tests sample it', () => {
    const { race, format, warnings } = parseRace(text);
    expect(format).toBe('nvmc-race/2');
    expect(warnings).toEqual([]);
    const strip = roadStrip(file);
    expect(race.track.centerline.length).toBe(strip.centerline.length);
    for (let i = 0; i < strip.left.length; i++) {
      expect(race.track.leftCurb[i][0]).toBeCloseTo(strip.left[i][0], 9);
      expect(race.track.leftCurb[i][2]).toBeCloseTo(strip.left[i][1], 9);
    }
    expect(race.tunnels.length).toBe(file.tunnels!.length);
    expect(race.areaLights.length).toBe(file.areaLights!.length);
    expect(race.buildings.every((b) => !b.listedClockwise)).toBe(true);
  });

  it('is exported in the book format (races/book), up to date, and the book export loads warning only of its closed curbs', () => {
    const book = readBook(id);
    expect(book.startsWith('NVMC.DefaultRace = {')).toBe(true);
    expect(book).toBe(bookExport(text));
    const { race, format, warnings } = parseRace(book, { fileName: `${id}.js` });
    expect(format).toBe('book');
    // The export closes each curb as the book's published races do: the first point repeated at the end.
    const closed = 'the last point repeats the first; the loop is closed once';
    expect(warnings).toEqual([
      { path: 'track.leftCurb', message: closed },
      { path: 'track.rightCurb', message: closed },
    ]);
    const v2 = parseRace(text).race;
    expect(race.track.leftCurb).toEqual(v2.track.leftCurb);
    expect(race.tunnels.length).toBe(v2.tunnels.length);
    expect(race.trees.length).toBe(v2.trees.length);
    expect(race.lamps.length).toBe(v2.lamps.length);
    expect(race.buildings.length).toBe(v2.buildings.length);
    expect(race.areaLights.length).toBe(v2.areaLights.length);
  });
});
