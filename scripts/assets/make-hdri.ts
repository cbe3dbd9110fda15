import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { hdriFiles } from './hdri/hdri-files';

// `npm run assets:hdri`: chapter 7's HDR skies (hdri/hdri-sources.ts) from the CC0 panoramas of the
// dev dependency @pmndrs/assets (Poly Haven's, 512×256 EXR): each decoded (three's EXRLoader), its sun
// taken out into the light and the rest scaled to the renderer's units (hdri/hdri-sky.ts), written as a
// Radiance RGBE .hdr to assets/hdri/ with the suns' table skies.json beside them. No clock, no random
// numbers: the same sources write the same bytes; `--check` compares fresh files with the committed ones.

export const hdriDirectory = 'assets/hdri';

function main(argv: string[]): number {
  const { values } = parseArgs({
    args: argv,
    options: { out: { type: 'string', default: hdriDirectory }, check: { type: 'boolean', default: false } },
  });
  const out = values.out as string;
  const files = hdriFiles();
  let stale = 0;
  mkdirSync(out, { recursive: true });
  for (const [name, bytes] of files) {
    const path = join(out, name);
    if (values.check) {
      let committed: Buffer | null = null;
      try {
        committed = readFileSync(path);
      } catch {
        committed = null;
      }
      if (!committed || !Buffer.from(bytes).equals(committed)) {
        console.error(`make-hdri: ${path} differs from a fresh build: run npm run assets:hdri`);
        stale++;
      }
      continue;
    }
    writeFileSync(path, bytes);
    console.log(`make-hdri: wrote ${path} (${bytes.length} bytes)`);
  }
  if (values.check && stale === 0) console.log(`make-hdri: ${files.length} files up to date`);
  return stale === 0 ? 0 : 1;
}

process.exitCode = main(process.argv.slice(2));
