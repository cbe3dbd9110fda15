import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace } from '@nvmc/core';
import { aabb, carHeadlights, carParts } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  areaLightCorners,
  areaLightRadiance,
  areaLightSamples,
  FrameLightBuilder,
  floatsPerPointLight,
} from '../../../src/render/lighting/frame-lights';
import { presetSettings } from '../../../src/settings/presets';

const racesDir = join(import.meta.dirname, '../../../../../races');
const city = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'), { fileName: 'city' }).race;
const identity = mat4.create();
const headlights = carHeadlights(aabb(carParts().body.positions));
const car = { bodies: [mat4.fromTranslation(mat4.create(), [5, 0, 7]) as Float32Array], headlights };

describe("chapter 6's light list, built each frame from the race, the cars and the settings", () => {
  const settings = presetSettings('6');

  it('by day: the sun, the area lights, no lamps and no headlights (auto); at 21 h every lamp and both headlights', () => {
    const builder = new FrameLightBuilder(city);
    const day = builder.build({ ...settings, timeOfDay: 15 }, identity, car);
    expect(day.list.directional.map((l) => l.name)).toEqual(['sun']);
    expect(day.list.point).toHaveLength(0);
    expect(day.list.spot).toHaveLength(0);
    expect(day.list.area).toHaveLength(city.areaLights.length);
    expect(day.pointCount).toBe(6 * city.areaLights.length);
    const night = builder.build({ ...settings, timeOfDay: 21 }, identity, car);
    expect(night.list.directional.map((l) => l.name)).toEqual(['moon']);
    expect(night.list.point).toHaveLength(city.lamps.length);
    expect(night.pointCount).toBe(city.lamps.length + 6 * city.areaLights.length);
    expect(night.list.spot.map((s) => s.name)).toEqual(['headlight.left', 'headlight.right']);
    // The headlights ride with the car: its frame moved them 5 m along x and 7 m along z.
    expect(night.list.spot[0].position).toEqual([
      headlights[0].position[0] + 5,
      headlights[0].position[1],
      headlights[0].position[2] + 7,
    ]);
  });

  it('areaLights=ltc: the same area lights as rectangles (corners in view space, L = I / A), no samples', () => {
    const view = mat4.lookAt(mat4.create(), [0, 20, 30], [0, 0, 0], [0, 1, 0]);
    const builder = new FrameLightBuilder(city);
    const points = builder.build({ ...settings, timeOfDay: 21, areaLights: 'points' }, view, car);
    // The builder reuses its arrays from frame to frame: read each frame before the next.
    expect(points.areas.count).toBe(0);
    // The first area light's first sample, after the lamps: its colour · intensity.
    const first = city.lamps.length * floatsPerPointLight;
    const sample = Array.from(points.points.subarray(first + 4, first + 7));
    const ltc = builder.build({ ...settings, timeOfDay: 21, areaLights: 'ltc' }, view, car);
    expect(ltc.list.area).toHaveLength(city.areaLights.length);
    expect(ltc.areas.count).toBe(city.areaLights.length);
    expect(ltc.pointCount).toBe(city.lamps.length);
    const light = ltc.list.area[0];
    const corner = areaLightCorners(light)[2];
    const inView = [0, 1, 2].map(
      (r) => view[r] * corner[0] + view[4 + r] * corner[1] + view[8 + r] * corner[2] + view[12 + r],
    );
    for (let k = 0; k < 3; k++) expect(ltc.areas.corners[6 + k]).toBeCloseTo(inView[k], 4);
    // The rectangle's intensity along its normal, L · A, is its six samples' together.
    const A = 4 * light.size[0] * light.size[1];
    for (let k = 0; k < 3; k++) expect(areaLightRadiance(light)[k] * A).toBeCloseTo(6 * sample[k], 4);
    expect(Array.from(ltc.areas.radiance.subarray(0, 3))).toEqual(areaLightRadiance(light).map(Math.fround));
  });

  it('switches: streetLamps=0, areaLights=off, headlights=off and on by day', () => {
    const builder = new FrameLightBuilder(city);
    const off = builder.build(
      { ...settings, timeOfDay: 21, streetLamps: false, areaLights: 'off', headlights: 'off' },
      identity,
      car,
    );
    expect([off.pointCount, off.list.spot.length]).toEqual([0, 0]);
    expect(builder.build({ ...settings, timeOfDay: 12, headlights: 'on' }, identity, car).spots.count).toBe(
      2,
    );
  });

  it("uploads each lamp in view space, one-sided towards the view's down, with the book's factor", () => {
    const view = mat4.lookAt(mat4.create(), [0, 20, 30], [0, 0, 0], [0, 1, 0]);
    const lights = new FrameLightBuilder(city).build({ ...settings, timeOfDay: 21 }, view, car);
    const lamp = lights.list.point[0];
    const expected = [...lamp.position, 1] as [number, number, number, number];
    const viewSpace = [0, 1, 2].map((r) => expected.reduce((sum, v, c) => sum + view[c * 4 + r] * v, 0));
    const texels = lights.points.subarray(0, floatsPerPointLight);
    for (let k = 0; k < 3; k++) expect(texels[k]).toBeCloseTo(viewSpace[k], 4);
    expect(texels[3]).toBe(lamp.range);
    expect(texels[7]).toBe(1);
    const down = [0, 1, 2].map((r) => -view[4 + r]);
    for (let k = 0; k < 3; k++) expect(texels[8 + k]).toBeCloseTo(down[k], 6);
    expect(texels[11]).toBeCloseTo(0.03, 6);
  });

  it("samples an area light as the book's 3 × 2 grid in its frame's x–z plane, shining down its −y", () => {
    const frame = [...mat4.fromTranslation(mat4.create(), [10, 4, -2])];
    const samples = areaLightSamples({
      kind: 'area',
      name: 'a',
      frame,
      size: [1, 2],
      color: [1, 1, 1],
      intensity: 1,
    });
    expect(samples.map((s) => s.position)).toEqual([
      [9, 4, -4],
      [11, 4, -4],
      [9, 4, -2],
      [11, 4, -2],
      [9, 4, 0],
      [11, 4, 0],
    ]);
    for (const s of samples) expect(s.normal).toEqual([0, -1, 0]);
  });
});
