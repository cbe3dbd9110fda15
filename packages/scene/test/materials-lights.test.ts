import { describe, expect, it } from 'vitest';
import { aabb } from '../src/bounds';
import { carHeadlights, raceLights } from '../src/lights';
import { carMaterials, raceMaterials } from '../src/materials';
import { carParts } from '../src/race/car';
import { bookExampleRace } from './helpers/races';

describe('materials and lights as plain data, built from the race and the car', () => {
  it("gives the ground, track and curbs the race's surface colours, every part a full material", () => {
    const race = bookExampleRace();
    const materials = raceMaterials(race);
    expect(materials.ground.baseColor).toEqual(race.materials[race.groundSurface].color);
    expect(materials.track.baseColor).toEqual(race.materials[race.track.surface].color);
    expect(materials.curbs.baseColor).toEqual(race.materials.curb.color);
    for (const m of [...Object.values(materials), ...Object.values(carMaterials())]) {
      expect(m.alphaMode).toBe('opaque');
      for (const v of [m.roughness, m.metalness, m.specular, ...m.baseColor]) {
        expect(v).toBeGreaterThanOrEqual(0);
        expect(v).toBeLessThanOrEqual(1);
      }
      // Emission is linear radiance: a light fitting may glow above 1 (the tunnels' panels), nothing below 0.
      for (const v of m.emission) {
        expect(v).toBeGreaterThanOrEqual(0);
        expect(v).toBeLessThanOrEqual(m.name === 'tunnel.lights' ? 4 : 1);
      }
    }
    // The lamp's head glows; the player's and the rivals' paints differ.
    expect(Math.max(...materials.lampHead.emission)).toBeGreaterThan(0);
    expect(carMaterials().body.baseColor).not.toEqual(carMaterials().rivalBody.baseColor);
  });

  it("lights the race with its sun, a point light under each lamp's head and its area lights", () => {
    const race = bookExampleRace();
    const lights = raceLights(race);
    const sun = lights.find((l) => l.kind === 'directional');
    expect(sun?.direction).toEqual(race.environment.weather.sunLightDirection);
    const points = lights.filter((l) => l.kind === 'point');
    expect(points).toHaveLength(race.lamps.length);
    points.forEach((light, i) => {
      const lamp = race.lamps[i];
      expect(light.position[0]).toBe(lamp.position[0]);
      expect(light.position[1]).toBeGreaterThan(lamp.position[1] + lamp.height * 0.9);
      expect(light.position[1]).toBeLessThanOrEqual(lamp.position[1] + lamp.height);
    });
    expect(lights.filter((l) => l.kind === 'area')).toHaveLength(race.areaLights.length);
  });

  it("puts the headlights where the book's client 6.2 does, turned to the car facing +z", () => {
    const box = aabb(carParts().body.positions);
    const [left, right] = carHeadlights(box);
    // The book's (∓0.6, 0.5, −1.9) in a car facing −z, 0.2 m behind the front of its body.
    expect(left.position).toEqual([0.6, 0.5, box.max[2] - 0.2]);
    expect(right.position).toEqual([-0.6, 0.5, box.max[2] - 0.2]);
    // normalize(−0.2, 0.2, −1) and normalize(0, 0.2, −1), turned half a turn.
    const k = 1 / Math.hypot(0.2, 0.2, 1);
    expect(left.direction.map((v) => +v.toFixed(12))).toEqual(
      [0.2 * k, 0.2 * k, k].map((v) => +v.toFixed(12)),
    );
    expect(right.direction[0]).toBeCloseTo(0, 12);
    expect(Math.hypot(...right.direction)).toBeCloseTo(1, 12);
    // The book compares cos α with cutOff = 0.2 and raises it to the fall-off 8.
    expect(Math.cos(left.cutoff)).toBeCloseTo(0.2, 12);
    expect(left.exponent).toBe(8);
  });
});
