import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace, type Race } from '@nvmc/core';
import { type Material, raceMaterials } from '@nvmc/scene';
import { racesDir } from '@nvmc/server';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { litBaseColor } from '../../packages/client/src/render/lighting/colour-space';
import { skyAtHour } from '../../packages/client/src/render/lighting/time-of-day';
import type { ClientState } from '../../packages/client/src/test-hook';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { pixelOf, pointOnPlaneAt, readScenePixel } from './helpers/screen-space';

// Chapter 6's lighting checked against the book's equations: the lit scene's linear radiance is read
// back from the half-float scene target (before tone mapping) and compared with what the formulas
// predict for the same lights, within 1 %.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 640, height: 480 };
const raceOf = (name: string): Race =>
  parseRace(readFileSync(join(racesDir, `${name}.json`), 'utf8'), { fileName: name }).race;

type V3 = [number, number, number];
const sub = (a: readonly number[], b: readonly number[]): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a: readonly number[]) => Math.hypot(a[0], a[1], a[2]);

async function open(query: Record<string, string | number>): Promise<{ page: Page; state: ClientState }> {
  const { page } = await browser.open({ ...size, query: { t: 5, paused: 1, ...query } });
  return { page, state: await clientState(page) };
}

/** Lambert's ρ/π of a material's base colour, linear, per channel. */
const lambert = (m: Material) => litBaseColor(m, false).map((c) => c / Math.PI);

/**
 * The radiance lambert.glsl's ambient and directional terms give a flat upward surface (N = +y) under
 * the sky of `hours` (the specular colour of a dielectric of specular 0.5 is 0.04).
 */
function skyTerms(race: Race, hours: number, m: Material): V3 {
  const sky = skyAtHour(
    hours,
    race.environment.weather.sunLightDirection,
    race.environment.weather.cloudDensity,
  );
  const rho = lambert(m);
  const out: V3 = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    out[c] = (sky.ambientIrradiance[c] * (rho[c] * Math.PI + 0.5 * 0.04 * m.specular * 2)) / Math.PI;
    out[c] += sky.sunIrradiance[c] * rho[c] * Math.max(0, sky.sunDirection[1]);
    out[c] += sky.moonIrradiance[c] * rho[c] * Math.max(0, sky.moonDirection[1]);
  }
  return out;
}

function expectWithin1Percent(actual: readonly number[], expected: readonly number[], what: string) {
  for (let c = 0; c < 3; c++)
    expect(
      Math.abs(actual[c] - expected[c]),
      `${what}, channel ${c}: ${actual[c]} vs ${expected[c]}`,
    ).toBeLessThanOrEqual(0.01 * Math.abs(expected[c]) + 1e-4);
}

describe('chapter 6 lighting, checked against the equations', () => {
  const race = raceOf('city');
  const materials = raceMaterials(race);
  // A pixel of open ground (concrete) in the city's top view, away from the track, trees, lamps, buildings.
  const openGround = { x: 224, y: 20 };

  it('Lambert by day: the ground reflects ρ/π · (E_sun cos θ + sky) (eqs. 6.19, 6.34)', async () => {
    const { page, state } = await open({
      chapter: 6,
      camera: 'top',
      brdf: 'lambert',
      timeOfDay: 10,
      streetLamps: 0,
      areaLights: 'off',
      headlights: 'off',
      bots: 0,
    });
    expect(state.render.lights.directional.map((l) => l.name)).toEqual(['sun']);
    const { x, y } = openGround;
    expect(pointOnPlaneAt(state, x, y, 1, 0)[1]).toBe(0);
    const value = await readScenePixel(page, x, y);
    expectWithin1Percent(value, skyTerms(race, 10, materials.ground), 'ground at 10 h');
  });

  it('a headlight is zero outside its cut-off and follows (cos α)^8 / r² inside (eq. 6.41)', async () => {
    const { page, state } = await open({
      chapter: 6,
      camera: 'top',
      brdf: 'lambert',
      timeOfDay: 21,
      streetLamps: 0,
      areaLights: 'off',
      headlights: 'on',
      bots: 0,
    });
    const spots = state.render.lights.spot;
    expect(spots).toHaveLength(2);
    const car = state.car;
    const forward = car.forward;
    const side = [forward[2], 0, -forward[0]];
    const night = skyTerms(race, 21, materials.track);
    const rho = lambert(materials.track);
    const predicted = (point: readonly number[]): V3 => {
      const out: V3 = [...night];
      for (const spot of spots) {
        const toLight = sub(spot.position, point);
        const d = len(toLight);
        const L = toLight.map((v) => v / d);
        const cosAlpha = -dot(spot.direction, L);
        if (cosAlpha <= Math.cos(spot.cutoff) || d >= spot.range) continue;
        const fade = Math.max(0, 1 - (d / spot.range) ** 4) ** 2;
        const e = (spot.intensity * cosAlpha ** spot.exponent * fade) / (d * d);
        for (let c = 0; c < 3; c++) out[c] += spot.color[c] * e * rho[c] * L[1];
      }
      return out;
    };
    const ahead = (metres: number, across = 0) => [
      car.position[0] + forward[0] * metres + side[0] * across,
      0.02,
      car.position[2] + forward[2] * metres + side[2] * across,
    ];
    // On the road ahead, in the cones; behind the car, outside every cone: the sky's terms alone.
    for (const [what, point] of [
      ['6 m ahead', ahead(6)],
      ['10 m ahead, 1.5 m aside', ahead(10, 1.5)],
      ['behind the car', ahead(-4)],
    ] as const) {
      // The prediction is made for the centre of the pixel the point falls in.
      const { x, y } = pixelOf(state, point);
      expectWithin1Percent(
        await readScenePixel(page, x, y),
        predicted(pointOnPlaneAt(state, x, y, 1, 0.02)),
        what,
      );
    }
    const behind = pixelOf(state, ahead(-4));
    expectWithin1Percent(
      await readScenePixel(page, behind.x, behind.y),
      night,
      'behind the car, no headlight',
    );
    const lit = pixelOf(state, ahead(6));
    expect((await readScenePixel(page, lit.x, lit.y))[0]).toBeGreaterThan(night[0] * 3);
  });

  for (const raceName of ['city', 'countryside']) {
    it(`${raceName}: every lamp lights the ground under it at night, brighter than between lamps`, async () => {
      const { page, state } = await open({
        chapter: 6,
        race: raceName,
        camera: 'top',
        timeOfDay: 21,
        treesAndLamps: 0,
        headlights: 'off',
        areaLights: 'off',
        bots: 0,
      });
      const lamps = state.render.lights.point;
      expect(lamps).toHaveLength(raceOf(raceName).lamps.length);
      for (const [i, lamp] of lamps.entries()) {
        const under = [lamp.position[0], 0, lamp.position[2]];
        const nearest = lamps
          .filter((_, j) => j !== i)
          .reduce((a, b) =>
            len(sub(a.position, lamp.position)) < len(sub(b.position, lamp.position)) ? a : b,
          );
        const between = [(under[0] + nearest.position[0]) / 2, 0, (under[2] + nearest.position[2]) / 2];
        const p = pixelOf(state, under);
        const q = pixelOf(state, between);
        const [bright, dim] = [await readScenePixel(page, p.x, p.y), await readScenePixel(page, q.x, q.y)];
        const luminance = (v: readonly number[]) => 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
        expect(luminance(bright), `${lamp.name}: under it vs between it and the next`).toBeGreaterThan(
          1.5 * luminance(dim),
        );
      }
    });
  }
});
