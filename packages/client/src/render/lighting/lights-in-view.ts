import type { Vec3 } from '@nvmc/core';
import { mat4 } from 'gl-matrix';
import { type FrameLights, floatsPerPointLight } from './frame-lights';

/** The camera's inverse and the view change, reused from call to call. */
const inverse = mat4.create();
const change = mat4.create();
/** The winding of a rectangle's corners as they are moved, and turned round under a mirroring view. */
const order = [0, 1, 2, 3];
const mirroredOrder = [0, 3, 2, 1];

/**
 * The frame's lights, built in the camera's view space (`from`), moved into another view's (`to`): the
 * rear mirror's, a cube-map face's (book 7.6 and 7.7.4.1 draw the scene again from another frame; the
 * book's clients multiply every light by that view's matrix). Positions (lamps, spots, the rectangle lights' corners) go by to · from⁻¹, directions by
 * its rotation (a mirroring view's too: its rotation is orthogonal, so every dot product stays). The
 * world-space lists and the scalars are shared; the arrays are the result's own: `out`'s, the last
 * result of the same caller, refilled in place (a view drawn every frame allocates nothing), or new.
 */
export function lightsInView(
  lights: FrameLights,
  from: mat4,
  to: mat4,
  out: FrameLights | null = null,
): FrameLights {
  if (!mat4.invert(inverse, from))
    throw new Error('render: lights in view: the camera view is not invertible');
  const m = mat4.multiply(change, to, inverse);
  const pointFloats = Math.max(1, lights.pointCount) * floatsPerPointLight;
  const sphereFloats = Math.max(1, lights.pointCount) * 4;
  const result = out ?? emptyCopy(lights);
  const points = fitted(result.points, pointFloats);
  const spheres = fitted(result.spheres, sphereFloats);
  points.set(lights.points.subarray(0, pointFloats));
  spheres.set(lights.spheres.subarray(0, sphereFloats));
  for (let i = 0; i < lights.pointCount; i++) {
    const o = i * floatsPerPointLight;
    movePoint(m, points, o, points, o);
    moveDirection(m, points, o + 8, points, o + 8);
    spheres[i * 4] = points[o];
    spheres[i * 4 + 1] = points[o + 1];
    spheres[i * 4 + 2] = points[o + 2];
  }
  const spots = result.spots;
  const position = fitted(spots.position, lights.spots.position.length);
  const axis = fitted(spots.axis, lights.spots.axis.length);
  position.set(lights.spots.position);
  axis.set(lights.spots.axis);
  for (let i = 0; i < lights.spots.count; i++) {
    movePoint(m, position, i * 4, position, i * 4);
    moveDirection(m, axis, i * 4, axis, i * 4);
  }
  // The rectangle lights' corners and emitting sides; a mirroring view (determinant < 0) turns the
  // corners' winding round, which the polygon integral reads as the other side: swap two corners back.
  const winding = mat4.determinant(m) < 0 ? mirroredOrder : order;
  const areas = result.areas;
  const corners = fitted(areas.corners, lights.areas.corners.length);
  const side = fitted(areas.side, lights.areas.side.length);
  corners.set(lights.areas.corners);
  side.set(lights.areas.side);
  for (let i = 0; i < lights.areas.count; i++) {
    for (let k = 0; k < 4; k++)
      movePoint(m, lights.areas.corners, 12 * i + 3 * winding[k], corners, 12 * i + 3 * k);
    moveDirection(m, side, 4 * i, side, 4 * i);
  }
  const directional = result.directional;
  directional.length = lights.directional.length;
  for (let i = 0; i < lights.directional.length; i++) {
    const d = lights.directional[i];
    const moved = directional[i] ?? { direction: [0, 0, 0] as Vec3, irradiance: d.irradiance };
    moveDirection(m, d.direction, 0, moved.direction, 0);
    moved.irradiance = d.irradiance;
    directional[i] = moved;
  }
  moveDirection(m, lights.up, 0, result.up, 0);
  // Everything else is the frame's: shared, as it is.
  result.list = lights.list;
  result.ambient = lights.ambient;
  result.ambientGround = lights.ambientGround;
  result.sky = lights.sky;
  result.exposure = lights.exposure;
  result.night = lights.night;
  result.pointCount = lights.pointCount;
  result.bookAttenuation = lights.bookAttenuation;
  result.points = points;
  result.spheres = spheres;
  spots.position = position;
  spots.axis = axis;
  spots.color = lights.spots.color;
  spots.count = lights.spots.count;
  areas.corners = corners;
  areas.side = side;
  areas.radiance = lights.areas.radiance;
  areas.count = lights.areas.count;
  return result;
}

/** A result to fill: the frame's lights with arrays of its own. */
function emptyCopy(lights: FrameLights): FrameLights {
  return {
    ...lights,
    directional: [],
    up: [0, 0, 0],
    points: new Float32Array(0),
    spheres: new Float32Array(0),
    spots: { ...lights.spots, position: new Float32Array(0), axis: new Float32Array(0) },
    areas: { ...lights.areas, corners: new Float32Array(0), side: new Float32Array(0) },
  };
}

/** `array` if it holds exactly `length` floats, else a new one that does. */
function fitted(array: Float32Array, length: number): Float32Array {
  return array.length === length ? array : new Float32Array(length);
}

/** The point at `from[i…i+2]` moved by `m`, written to `to[j…j+2]` (the two may be the same place). */
function movePoint(m: mat4, from: ArrayLike<number>, i: number, to: Vec3 | Float32Array, j: number): void {
  const x = from[i];
  const y = from[i + 1];
  const z = from[i + 2];
  to[j] = m[0] * x + m[4] * y + m[8] * z + m[12];
  to[j + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
  to[j + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
}

/** The direction at `from[i…i+2]` turned by `m`'s rotation, written to `to[j…j+2]`. */
function moveDirection(
  m: mat4,
  from: ArrayLike<number>,
  i: number,
  to: Vec3 | Float32Array,
  j: number,
): void {
  const x = from[i];
  const y = from[i + 1];
  const z = from[i + 2];
  to[j] = m[0] * x + m[4] * y + m[8] * z;
  to[j + 1] = m[1] * x + m[5] * y + m[9] * z;
  to[j + 2] = m[2] * x + m[6] * y + m[10] * z;
}
