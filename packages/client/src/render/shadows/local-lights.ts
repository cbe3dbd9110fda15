import type { Vec3 } from '@nvmc/core';
import type { PointLight, SpotLight } from '@nvmc/scene';
import { mat4, vec3 } from 'gl-matrix';
import type { CameraMatrices } from '../frame';
import { cubeFaceAxes } from '../reflections/cube-faces';

/**
 * The light cameras of the headlights' and the street lamps' shadow maps (8.2 Shadow Mapping: the map
 * is the scene's depth seen from the light; 8.2.1.3 Spotlights: a perspective camera along the spot's
 * axis; 8.2.1.2 Point Light: the six faces of a cube round it, one map per face).
 */

/** Headlight shadow maps per frame at most (the first spotlights listed: the player's car first). */
export const maxSpotShadows = 8;
/** Street lamps with cube shadow maps per frame at most (the `lampShadows` setting's range). */
export const maxLampShadows = 8;
/** Texels per side of a headlight's map and of a lamp's cube face. */
export const spotShadowTexels = 512;
export const lampFaceTexels = 256;

/**
 * The headlights stand 0.2 m behind the front of the body's box (scene/lights.ts, `carHeadlights`): the
 * light camera's near plane lies beyond the bumper, so the car's own nose casts no shadow over its beam.
 */
export const spotShadowNear = 0.4;
/** The lamp's point light hangs just under its head: nothing nearer than this can hide it. */
export const lampShadowNear = 0.1;

/** Below this share of the axis' intensity, a spotlight's light is too faint for its shadow to show. */
const faintShare = 0.01;

/**
 * Half the angle of the cone a spotlight's shadow map covers: its cut-off, or narrower where its fall-off
 * `(cos α)^f` (6.7.5, eq. 6.41) has dimmed it below 1 % of the axis' intensity already (the headlights'
 * cut-off is 78°, but at cos⁸ they are under 1 % past 56°: a frustum as wide as the cut-off would spread
 * the map's texels over light nobody sees). Never under 5°.
 */
export function spotShadowAngle(spot: Pick<SpotLight, 'cutoff' | 'exponent'>): number {
  const faint = spot.exponent > 0 ? Math.acos(faintShare ** (1 / spot.exponent)) : spot.cutoff;
  return Math.max(Math.min(spot.cutoff, faint), (5 * Math.PI) / 180);
}

/** An up vector not parallel to `axis`. */
function upFor(axis: Vec3): vec3 {
  return Math.abs(axis[1]) > 0.9 ? vec3.fromValues(1, 0, 0) : vec3.fromValues(0, 1, 0);
}

/**
 * The light camera of a spotlight's shadow map: at the light, looking along its axis, square, its field
 * of view twice `spotShadowAngle` (the cone is the circle inscribed in the frustum's square), from
 * `spotShadowNear` to the light's range.
 */
export function spotShadowCamera(
  spot: Pick<SpotLight, 'position' | 'direction' | 'cutoff' | 'exponent' | 'range'>,
): CameraMatrices {
  const eye = vec3.fromValues(spot.position[0], spot.position[1], spot.position[2]);
  const axis: Vec3 = [spot.direction[0], spot.direction[1], spot.direction[2]];
  const view = mat4.lookAt(mat4.create(), eye, vec3.add(vec3.create(), eye, axis), upFor(axis));
  const projection = mat4.perspective(
    mat4.create(),
    2 * spotShadowAngle(spot),
    1,
    spotShadowNear,
    Math.max(spot.range, spotShadowNear * 2),
  );
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}

/**
 * The faces of a lamp's cube map that are drawn: every face but +y (index 2). The race's lamps light only
 * the half space below their head (one-sided, lighting.glsl): what lies above the light is never lit by it.
 */
export const lampFaces: readonly number[] = [0, 1, 3, 4, 5];

/** The camera of face `face` (GL's order, `cubeFaceAxes`) of a lamp's cube shadow map, out to its range. */
export function lampFaceCamera(lamp: Pick<PointLight, 'position' | 'range'>, face: number): CameraMatrices {
  const axis = cubeFaceAxes[face];
  if (!axis) throw new Error(`render: lamp shadow face ${face} is not one of 0…5`);
  const eye = vec3.fromValues(lamp.position[0], lamp.position[1], lamp.position[2]);
  const view = mat4.lookAt(mat4.create(), eye, vec3.add(vec3.create(), eye, axis.forward), axis.up);
  const projection = mat4.perspective(mat4.create(), Math.PI / 2, 1, lampShadowNear, lamp.range);
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}

/**
 * The indices of the `count` lamps nearest `eye` (world), nearest first: those whose shadows this frame
 * draws (issue 14: the closest N each frame). Ties keep the lamps' order, so the choice does not flicker.
 */
export function closestLamps(
  lamps: readonly Pick<PointLight, 'position'>[],
  eye: readonly number[],
  count: number,
): number[] {
  if (!Number.isInteger(count) || count < 0)
    throw new Error(`render: lampShadows must be a whole number ≥ 0, got ${count}`);
  const distance = lamps.map((lamp, i) => ({
    i,
    d: (lamp.position[0] - eye[0]) ** 2 + (lamp.position[1] - eye[1]) ** 2 + (lamp.position[2] - eye[2]) ** 2,
  }));
  distance.sort((a, b) => a.d - b.d || a.i - b.i);
  return distance.slice(0, Math.min(count, maxLampShadows)).map((entry) => entry.i);
}

/** The eye's position in the world, from a view matrix (the inverse's translation). */
export function eyeOf(view: ArrayLike<number>): Vec3 {
  const inverse = mat4.invert(mat4.create(), view as mat4);
  if (!inverse) throw new Error("render: the camera's view matrix cannot be inverted");
  return [inverse[12], inverse[13], inverse[14]];
}

/** The view of spotlight i's shadow map, as `state().render.views` names it. */
export function spotShadowViewName(i: number): string {
  return `headlight${i}`;
}

/** The view of face `face` of the i-th chosen lamp's cube shadow map. */
export function lampShadowViewName(i: number, face: number): string {
  return `lamp${i}${cubeFaceAxes[face].name}`;
}
