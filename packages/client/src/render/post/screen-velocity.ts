import { type mat4, vec4 } from 'gl-matrix';

/**
 * The velocity buffer's value for one point (book chapter 10, "Motion blur"; the CPU reference of
 * shaders/lit.vert.glsl and lit.frag.glsl with VELOCITY_BUFFER): where the point is on the screen now
 * minus where it was last frame, in texture units (half the NDC difference; the book's client stores the
 * NDC difference itself and offsets texture coordinates by it, twice the motion).
 */
export function screenVelocity(
  point: readonly [number, number, number],
  model: mat4,
  previousModel: mat4,
  viewProjection: mat4,
  previousViewProjection: mat4,
): [number, number] {
  const now = clip(point, model, viewProjection);
  const before = clip(point, previousModel, previousViewProjection);
  return [0.5 * (now[0] / now[3] - before[0] / before[3]), 0.5 * (now[1] / now[3] - before[1] / before[3])];
}

function clip(point: readonly [number, number, number], model: mat4, viewProjection: mat4): vec4 {
  const p = vec4.fromValues(point[0], point[1], point[2], 1);
  vec4.transformMat4(p, p, model);
  return vec4.transformMat4(p, p, viewProjection);
}
