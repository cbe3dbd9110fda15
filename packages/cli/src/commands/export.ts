import { writeFile } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { WebIO } from '@gltf-transform/core';
import { RaceError } from '@nvmc/core';
import { gltfExtensions } from '@nvmc/scene/readers';
import { raceDocument } from '../export/race-gltf';
import { loadBuiltInCar } from '../render/built-in-car';
import { UsageError } from '../usage-error';
import { issueLines, loadRaceFile } from './validate';

/**
 * `nvmc export --race FILE --to gltf -o OUT.glb`: the race scene — the meshes the game draws, their
 * materials as PBR, the built-in car on the start line, the sun and lamps as KHR_lights_punctual, the
 * book's cameras — as one binary glTF file, for Blender or any other renderer (issue 17, CLI).
 */
export async function run(args: string[]): Promise<number> {
  let values: Record<string, string | undefined>;
  try {
    ({ values } = parseArgs({
      args,
      options: {
        race: { type: 'string' },
        to: { type: 'string' },
        output: { type: 'string', short: 'o' },
      },
      strict: true,
      allowPositionals: false,
    }));
  } catch (error) {
    throw new UsageError((error as Error).message);
  }
  if (values.race === undefined) throw new UsageError('--race FILE is required');
  if (values.to !== 'gltf') throw new UsageError(`--to must be gltf, got "${values.to ?? ''}"`);
  const output = values.output;
  if (output === undefined || !output.toLowerCase().endsWith('.glb'))
    throw new UsageError(`-o OUT.glb is required (a binary glTF file)${output ? `, got "${output}"` : ''}`);
  let document: ReturnType<typeof raceDocument>;
  try {
    const { race, warnings } = await loadRaceFile(values.race);
    process.stderr.write(issueLines(values.race, warnings, 'warning'));
    document = raceDocument(race, await loadBuiltInCar());
  } catch (error) {
    if (!(error instanceof RaceError)) throw error;
    process.stderr.write(issueLines(values.race, error.issues));
    return 1;
  }
  const bytes = await new WebIO().registerExtensions(gltfExtensions).writeBinary(document);
  await writeFile(output, bytes);
  const root = document.getRoot();
  process.stdout.write(
    `${JSON.stringify({ output, bytes: bytes.length, meshes: root.listMeshes().length, materials: root.listMaterials().length, lights: root.listNodes().filter((n) => n.getExtension('KHR_lights_punctual')).length, cameras: root.listCameras().length })}\n`,
  );
  return 0;
}
