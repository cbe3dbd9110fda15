import type { Race, Vec3 } from '@nvmc/core';
import type { CarModel } from '@nvmc/scene';
import type { CameraPose, PlacedCar, Sky, SunLight } from '@nvmc/trace';
import type { SkyAtHour } from '../render/lighting/time-of-day';

/**
 * What a photo is made of: everything a worker needs to build the frozen frame's scene by itself and
 * path-trace its rows (photo-worker.ts). Plain data, so it crosses `postMessage` by structured clone.
 */
export interface PhotoJob {
  race: Race;
  carModel: CarModel;
  cars: PlacedCar[];
  sun: SunLight | null;
  sky: Sky;
  pose: CameraPose;
  width: number;
  height: number;
}

/** The sun's angular radius in the photo: the real 0.27° widened a little, as `nvmc render` does. */
const sunAngularRadius = (0.5 * Math.PI) / 180;

/**
 * The camera of the frame on screen as the tracer's pinhole pose, from its view and projection
 * matrices (column-major, as WebGL takes them): the eye and axes are the inverse view's columns, the
 * vertical field of view is 2·atan(1 / P₁₁). The tracer has no orthographic camera, so the top view's
 * orthographic projection is refused with the reason.
 */
export function photoPose(view: ArrayLike<number>, projection: ArrayLike<number>): CameraPose {
  if (Math.abs(projection[11] + 1) > 1e-6 || Math.abs(projection[15]) > 1e-6)
    throw new Error(
      'photo mode: the camera on screen is orthographic; the path tracer needs a perspective one',
    );
  // The view is a rigid transform [R | t]: its inverse has Rᵀ as axes and −Rᵀt as the eye.
  const r = (row: number, col: number) => view[col * 4 + row];
  const t: Vec3 = [view[12], view[13], view[14]];
  const axis = (row: number): [number, number, number] => [r(row, 0), r(row, 1), r(row, 2)];
  const right = axis(0);
  const up = axis(1);
  const back = axis(2);
  const eye: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < 3; i++) eye[i] = -(right[i] * t[0] + up[i] * t[1] + back[i] * t[2]);
  const target: [number, number, number] = [eye[0] - back[0], eye[1] - back[1], eye[2] - back[2]];
  const fovY = 2 * Math.atan(1 / projection[5]);
  if (!(fovY > 0 && fovY < Math.PI))
    throw new Error(`photo mode: the camera's field of view ${fovY} is not usable`);
  return { name: 'photo', eye, target, up, fovY };
}

/**
 * The sun and sky of the hour the game shows (chapter 6's `timeOfDay`), in the tracer's terms: the sun
 * (or, at night, the moon) as a disc of the same irradiance the raster frame lights with — both are
 * in the renderer's units, where a white Lambertian surface facing the sun reflects E/π — and the sky
 * as a gradient from its radiance overhead to a lighter horizon.
 */
export function photoLighting(sky: SkyAtHour, groundColor: Vec3): { sun: SunLight | null; sky: Sky } {
  const up = (d: Vec3) => d[1] > 0;
  const bright = (e: Vec3) => e[0] + e[1] + e[2] > 0;
  const light =
    up(sky.sunDirection) && bright(sky.sunIrradiance)
      ? { direction: sky.sunDirection, irradiance: sky.sunIrradiance }
      : up(sky.moonDirection) && bright(sky.moonIrradiance)
        ? { direction: sky.moonDirection, irradiance: sky.moonIrradiance }
        : null;
  const zenith = sky.skyRadiance;
  const horizon = zenith.map((c) => Math.min(1, c * 1.35 + 0.02 * (1 - sky.night))) as Vec3;
  // Below the horizon: the ground lit by the sky's ambient light, as a Lambertian surface reflects it.
  const ground = groundColor.map((c, i) => (c * sky.ambientIrradiance[i]) / Math.PI) as Vec3;
  return {
    sun: light
      ? {
          direction: [...light.direction] as [number, number, number],
          irradiance: [...light.irradiance] as [number, number, number],
          angularRadius: sunAngularRadius,
        }
      : null,
    sky: {
      kind: 'gradient',
      zenith: [...zenith] as [number, number, number],
      horizon: [...horizon] as [number, number, number],
      ground: [...ground] as [number, number, number],
    },
  };
}

/** The rows worker `index` of `count` renders: every count-th row, so each worker's share is spread over the picture. */
export function workerRows(height: number, index: number, count: number): number[] {
  const rows: number[] = [];
  for (let y = index; y < height; y += count) rows.push(y);
  return rows;
}
