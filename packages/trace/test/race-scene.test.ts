import { readFileSync } from 'node:fs';
import { parseRace } from '@nvmc/core';
import { carMaterials, raceLights, raceMaterials } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { raceParts } from '../src/scene/race-geometry';
import { raceScene, traceMaterial } from '../src/scene/race-scene';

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
    // The lamp poles are metal in the shared data: a conductor of that colour and roughness here.
    const pole = raceMaterials(race).lampPole;
    expect(traceMaterial(pole)).toEqual({
      kind: 'conductor',
      f0: [...pole.baseColor],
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
