/**
 * `npx tsx bench/light-sweep-cpu.bench.ts`: the JavaScript cost per frame of chapter 6's point lights on
 * the CPU, in Node (no browser): `FrameLightBuilder.build` for the light sweep's N lights at night over
 * the city, then the per-tile binning (`binLights`, 1280×720, 16-pixel tiles) or none (the brute-force
 * loop in the shader needs no binning). One JSON line per case: the median of 200 frames after 50 of
 * warm-up, the camera turning a little every frame so nothing is cached between frames.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace } from '@nvmc/core';
import { aabb, carHeadlights, carParts } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { FrameLightBuilder } from '../packages/client/src/render/lighting/frame-lights';
import { binLights } from '../packages/client/src/render/lighting/light-tiles';
import { presetSettings } from '../packages/client/src/settings/presets';

const race = parseRace(readFileSync(join('races', 'city.json'), 'utf8'), { fileName: 'city' }).race;
const headlights = carHeadlights(aabb(carParts().body.positions));
const cars = { bodies: [mat4.create() as Float32Array], headlights };
const projection = mat4.perspective(mat4.create(), Math.PI / 3, 16 / 9, 0.1, 2000);
const [width, height] = [1280, 720];

for (const count of [16, 64, 256]) {
  for (const culling of ['tiles', 'none'] as const) {
    const settings = {
      ...presetSettings('6'),
      timeOfDay: 21,
      lightSweep: count,
      areaLights: 'off' as const,
      lightCulling: culling,
    };
    const builder = new FrameLightBuilder(race);
    let tiles: Float32Array | null = null;
    const times: number[] = [];
    for (let frame = 0; frame < 250; frame++) {
      const a = frame * 0.01;
      const view = mat4.lookAt(
        mat4.create(),
        [150 * Math.cos(a), 60, 150 * Math.sin(a)],
        [0, 0, 0],
        [0, 1, 0],
      );
      const start = performance.now();
      const lights = builder.build(settings, view, cars);
      if (culling === 'tiles')
        tiles = binLights(lights.spheres, lights.pointCount, projection, width, height, 16, tiles).data;
      if (frame >= 50) times.push(performance.now() - start);
    }
    times.sort((x, y) => x - y);
    console.log(
      JSON.stringify({
        bench: 'light-sweep-cpu',
        lights: count,
        culling,
        msP50: Math.round(times[100] * 1000) / 1000,
        msP95: Math.round(times[190] * 1000) / 1000,
      }),
    );
  }
}
