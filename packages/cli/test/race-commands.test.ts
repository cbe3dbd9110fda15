import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseRace } from '@nvmc/core';
import { afterAll, describe, expect, it } from 'vitest';
import { readRaceSource } from '../../core/src/race/source-text';
import { run as convert } from '../src/commands/convert';
import { run as validate } from '../src/commands/validate';
import { UsageError } from '../src/usage-error';
import { captureOutput } from './helpers/capture-output';

const root = fileURLToPath(new URL('../../../', import.meta.url));
const nvmc = join(root, 'packages/cli/bin/nvmc.js');
const fixtures = join(root, 'packages/core/test/fixtures');
const synthetic = join(fixtures, 'book-synthetic.js');
/** A book-layout race whose curbs repeat their first point at the end (17 triples, 16 points). */
const closedCurbs = join(fixtures, 'book-closed-curbs.js');
const closedWarning = 'the last point repeats the first; the loop is closed once';
const work = mkdtempSync(join(tmpdir(), 'nvmc-race-cli-'));

const output = captureOutput();
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('nvmc validate', () => {
  it('prints one JSON line per valid file and exits 0', async () => {
    expect(await validate([synthetic, join(fixtures, 'book-oval.js')])).toBe(0);
    const lines = output.stdout
      .trim()
      .split('\n')
      .map((line) => JSON.parse(line));
    expect(lines).toHaveLength(2);
    expect(lines[0]).toEqual({
      file: synthetic,
      ok: true,
      format: 'book',
      counts: { trackPoints: 4, tunnels: 1, buildings: 1, trees: 1, lamps: 1, areaLights: 1 },
      trackLength: 208,
      warnings: [],
    });
    expect(lines[1].counts.trackPoints).toBe(24);
    expect(output.stderr).toBe('');
  });

  it('prints error: FILE: PATH: REASON for an invalid file and exits 1, still checking the others', async () => {
    const bad = join(work, 'bad.json');
    const race = readFileSync(synthetic, 'utf8').replace('leftCurb : [ -30, 0, -30,', 'leftCurb : [ -30, 0,');
    writeFileSync(bad, race);
    expect(await validate([bad, synthetic])).toBe(1);
    expect(output.stderr).toBe(`error: ${bad}: track.leftCurb: length 11 is not a multiple of 3\n`);
    expect(output.stdout.trim().split('\n')).toHaveLength(1);
  });

  it('reports a missing file as an error of that file', async () => {
    const missing = join(work, 'missing.json');
    expect(await validate([missing])).toBe(1);
    expect(output.stderr).toBe(`error: ${missing}: $: cannot read: ENOENT\n`);
  });

  it('refuses a file over 16 MiB without reading it', async () => {
    const huge = join(work, 'huge.json');
    writeFileSync(huge, Buffer.alloc(16 * 1024 * 1024 + 1, 0x20));
    expect(await validate([huge])).toBe(1);
    expect(output.stderr).toBe(`error: ${huge}: $: file is 16777217 bytes, over the 16 MiB limit\n`);
  });

  it('lists warnings in the JSON line', async () => {
    const warned = join(work, 'warned.js');
    writeFileSync(
      warned,
      readFileSync(synthetic, 'utf8').replace('[ 40, 0, 40 ], height : 3', '[ 400, 0, 40 ], height : 3'),
    );
    expect(await validate([warned])).toBe(0);
    expect(JSON.parse(output.stdout).warnings).toEqual([
      { path: 'trees[0].position', message: 'outside the bbox' },
    ]);
  });

  it('accepts curbs that repeat their first point: exit 0, the counts as written, one warning per curb', async () => {
    expect(await validate([closedCurbs])).toBe(0);
    expect(output.stderr).toBe('');
    expect(JSON.parse(output.stdout)).toEqual({
      file: closedCurbs,
      ok: true,
      format: 'book',
      counts: { trackPoints: 17, tunnels: 1, buildings: 1, trees: 3, lamps: 2, areaLights: 1 },
      trackLength: parseRace(readFileSync(closedCurbs)).race.track.length,
      warnings: [
        { path: 'track.leftCurb', message: closedWarning },
        { path: 'track.rightCurb', message: closedWarning },
      ],
    });
  });

  it('still refuses a zero-length segment inside a curb, naming its index', async () => {
    const bad = join(work, 'interior-duplicate.js');
    // Point 3 of the right curb written again as point 4.
    writeFileSync(
      bad,
      readFileSync(closedCurbs, 'utf8').replace('0, 0, 36,  -21.43', '21.43, 0, 33.26,  -21.43'),
    );
    expect(await validate([bad])).toBe(1);
    expect(output.stderr).toBe(
      `error: ${bad}: track.rightCurb[3]: zero-length segment: point 4 is the same point\n`,
    );
  });

  it('needs at least one file', async () => {
    await expect(validate([])).rejects.toBeInstanceOf(UsageError);
    await expect(validate(['--strict', synthetic])).rejects.toBeInstanceOf(UsageError);
  });
});

describe('nvmc convert', () => {
  it('converts book → v2 → book and gives the book file back', async () => {
    const v2 = join(work, 'synthetic.json');
    const book = join(work, 'synthetic-again.js');
    expect(await convert([synthetic, '--to', 'v2', '-o', v2])).toBe(0);
    expect(JSON.parse(readFileSync(v2, 'utf8')).format).toBe('nvmc-race/2');
    expect(await convert([v2, '--to', 'book', '-o', book])).toBe(0);
    const text = readFileSync(book, 'utf8');
    expect(text.startsWith('NVMC.DefaultRace = {')).toBe(true);
    const original = parseRace(readFileSync(synthetic)).race;
    const again = parseRace(text).race;
    expect(again.track).toEqual(original.track);
    expect(again.buildings).toEqual(original.buildings);
    expect(again.id).toBe(original.id);
  });

  it('writes book JSON when OUT ends in .json or --style json is given, and stdout for -', async () => {
    const out = join(work, 'book.json');
    expect(await convert([synthetic, '--to', 'book', '-o', out])).toBe(0);
    expect(JSON.parse(readFileSync(out, 'utf8')).arealigths).toHaveLength(1);
    expect(await convert([synthetic, '--to', 'book', '--style', 'json', '-o', '-'])).toBe(0);
    // The example's 4 points per curb, and the first repeated at the end as the book writes it.
    expect(JSON.parse(output.stdout).track.leftCurb).toHaveLength(15);
  });

  it('converts a book file with closed curbs: v2 without the duplicate, book with it, both read back the same', async () => {
    const v2 = join(work, 'closed.json');
    const book = join(work, 'closed-again.js');
    expect(await convert([closedCurbs, '--to', 'v2', '-o', v2])).toBe(0);
    expect(output.stderr).toBe(
      ['leftCurb', 'rightCurb']
        .map((curb) => `warning: ${closedCurbs}: track.${curb}: ${closedWarning}\n`)
        .join(''),
    );
    const v2File = JSON.parse(readFileSync(v2, 'utf8'));
    expect(v2File.track.leftCurb).toHaveLength(16 * 3);
    expect(v2File.track.rightCurb).toHaveLength(16 * 3);
    expect(await convert([v2, '--to', 'book', '-o', book])).toBe(0);
    const original = parseRace(readFileSync(closedCurbs));
    const fromV2 = parseRace(readFileSync(v2));
    const again = parseRace(readFileSync(book));
    expect(fromV2.warnings).toEqual([]);
    expect(fromV2.race.track).toEqual(original.race.track);
    expect(again.race).toEqual(original.race);
    expect(again.trackPointsAsWritten).toBe(17);
    // The file itself comes back, value for value: the closing points where the book puts them.
    expect(readRaceSource(readFileSync(book))).toEqual(readRaceSource(readFileSync(closedCurbs)));
  });

  it('prints the errors of an invalid input and exits 1 without writing', async () => {
    const bad = join(work, 'negative.json');
    writeFileSync(bad, readFileSync(synthetic, 'utf8').replace('height : 4', 'height : -4'));
    const out = join(work, 'never.json');
    expect(await convert([bad, '--to', 'v2', '-o', out])).toBe(1);
    expect(output.stderr).toBe(`error: ${bad}: lamps[0].height: must be > 0\n`);
    expect(readdirSync(work)).not.toContain('never.json');
  });

  it.each([
    [[synthetic, '-o', '-']],
    [[synthetic, '--to', 'v3', '-o', '-']],
    [[synthetic, '--to', 'v2']],
    [['--to', 'v2', '-o', '-']],
    [[synthetic, synthetic, '--to', 'v2', '-o', '-']],
    [[synthetic, '--to', 'book', '--style', 'yaml', '-o', '-']],
    [[synthetic, '--to', 'v2', '--style', 'js', '-o', '-']],
    [[synthetic, '--to', 'v2', '-o', '-', '--colour']],
  ])('refuses bad arguments %j', async (args) => {
    await expect(convert(args)).rejects.toBeInstanceOf(UsageError);
  });
});

describe('the nvmc command', () => {
  it('validates the committed races (races/*.json) with exit 0 and no warnings', () => {
    const races = readdirSync(join(root, 'races'))
      .filter((name) => name.endsWith('.json'))
      .map((name) => join(root, 'races', name));
    expect(races.length).toBeGreaterThan(0);
    const result = spawnSync(process.execPath, [nvmc, 'validate', ...races], { encoding: 'utf8' });
    expect(result.stderr).toBe('');
    expect(result.status).toBe(0);
    const lines = result.stdout
      .trim()
      .split('\n')
      .map((line) => JSON.parse(line));
    expect(lines.map((line) => [line.ok, line.format, line.warnings])).toEqual(
      races.map(() => [true, 'nvmc-race/2', []]),
    );
  });

  it('prints usage and exits 2 for bad arguments', () => {
    for (const args of [['validate'], ['convert', synthetic, '--to', 'nowhere', '-o', '-']]) {
      const result = spawnSync(process.execPath, [nvmc, ...args], { encoding: 'utf8' });
      expect(result.status).toBe(2);
      expect(result.stderr).toContain('Usage: nvmc');
    }
  });
});
