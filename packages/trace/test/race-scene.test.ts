import { readFileSync } from 'node:fs';
import { defaultArcadeSpec, parseRace } from '@nvmc/core';
import {
  aabb,
  carMaterials,
  carModelFromModel,
  mergeAabbs,
  raceLights,
  raceMaterials,
  srgbToLinear,
} from '@nvmc/scene';
import { readGltf } from '@nvmc/scene/readers';
import { describe, expect, it } from 'vitest';
import { raceParts } from '../src/scene/race-geometry';
import { raceScene, traceMaterial } from '../src/scene/race-scene';
import type { SceneDescription } from '../src/scene/trace-scene';

// The race adapter takes its materials and lights from @nvmc/scene (materials.ts, lights.ts), the
// data the game's renderer uses, not from tables of its own.

const raceFile = new URL('../../../races/city.json', import.meta.url);
const race = parseRace(readFileSync(raceFile), { fileName: 'races/city.json' }).race;

describe('race scene', () => {
  const description = raceScene(race);

  it("every scenery part wears @nvmc/scene's material for that part, as the tracer's kind", () => {
    const shared = Object.values(raceMaterials(race));
    const parts = raceParts(race);
    parts.forEach((part, i) => {
      const material = shared.find((m) => m.name === part.name);
      expect(material, part.name).toBeDefined();
      if (material)
        expect(description.materials[description.objects[i].material]).toEqual(traceMaterial(material));
    });
    // The lamp poles are metal in the shared data: a conductor of that colour (picked as sRGB, so
    // decoded to the linear reflectance the raster frame lights with too) and roughness here.
    const pole = raceMaterials(race).lampPole;
    expect(pole.baseColorSpace).toBe('srgb');
    expect(traceMaterial(pole)).toEqual({
      kind: 'conductor',
      f0: pole.baseColor.map(srgbToLinear),
      roughness: pole.roughness,
    });
    // The car's paint is the shared car body.
    expect(description.materials).toContainEqual(traceMaterial(carMaterials().body));
  });

  it("the sun and the lamps are @nvmc/scene's lights: the same direction, positions and colour ratios", () => {
    const lights = raceLights(race);
    const sun = lights.find((l) => l.kind === 'directional');
    if (!sun || !description.sun) throw new Error('the city race has a sun');
    const length = Math.hypot(...sun.direction);
    for (let a = 0; a < 3; a++)
      expect(description.sun.direction[a]).toBeCloseTo(sun.direction[a] / length, 12);
    const ratio = description.sun.irradiance.map((e, c) => e / sun.color[c]);
    expect(ratio[1]).toBeCloseTo(ratio[0], 12);
    expect(ratio[2]).toBeCloseTo(ratio[0], 12);
    const lamps = lights.filter((l) => l.kind === 'point');
    expect(description.lamps?.length).toBe(lamps.length);
    description.lamps?.forEach((lamp, i) => {
      expect(lamp.position).toEqual([...lamps[i].position]);
      expect(lamp.intensity[1] / lamp.intensity[0]).toBeCloseTo(lamps[i].color[1] / lamps[i].color[0], 12);
    });
    // One emissive rectangle (two triangles) per area light.
    const areas = lights.filter((l) => l.kind === 'area');
    expect(description.objects.filter((o) => o.mesh.name?.startsWith('area.')).length).toBe(areas.length);
  });
});

describe('race scene with the built-in glTF car', () => {
  it('puts every triangle of the fitted model on the start line, its windows glass and chrome metal', async () => {
    const bytes = new Uint8Array(readFileSync(new URL('../../../assets/cars/nvmc-car.glb', import.meta.url)));
    const carModel = carModelFromModel(await readGltf(bytes, 'nvmc-car.glb'), defaultArcadeSpec);
    const withModel = raceScene(race, { carModel });
    const without = raceScene(race, { car: false });
    const triangles = (d: SceneDescription) => d.objects.reduce((n, o) => n + o.mesh.indices.length / 3, 0);
    const modelTriangles = [...carModel.body, ...carModel.wheels.flatMap((w) => w.pieces)].reduce(
      (n, p) => n + p.mesh.indices.length / 3,
      0,
    );
    expect(triangles(withModel)).toBe(triangles(without) + modelTriangles);
    const carObjects = withModel.objects.slice(without.objects.length);
    const box = mergeAabbs(carObjects.map((o) => aabb(o.mesh.positions)));
    // Standing on the start (the ground at the start's height), about the car's size round it.
    expect(box.min[1]).toBeCloseTo(race.startPosition[1], 3);
    for (const a of [0, 2]) {
      expect(box.min[a]).toBeLessThan(race.startPosition[a]);
      expect(box.max[a]).toBeGreaterThan(race.startPosition[a]);
    }
    const diagonal = Math.hypot(box.max[0] - box.min[0], box.max[2] - box.min[2]);
    expect(diagonal).toBeCloseTo(
      Math.hypot(carModel.box.max[0] - carModel.box.min[0], carModel.box.max[2] - carModel.box.min[2]),
      1,
    );
    const kinds = new Set(carObjects.map((o) => withModel.materials[o.material].kind));
    expect(kinds).toEqual(new Set(['diffuse', 'conductor', 'dielectric']));
  });
});

describe('race scene with the cars where the game shows them', () => {
  it('places one car per frame given, in its own paint, and takes the sun and sky it is given', () => {
    const without = raceScene(race, { car: false });
    const triangles = (d: SceneDescription) => d.objects.reduce((n, o) => n + o.mesh.indices.length / 3, 0);
    const one = triangles(raceScene(race)) - triangles(without);
    const frames = [
      { frame: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 20, 1] },
      {
        frame: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -30, 0, 5, 1],
        paint: [0.1, 0.3, 0.9] as [number, number, number],
      },
    ];
    const sun = {
      direction: [0, 1, 0] as [number, number, number],
      irradiance: [1, 1, 1] as [number, number, number],
      angularRadius: 0.01,
    };
    const sky = { kind: 'uniform' as const, radiance: [0.2, 0.3, 0.4] as [number, number, number] };
    const placed = raceScene(race, { cars: frames, sun, sky });
    expect(triangles(placed)).toBe(triangles(without) + 2 * one);
    const cars = placed.objects.slice(without.objects.length);
    // The first car's pieces stand round (10, 20), the second's round (−30, 5).
    const centre = (objects: typeof cars) => {
      const box = mergeAabbs(objects.map((o) => aabb(o.mesh.positions)));
      return [(box.min[0] + box.max[0]) / 2, (box.min[2] + box.max[2]) / 2];
    };
    const half = cars.length / 2;
    const [x0, z0] = centre(cars.slice(0, half));
    const [x1, z1] = centre(cars.slice(half));
    expect(Math.hypot(x0 - 10, z0 - 20)).toBeLessThan(1);
    expect(Math.hypot(x1 + 30, z1 - 5)).toBeLessThan(1);
    // The second wears its paint; the first the shared car body's.
    expect(placed.materials[cars[half].material]).toMatchObject({ kind: 'diffuse', albedo: [0.1, 0.3, 0.9] });
    expect(placed.materials[cars[0].material]).toEqual(traceMaterial(carMaterials().body));
    expect(placed.sun).toEqual(sun);
    expect(placed.sky).toEqual(sky);
  });
});
