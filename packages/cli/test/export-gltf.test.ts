import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseRace } from '@nvmc/core';
import { raceLights } from '@nvmc/scene';
import { readGltf } from '@nvmc/scene/readers';
import { raceParts } from '@nvmc/trace';
import { afterAll, describe, expect, it } from 'vitest';
import { run as exportScene } from '../src/commands/export';
import { run as render } from '../src/commands/render';
import { loadBuiltInCar } from '../src/render/built-in-car';
import { UsageError } from '../src/usage-error';
import { captureOutput } from './helpers/capture-output';

const root = fileURLToPath(new URL('../../../', import.meta.url));
const city = join(root, 'races/city.json');
const work = mkdtempSync(join(tmpdir(), 'nvmc-export-'));
const output = captureOutput();
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('nvmc export --to gltf', () => {
  it('writes the race scene as glTF that reads back with the same triangles, materials, lights and cameras', async () => {
    const file = join(work, 'city.glb');
    expect(await exportScene(['--race', city, '--to', 'gltf', '-o', file])).toBe(0);
    const model = await readGltf(new Uint8Array(readFileSync(file)), 'city.glb');

    const race = parseRace(readFileSync(city), { fileName: 'races/city.json' }).race;
    const lights = raceLights(race);
    const areaLights = lights.filter((l) => l.kind === 'area').length;
    const car = await loadBuiltInCar();
    const carPieces = [...car.body, ...car.wheels.flatMap((w) => w.pieces)];
    const triangles = (indices: ArrayLike<number>) => indices.length / 3;
    const expectedTriangles =
      raceParts(race).reduce((n, p) => n + triangles(p.mesh.indices), 0) +
      2 * areaLights +
      carPieces.reduce((n, p) => n + triangles(p.mesh.indices), 0);
    // Every node's mesh once (the export does not share meshes between nodes).
    let readTriangles = 0;
    for (const node of model.nodes)
      if (node.mesh !== null)
        for (const p of model.meshes[node.mesh].primitives) readTriangles += triangles(p.mesh.indices);
    expect(readTriangles).toBe(expectedTriangles);

    // The scenery's materials by part name, one per area light, one per car material.
    const partMaterials = new Set(raceParts(race).map((p) => p.name)).size;
    const carMaterials = new Set(carPieces.map((p) => p.material.name)).size;
    expect(model.materials.length).toBe(partMaterials + areaLights + carMaterials);
    const sunAndLamps = lights.filter((l) => l.kind === 'directional' || l.kind === 'point').length;
    expect(model.lights.length).toBe(sunAndLamps);
    expect(model.lights.filter((l) => l.type === 'directional').length).toBe(1);
    expect(model.cameras.map((c) => c.name)).toEqual(['top', 'chase', 'photographer', 'observer']);
    expect(JSON.parse(output.stdout)).toMatchObject({ lights: sunAndLamps, cameras: 4 });
  });

  it('renders again as a glTF scene from its cameras', async () => {
    const file = join(work, 'city-again.glb');
    expect(await exportScene(['--race', city, '--to', 'gltf', '-o', file])).toBe(0);
    const picture = join(work, 'again.png');
    const args = [
      '--scene',
      file,
      '--camera',
      'chase',
      '--method',
      'whitted',
      '--width',
      '8',
      '--threads',
      '1',
    ];
    expect(await render([...args, '-o', picture])).toBe(0);
    expect(JSON.parse(output.stdout.trim().split('\n').at(-1) ?? '')).toMatchObject({
      camera: 'chase',
      width: 8,
      height: 5,
    });
  });

  it.each([
    [['--to', 'gltf', '-o', 'x.glb'], '--race FILE is required'],
    [['--race', 'r.json', '--to', 'obj', '-o', 'x.glb'], '--to must be gltf, got "obj"'],
    [
      ['--race', 'r.json', '--to', 'gltf', '-o', 'x.gltf'],
      '-o OUT.glb is required (a binary glTF file), got "x.gltf"',
    ],
  ])('refuses %j: %s', async (args, message) => {
    await expect(exportScene(args)).rejects.toThrow(new UsageError(message));
  });
});
