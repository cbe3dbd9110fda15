import { readFileSync } from 'node:fs';
import { parseRace } from '@nvmc/core';
import { describe, expect, it, vi } from 'vitest';
import { readRaceFile } from '../../src/race/read-race-file';

// The full reader (with JSON5) is watched: a strict-JSON file must not need it. (The package's index
// re-exports the same module, so `parseRace` below is watched too: counts are cleared after it.)
vi.mock('@nvmc/core/race-reader', async (importOriginal) => {
  const real = await importOriginal<typeof import('@nvmc/core/race-reader')>();
  return { parseRace: vi.fn(real.parseRace) };
});
const { parseRace: fullReader } = await import('@nvmc/core/race-reader');

const repository = new URL('../../../../', import.meta.url);

describe('reading a race file in the browser (race/read-race-file.ts)', () => {
  it('reads a shipped race, strict JSON, as parseRace does, without loading the JSON5 reader', async () => {
    const text = readFileSync(new URL('races/city.json', repository), 'utf8');
    const expected = parseRace(text, { fileName: 'city' });
    vi.mocked(fullReader).mockClear();
    expect(await readRaceFile(text, { fileName: 'city' })).toEqual(expected);
    expect(fullReader).not.toHaveBeenCalled();
  });

  it("reads the book's JavaScript race with the JSON5 reader, loaded then", async () => {
    const text = readFileSync(new URL('packages/core/test/fixtures/book-oval.js', repository), 'utf8');
    const expected = parseRace(text, { fileName: 'oval' });
    vi.mocked(fullReader).mockClear();
    expect(await readRaceFile(text, { fileName: 'oval' })).toEqual(expected);
    expect(fullReader).toHaveBeenCalledTimes(1);
  });

  it("names a syntax error as the server's reader does (JSON5's line and column)", async () => {
    const text = '{\n  "startPosition": [0, 0, 0],\n  "bbox": @\n}';
    let server = '';
    try {
      parseRace(text);
    } catch (error) {
      server = (error as Error).message;
    }
    expect(server).toMatch(/not valid JSON5: .* at 3:/);
    await expect(readRaceFile(text)).rejects.toThrow(server);
  });
});
