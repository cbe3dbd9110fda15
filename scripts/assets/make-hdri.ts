import { parseArgs } from 'node:util';
import { writeOrCheckAssets } from './asset-files';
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
  return writeOrCheckAssets(hdriFiles(), {
    script: 'make-hdri',
    out: values.out as string,
    check: values.check as boolean,
    command: 'npm run assets:hdri',
    noun: 'files',
  });
}

process.exitCode = main(process.argv.slice(2));
