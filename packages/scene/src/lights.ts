import type { Race, Vec3 } from '@nvmc/core';
import { lampProportions } from './race/lamps';

/** The sun: a direction towards it, a colour (chapter 6, "Light sources": directional lights). */
export interface DirectionalLight {
  kind: 'directional';
  name: string;
  /** Unit vector towards the light. */
  direction: Vec3;
  color: Vec3;
  intensity: number;
}

/** A street lamp: a point giving off light in every direction, fading with distance. */
export interface PointLight {
  kind: 'point';
  name: string;
  position: Vec3;
  color: Vec3;
  intensity: number;
  /** Distance past which it lights nothing. */
  range: number;
}

/**
 * A headlight: a point lighting a cone (book 6.7.5 Spotlights): intensity I_0 (cos α)^f along a
 * direction α from the axis (eq. 6.41), nothing past the cut-off angle β.
 */
export interface SpotLight {
  kind: 'spot';
  name: string;
  position: Vec3;
  /** Unit vector along the cone's axis. */
  direction: Vec3;
  /** The cut-off β: half-angle of the cone, radians. */
  cutoff: number;
  /** The fall-off exponent f. */
  exponent: number;
  color: Vec3;
  intensity: number;
  range: number;
}

/**
 * A rectangle giving off light on one side (the race's area lights, book chapter 6: area lights; chapter
 * 11, radiosity). As the book's client 6.2 draws it: the rectangle lies in its frame's x–z plane, from
 * −size to +size along x and z, and shines towards its frame's −y (down, in the tunnels).
 */
export interface AreaLight {
  kind: 'area';
  name: string;
  /** 4×4 column-major matrix placing the rectangle (axes then origin). */
  frame: readonly number[];
  /** Half-extents along the frame's x and z. */
  size: readonly [number, number];
  color: Vec3;
  intensity: number;
}

export type Light = DirectionalLight | PointLight | SpotLight | AreaLight;

/** The race's lights: the sun from the weather, one point light under each lamp's head, its area lights. */
export function raceLights(race: Race): Light[] {
  const sun: DirectionalLight = {
    kind: 'directional',
    name: 'sun',
    direction: [...race.environment.weather.sunLightDirection],
    color: [1, 0.97, 0.9],
    intensity: 1 - 0.7 * race.environment.weather.cloudDensity,
  };
  const lamps = race.lamps.map(
    (lamp, i): PointLight => ({
      kind: 'point',
      name: `lamp.${i}`,
      position: [
        lamp.position[0],
        lamp.position[1] + lamp.height * lampProportions.headBottom,
        lamp.position[2],
      ],
      color: [1, 0.9, 0.6],
      intensity: 1,
      range: lamp.height * 4,
    }),
  );
  const areas = race.areaLights.map(
    (light, i): AreaLight => ({
      kind: 'area',
      name: `area.${i}`,
      frame: [...light.frame],
      size: [light.size[0], light.size[1]],
      color: [...light.color],
      intensity: 1,
    }),
  );
  return [sun, ...lamps, ...areas];
}

/**
 * The headlights of the book's client 6.2, in the car frame of the book (front −z): positions (∓0.6,
 * 0.5, −1.9), axes normalize(−0.2, 0.2, −1) and normalize(0, 0.2, −1), cut-off cos β = 0.2, fall-off
 * exponent 8 (docs/chapters.md; ../shared/book/chapters-6-11.md 6.F).
 */
export const bookHeadlights = {
  positions: [
    [-0.6, 0.5, -1.9],
    [0.6, 0.5, -1.9],
  ] as const,
  directions: [
    [-0.2, 0.2, -1],
    [0, 0.2, -1],
  ] as const,
  cosCutoff: 0.2,
  exponent: 8,
};

/**
 * A car's two headlights in its model space (forward +z, left +x, as `carParts` builds it): the book's
 * positions, axes, cut-off and fall-off turned half a turn (the book's car faces −z), moved with the
 * front of the body's box (the book's lamps stand 0.2 m behind the front of its 4.2 m car) and kept
 * inside its width. The renderer carries them with the car's frame.
 */
export function carHeadlights(bodyBox: { min: Vec3; max: Vec3 }): SpotLight[] {
  const { min, max } = bodyBox;
  const halfWidth = (max[0] - min[0]) / 2;
  const centre = (min[0] + max[0]) / 2;
  return bookHeadlights.positions.map((bookPosition, i) => {
    const [dx, dy, dz] = bookHeadlights.directions[i];
    const length = Math.hypot(dx, dy, dz);
    const x = -bookPosition[0];
    return {
      kind: 'spot',
      name: x > 0 ? 'headlight.left' : 'headlight.right',
      position: [
        centre + Math.sign(x) * Math.min(Math.abs(x), 0.8 * halfWidth),
        bookPosition[1],
        max[2] - 0.2,
      ],
      direction: [-dx / length, dy / length, -dz / length],
      cutoff: Math.acos(bookHeadlights.cosCutoff),
      exponent: bookHeadlights.exponent,
      color: [1, 0.93, 0.8],
      intensity: 45,
      range: 60,
    };
  });
}
