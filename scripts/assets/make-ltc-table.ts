import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { encodeLtcTable, fitLtcTable } from '@nvmc/scene';

// `npm run assets:ltc`: fits the linearly transformed cosines of our Cook–Torrance lobe (the `ltc`
// area lights, packages/scene/src/area-light/ltc-fit.ts) and writes assets/ltc/cook-torrance.ltc. The
// fit has no random numbers and no clock (stratified grids, Nelder–Mead from fixed starts), so the same
// sources write the same bytes; `--check` compares a fresh fit with the committed file instead.

export const ltcTableFile = 'assets/ltc/cook-torrance.ltc';
export const ltcTableSize = 32;

function main(argv: string[]): number {
  const { values } = parseArgs({
    args: argv,
    options: {
      out: { type: 'string', default: ltcTableFile },
      size: { type: 'string', default: String(ltcTableSize) },
      check: { type: 'boolean', default: false },
    },
  });
  const size = Number(values.size);
  if (!Number.isInteger(size) || size < 2 || size > 256) {
    console.error(`make-ltc-table: --size=${values.size} is not an integer in 2 … 256`);
    return 2;
  }
  const out = values.out as string;
  const bytes = encodeLtcTable(
    fitLtcTable(size, (i) => process.stderr.write(`make-ltc-table: roughness column ${i} fitted\n`)),
  );
  if (values.check) {
    let committed: Buffer | null = null;
    try {
      committed = readFileSync(out);
    } catch {
      committed = null;
    }
    if (!committed || !Buffer.from(bytes).equals(committed)) {
      console.error(`make-ltc-table: ${out} differs from a fresh fit: run npm run assets:ltc`);
      return 1;
    }
    console.log(`make-ltc-table: ${out} is up to date`);
    return 0;
  }
  writeFileSync(out, bytes);
  console.log(`make-ltc-table: wrote ${out} (${size}×${size} cells, ${bytes.length} bytes)`);
  return 0;
}

process.exitCode = main(process.argv.slice(2));
