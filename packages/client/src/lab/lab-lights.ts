import type { Vec3 } from '@nvmc/core';
import type { AreaLight, PointLight } from '@nvmc/scene';
import {
  areaLightRadiance,
  areaLightSamples,
  emptyAreaLights,
  type FrameLights,
  floatsPerPointLight,
  maxSpotLights,
  putAreaLights,
} from '../render/lighting/frame-lights';
import type { Settings } from '../settings/settings';

/** The lab's dim room light (irradiance from above and from the floor), so unlit sides are not black. */
const roomAmbient: Vec3 = [0.06, 0.06, 0.07];
const floorAmbient: Vec3 = [0.02, 0.02, 0.02];
/** The lab's background, linear. */
export const labBackground: Vec3 = [0.012, 0.013, 0.016];

const toView = (m: ArrayLike<number>, [x, y, z]: Vec3, w: number): Vec3 => [
  m[0] * x + m[4] * y + m[8] * z + m[12] * w,
  m[1] * x + m[5] * y + m[9] * z + m[13] * w,
  m[2] * x + m[6] * y + m[10] * z + m[14] * w,
];

/** The lab's rectangle light reaches this far: the inverse square alone, no range's fade (the tests). */
const labAreaReach = 1000;

/**
 * The lab's lights for one frame: its one white point light (where the mouse put it), lighting every
 * direction, or its rectangle light (`labArea`: sampled by six point lights with `areaLights=points`, a
 * true rectangle with `ltc`, none with `off`), with the room's ambient unless `dark` (the patch mode: the
 * light alone, for the analytic tests). Same layout as the race's (`FrameLightBuilder`), so the lit pass
 * draws both alike.
 */
export function labFrameLights(
  light: PointLight,
  view: ArrayLike<number>,
  settings: Settings,
  dark: boolean,
  area: AreaLight | null = null,
): FrameLights {
  const areas = emptyAreaLights();
  const sampled = area && settings.areaLights === 'points' ? areaLightSamples(area) : [];
  if (area && settings.areaLights === 'ltc') putAreaLights(areas, [area], view, false, labAreaReach);
  const pointCount = area ? sampled.length : 1;
  const points = new Float32Array(floatsPerPointLight * Math.max(1, pointCount));
  const spheres = new Float32Array(4 * Math.max(1, pointCount));
  if (area) {
    // Six samples sharing the rectangle's intensity L · A, each one-sided (the book's client 6.2).
    const radiance = areaLightRadiance(area);
    const share = (4 * area.size[0] * area.size[1]) / 6;
    sampled.forEach((sample, i) => {
      const [vx, vy, vz] = toView(view, sample.position, 1);
      const normal = toView(view, sample.normal, 0);
      points.set(
        [vx, vy, vz, labAreaReach, ...radiance.map((c) => c * share), 1, ...normal, 0.03],
        i * floatsPerPointLight,
      );
      spheres.set([vx, vy, vz, labAreaReach], i * 4);
    });
  } else {
    const [vx, vy, vz] = toView(view, light.position, 1);
    const k = light.intensity;
    points.set([vx, vy, vz, light.range, light.color[0] * k, light.color[1] * k, light.color[2] * k, 0]);
    // The book's distance factor of a lamp, used with `attenuation=book`.
    points.set([0, 0, 0, 0.03], 8);
    spheres.set([vx, vy, vz, light.range]);
  }
  const up = toView(view, [0, 1, 0], 0);
  return {
    list: {
      directional: [],
      point: area ? [] : [{ ...light }],
      spot: [],
      area: area && settings.areaLights !== 'off' ? [{ ...area }] : [],
    },
    directional: [],
    ambient: dark ? [0, 0, 0] : roomAmbient,
    ambientGround: dark ? [0, 0, 0] : floorAmbient,
    up,
    sky: labBackground,
    exposure: 1,
    night: 0,
    points,
    pointCount,
    spheres,
    spots: {
      position: new Float32Array(4 * maxSpotLights),
      axis: new Float32Array(4 * maxSpotLights),
      color: new Float32Array(4 * maxSpotLights),
      count: 0,
    },
    areas,
    bookAttenuation: settings.attenuation === 'book' || settings.displaySpace,
  };
}
