import type { Vec3 } from '@nvmc/core';
import type { PointLight } from '@nvmc/scene';
import { type FrameLights, floatsPerPointLight, maxSpotLights } from '../render/lighting/frame-lights';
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

/**
 * The lab's lights for one frame: its one white point light (where the mouse put it), lighting every
 * direction, with the room's ambient unless `dark` (the patch mode: the light alone, for the analytic
 * tests). Same layout as the race's (`FrameLightBuilder`), so the lit pass draws both alike.
 */
export function labFrameLights(
  light: PointLight,
  view: ArrayLike<number>,
  settings: Settings,
  dark: boolean,
): FrameLights {
  const [vx, vy, vz] = toView(view, light.position, 1);
  const points = new Float32Array(floatsPerPointLight);
  const k = light.intensity;
  points.set([vx, vy, vz, light.range, light.color[0] * k, light.color[1] * k, light.color[2] * k, 0]);
  // The book's distance factor of a lamp, used with `attenuation=book`.
  points.set([0, 0, 0, 0.03], 8);
  const up = toView(view, [0, 1, 0], 0);
  return {
    list: { directional: [], point: [{ ...light }], spot: [], area: [] },
    directional: [],
    ambient: dark ? [0, 0, 0] : roomAmbient,
    ambientGround: dark ? [0, 0, 0] : floorAmbient,
    up,
    sky: labBackground,
    exposure: 1,
    night: 0,
    points,
    pointCount: 1,
    spheres: Float32Array.of(vx, vy, vz, light.range),
    spots: {
      position: new Float32Array(4 * maxSpotLights),
      axis: new Float32Array(4 * maxSpotLights),
      color: new Float32Array(4 * maxSpotLights),
      count: 0,
    },
    bookAttenuation: settings.attenuation === 'book' || settings.displaySpace,
  };
}
