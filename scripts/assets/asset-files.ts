import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

/** What an asset script made: its file names (inside `out`) and their bytes. */
export type AssetFiles = readonly (readonly [name: string, bytes: Uint8Array])[];

export interface AssetOutput {
  /** The script's name, first on every line it prints (`make-hdri`). */
  script: string;
  /** The folder the files go to. */
  out: string;
  /** Compare with the files already there instead of writing (the scripts' `--check`). */
  check: boolean;
  /** The command that makes them again, told when one is stale (`npm run assets:hdri`). */
  command: string;
  /** What the files are, for the line that says they are all up to date (`files`, `textures`). */
  noun: string;
}

/**
 * Writes the files an asset script made into `out`, or with `check` compares each with the one there
 * (the committed asset): a missing or different file is named with the command that makes it again.
 * The assets are made without clocks or random numbers, so a fresh build is the same bytes as the
 * committed one unless its sources changed. Returns the exit code: 0, or 1 when any file is stale.
 */
export function writeOrCheckAssets(
  files: AssetFiles,
  { script, out, check, command, noun }: AssetOutput,
): number {
  let stale = 0;
  mkdirSync(out, { recursive: true });
  for (const [name, bytes] of files) {
    const path = join(out, name);
    if (check) {
      let committed: Buffer | null = null;
      try {
        committed = readFileSync(path);
      } catch {
        committed = null;
      }
      if (!committed || !Buffer.from(bytes).equals(committed)) {
        console.error(`${script}: ${path} differs from a fresh build: run ${command}`);
        stale++;
      }
      continue;
    }
    writeFileSync(path, bytes);
    console.log(`${script}: wrote ${path} (${bytes.length} bytes)`);
  }
  if (check && stale === 0) console.log(`${script}: ${files.length} ${noun} up to date`);
  return stale === 0 ? 0 : 1;
}
