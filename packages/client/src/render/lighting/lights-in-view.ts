import type { Vec3 } from '@nvmc/core';
import { mat4 } from 'gl-matrix';
import { type FrameLights, floatsPerPointLight } from './frame-lights';

/**
 * The frame's lights, built in the camera's view space (`from`), moved into another view's (`to`): the
 * rear mirror's, a cube-map face's (book 7.6 and 7.7.4.1 draw the scene again from another frame; the
 * book's clients multiply every light by that view's matrix). Positions (lamps, spots, the rectangle lights' corners) go by to · from⁻¹, directions by
 * its rotation (a mirroring view's too: its rotation is orthogonal, so every dot product stays). The
 * world-space lists and the scalars are shared; the arrays are new.
 */
export function lightsInView(lights: FrameLights, from: mat4, to: mat4): FrameLights {
  const inverse = mat4.invert(mat4.create(), from);
  if (!inverse) throw new Error('render: lights in view: the camera view is not invertible');
  const m = mat4.multiply(mat4.create(), to, inverse);
  const point = (x: number, y: number, z: number): Vec3 => [
    m[0] * x + m[4] * y + m[8] * z + m[12],
    m[1] * x + m[5] * y + m[9] * z + m[13],
    m[2] * x + m[6] * y + m[10] * z + m[14],
  ];
  const direction = (x: number, y: number, z: number): Vec3 => [
    m[0] * x + m[4] * y + m[8] * z,
    m[1] * x + m[5] * y + m[9] * z,
    m[2] * x + m[6] * y + m[10] * z,
  ];
  const points = lights.points.slice(0, Math.max(1, lights.pointCount) * floatsPerPointLight);
  const spheres = lights.spheres.slice(0, Math.max(1, lights.pointCount) * 4);
  for (let i = 0; i < lights.pointCount; i++) {
    const o = i * floatsPerPointLight;
    points.set(point(points[o], points[o + 1], points[o + 2]), o);
    points.set(direction(points[o + 8], points[o + 9], points[o + 10]), o + 8);
    spheres.set(points.subarray(o, o + 3), i * 4);
  }
  const position = lights.spots.position.slice();
  const axis = lights.spots.axis.slice();
  for (let i = 0; i < lights.spots.count; i++) {
    position.set(point(position[i * 4], position[i * 4 + 1], position[i * 4 + 2]), i * 4);
    axis.set(direction(axis[i * 4], axis[i * 4 + 1], axis[i * 4 + 2]), i * 4);
  }
  // The rectangle lights' corners and emitting sides; a mirroring view (determinant < 0) turns the
  // corners' winding round, which the polygon integral reads as the other side: swap two corners back.
  const mirrored = mat4.determinant(m) < 0;
  const corners = lights.areas.corners.slice();
  const side = lights.areas.side.slice();
  for (let i = 0; i < lights.areas.count; i++) {
    const moved = [0, 1, 2, 3].map((k) => {
      const o = 12 * i + 3 * k;
      return point(lights.areas.corners[o], lights.areas.corners[o + 1], lights.areas.corners[o + 2]);
    });
    const order = mirrored ? [0, 3, 2, 1] : [0, 1, 2, 3];
    order.forEach((from, k) => {
      corners.set(moved[from], 12 * i + 3 * k);
    });
    side.set(direction(side[4 * i], side[4 * i + 1], side[4 * i + 2]), 4 * i);
  }
  return {
    ...lights,
    areas: { corners, side, radiance: lights.areas.radiance, count: lights.areas.count },
    directional: lights.directional.map((d) => ({
      direction: direction(...d.direction),
      irradiance: d.irradiance,
    })),
    up: direction(...lights.up),
    points,
    spheres,
    spots: { position, axis, color: lights.spots.color, count: lights.spots.count },
  };
}
