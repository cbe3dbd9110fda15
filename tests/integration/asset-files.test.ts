import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, afterEach, describe, expect, it, vi } from 'vitest';
import { writeOrCheckAssets } from '../../scripts/assets/asset-files';

// The asset scripts' shared write / `--check` step (make-hdri, make-textures): a check names each
// stale or missing file with the command that makes it again and fails; a write leaves the bytes.
const work = mkdtempSync(join(tmpdir(), 'nvmc-asset-files-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));
afterEach(() => vi.restoreAllMocks());

const output = { script: 'make-test', command: 'npm run assets:test', noun: 'pictures' };
const files = [
  ['a.bin', new Uint8Array([1, 2, 3])],
  ['b.bin', new Uint8Array([4, 5])],
] as const;

describe('writeOrCheckAssets', () => {
  it('writes the files, then checks them up to date; a changed or missing one fails the check by name', () => {
    const out = join(work, 'made');
    const log = vi.spyOn(console, 'log').mockImplementation(() => {});
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    expect(writeOrCheckAssets(files, { ...output, out, check: false })).toBe(0);
    expect([...readFileSync(join(out, 'a.bin'))]).toEqual([1, 2, 3]);
    expect(writeOrCheckAssets(files, { ...output, out, check: true })).toBe(0);
    expect(log).toHaveBeenLastCalledWith('make-test: 2 pictures up to date');

    writeFileSync(join(out, 'b.bin'), new Uint8Array([4, 6]));
    expect(writeOrCheckAssets(files, { ...output, out, check: true })).toBe(1);
    expect(error).toHaveBeenCalledWith(
      `make-test: ${join(out, 'b.bin')} differs from a fresh build: run npm run assets:test`,
    );
    // A check writes nothing: the stale file is still the changed one.
    expect([...readFileSync(join(out, 'b.bin'))]).toEqual([4, 6]);
    error.mockClear();
    const missing = [...files, ['c.bin', new Uint8Array([7])]] as const;
    expect(writeOrCheckAssets(missing, { ...output, out, check: true })).toBe(1);
    expect(error).toHaveBeenCalledTimes(2);
    expect(error).toHaveBeenLastCalledWith(
      `make-test: ${join(out, 'c.bin')} differs from a fresh build: run npm run assets:test`,
    );
  });
});
