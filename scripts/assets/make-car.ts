import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { parseArgs } from 'node:util';
import { carAssetPath, carGlb, carPack, carPackPath } from './car/car-glb';

// `npm run assets:car`: writes the built-in car, assets/cars/nvmc-car.glb, from car/car-shape.ts, and
// its pack beside it (nvmc-car.carpack: the GLB read and fitted, what the client's first frame draws). No
// clock and no randomness go in, so the same sources always write the same bytes; `--check` compares a
// fresh build with the committed file instead of writing it.

async function main(argv: string[]): Promise<number> {
  const { values } = parseArgs({
    args: argv,
    options: { out: { type: 'string', default: carAssetPath }, check: { type: 'boolean', default: false } },
  });
  const out = values.out as string;
  const bytes = await carGlb();
  const packOut = out === carAssetPath ? carPackPath : out.replace(/\.glb$/i, '') + '.carpack';
  const files: [string, Uint8Array][] = [
    [out, bytes],
    [packOut, await carPack(bytes)],
  ];
  if (values.check) {
    for (const [path, fresh] of files) {
      const committed = readFileSync(path);
      if (!Buffer.from(fresh).equals(committed)) {
        console.error(`make-car: ${path} differs from a fresh build: run npm run assets:car`);
        return 1;
      }
      console.log(`make-car: ${path} is up to date (${fresh.length} bytes)`);
    }
    return 0;
  }
  for (const [path, fresh] of files) {
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, fresh);
    console.log(`make-car: wrote ${path} (${fresh.length} bytes)`);
  }
  return 0;
}

process.exitCode = await main(process.argv.slice(2));
