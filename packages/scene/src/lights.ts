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

/** A headlight: a point lighting a cone (chapter 6, "Light sources": spotlights). */
export interface SpotLight {
  kind: 'spot';
  name: string;
  position: Vec3;
  /** Unit vector along the cone's axis. */
  direction: Vec3;
  /** Half-angle of the cone, radians, and where the light starts to fade (inner half-angle). */
  cutoff: number;
  innerCutoff: number;
  color: Vec3;
  intensity: number;
  range: number;
}

/** A rectangle giving off light on one side (the race's area lights; chapter 11, radiosity). */
export interface AreaLight {
  kind: 'area';
  name: string;
  /** 4×4 column-major matrix placing the rectangle: its x and y span it, −z is where it shines. */
  frame: readonly number[];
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
 * A car's two headlights in its model space (forward +z, left +x, as `carParts` builds it), from the
 * front of its body's box: the renderer carries them with the car's frame.
 */
export function carHeadlights(bodyBox: { min: Vec3; max: Vec3 }): SpotLight[] {
  const { min, max } = bodyBox;
  const halfWidth = (max[0] - min[0]) / 2;
  const y = min[1] + 0.45 * (max[1] - min[1]);
  const down = Math.sin((3 * Math.PI) / 180);
  const direction: Vec3 = [0, -down, Math.cos((3 * Math.PI) / 180)];
  const centre = (min[0] + max[0]) / 2;
  return [1, -1].map((side) => ({
    kind: 'spot',
    name: side > 0 ? 'headlight.left' : 'headlight.right',
    position: [centre + side * 0.7 * halfWidth, y, max[2]],
    direction,
    cutoff: (25 * Math.PI) / 180,
    innerCutoff: (15 * Math.PI) / 180,
    color: [1, 0.97, 0.9],
    intensity: 2,
    range: 60,
  }));
}
