import { describe, expect, it } from 'vitest';
import { defaultEnvironment } from '../../src/race/defaults';
import { formatBookRace, formatV2Race } from '../../src/race/format-file';
import { parseRace } from '../../src/race/parse-race';
import { readRaceSource } from '../../src/race/source-text';
import { raceToBookFile } from '../../src/race/to-book';
import { raceToV2File } from '../../src/race/to-v2';
import { fixture, issueLines, v2Race } from './race-samples';

/**
 * What hand-written book-era files do that a strict reader would refuse (issue 10). Each fixture in
 * fixtures/book-era/ is the format document's example race (fixtures/book-synthetic.js) written one
 * such way; it must read as that race, value for value.
 */

const example = parseRace(fixture('book-synthetic.js')).race;
const read = (name: string) => parseRace(fixture(`book-era/${name}`));

describe('hand-written book-era files', () => {
  it.each([
    ['trailing-commas.js', 'a trailing comma after every element and member, quoted keys'],
    ['comments.js', 'line and block comments before, inside and after the object'],
    ['var-wrapper.js', 'var race = { … };'],
    ['namespace-wrapper.js', 'NVMC.DefaultRace = { … } without the final semicolon'],
    ['export-const.js', 'export const DefaultRace = { … };'],
  ])('%s (%s) reads as the example race', (name) => {
    const { race, warnings } = read(name);
    expect(warnings).toEqual([]);
    expect(race).toEqual(example);
  });

  it('odd-numbers.js: -0, .8, 10., +4, -3e1 and 0.40 read as the numbers they are, -0 as 0', () => {
    const { race, warnings } = read('odd-numbers.js');
    expect(warnings).toEqual([]);
    // toEqual tells -0 from 0: the race is the example's exactly, every zero a plain zero.
    expect(race).toEqual(example);
    expect(Object.is(race.startPosition[0], 0)).toBe(true);
    expect(Object.is(race.environment.weather.cloudDensity, 0)).toBe(true);
    expect(race.areaLights[0].color).toEqual([0.8, 0.8, 0.8]);
    // Written back, no `-0` and no sign is lost or invented.
    expect(formatBookRace(raceToBookFile(race))).toBe(formatBookRace(raceToBookFile(example)));
  });

  it('extra-keys.js: unknown top-level keys are warned about and kept as extensions', () => {
    const { race, warnings } = read('extra-keys.js');
    expect(warnings).toEqual(
      ['title', 'author', 'laps', 'notes'].map((path) => ({
        path,
        message: 'unknown key, kept as an extension',
      })),
    );
    const extensions = {
      title: 'Square one',
      author: 'a course assistant',
      laps: 3,
      notes: { exercise: 4, hints: ['tunnel first', null, true] },
    };
    expect(race.extensions).toEqual(extensions);
    // The race itself is the example's; only the extensions (and so the id) differ.
    const { extensions: _, id, ...rest } = race;
    const { id: exampleId, ...exampleRest } = example;
    expect(rest).toEqual(exampleRest);
    expect(id).not.toBe(exampleId);
  });

  it('extra-keys.js: nvmc-race/2 keeps them under extensions, the book format at its top level, both ways', () => {
    const { race } = read('extra-keys.js');
    const v2 = raceToV2File(race);
    expect(v2.extensions).toEqual(race.extensions);
    const fromV2 = parseRace(formatV2Race(v2));
    // Under `extensions` they are known to be extensions: no warning the second time.
    expect(fromV2.warnings).toEqual([]);
    expect(fromV2.race.extensions).toEqual(race.extensions);
    const original = readRaceSource(fixture('book-era/extra-keys.js')) as Record<string, unknown>;
    const book = raceToBookFile(fromV2.race);
    // The example closes no curb; the book writer does (closed-curbs.test.ts): compare the rest.
    expect({ ...book, track: undefined }).toEqual({ ...original, track: undefined });
    const again = parseRace(formatBookRace(book));
    expect(again.race.extensions).toEqual(race.extensions);
    expect(again.race.id).toBe(race.id);
  });

  it('no-weather.js: a missing weather takes the defaults', () => {
    const { race, warnings } = read('no-weather.js');
    expect(warnings).toEqual([]);
    const { sunLightDirection, cloudDensity, rainStrength } = defaultEnvironment.weather;
    const length = Math.hypot(...sunLightDirection);
    expect(race.environment.weather).toEqual({
      sunLightDirection: sunLightDirection.map((v) => v / length),
      sunLightDirectionAsWritten: sunLightDirection,
      cloudDensity,
      rainStrength,
    });
    expect(race.environment.timeOfDay).toBe(defaultEnvironment.timeOfDay);
    // The example's weather is the default one: the races are the same.
    expect(race).toEqual(example);
  });

  it('no-arealigths.js: a missing arealigths means no area lights', () => {
    const { race, warnings } = read('no-arealigths.js');
    expect(warnings).toEqual([]);
    expect(race.areaLights).toEqual([]);
    const { areaLights, id, ...rest } = race;
    const { areaLights: _, id: __, ...exampleRest } = example;
    expect(rest).toEqual(exampleRest);
  });
});

describe('extensions in nvmc-race/2', () => {
  it('warns about an unknown top-level key of a v2 file and keeps it under extensions', () => {
    const { race, warnings } = parseRace(JSON.stringify(v2Race({ lapRecord: 61.5 })));
    expect(warnings).toEqual([{ path: 'lapRecord', message: 'unknown key, kept under extensions' }]);
    expect(race.extensions).toEqual({ lapRecord: 61.5 });
    expect(raceToV2File(race).extensions).toEqual({ lapRecord: 61.5 });
  });

  it('ignores, with a warning, a book key at the top level of a v2 file (v2 has its own name for it)', () => {
    const { race, warnings } = parseRace(JSON.stringify(v2Race({ weather: {}, arealigths: [] })));
    expect(warnings).toEqual([
      { path: 'weather', message: 'unknown key, ignored (nvmc-race/2 calls it environment.weather)' },
      { path: 'arealigths', message: 'unknown key, ignored (nvmc-race/2 calls it areaLights)' },
    ]);
    expect(race.extensions).toBeUndefined();
  });

  it('refuses an extension named as a key of the book, and a key given twice', () => {
    expect(issueLines(v2Race({ extensions: { track: 1, format: 'x', laps: 3 } }))).toEqual([
      'extensions.track: "track" cannot be an extension: the book\'s format has a key of that name',
      'extensions.format: "format" cannot be an extension: it names the format of a file',
    ]);
    expect(issueLines(v2Race({ extensions: { laps: 3 }, laps: 4 }))).toEqual([
      'laps: also given as extensions.laps: give it once',
    ]);
  });
});
