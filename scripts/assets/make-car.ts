import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { parseArgs } from 'node:util';
import { carAssetPath, carGlb } from './car/car-glb';

// `npm run assets:car`: writes the built-in car, assets/cars/nvmc-car.glb, from car/car-shape.ts. No
// clock and no randomness go in, so the same sources always write the same bytes; `--check` compares a
// fresh build with the committed file instead of writing it.

async function main(argv: string[]): Promise<number> {
  const { values } = parseArgs({
    args: argv,
    options: { out: { type: 'string', default: carAssetPath }, check: { type: 'boolean', default: false } },
  });
  const out = values.out as string;
  const bytes = await carGlb();
  if (values.check) {
    const committed = readFileSync(out);
    if (!Buffer.from(bytes).equals(committed)) {
      console.error(`make-car: ${out} differs from a fresh build: run npm run assets:car`);
      return 1;
    }
    console.log(`make-car: ${out} is up to date (${bytes.length} bytes)`);
    return 0;
  }
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, bytes);
  console.log(`make-car: wrote ${out} (${bytes.length} bytes)`);
  return 0;
}

process.exitCode = await main(process.argv.slice(2));
