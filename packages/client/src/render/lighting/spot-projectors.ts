import { mat4, vec3 } from 'gl-matrix';

/** The projector's near plane: the lamp's glass, just in front of it (metres). */
const near = 0.05;

/**
 * Each spotlight's view-projection as a projector (book 7.7.5, projective texture mapping): from the
 * lit pass's view space to the spotlight's clip space, its eye at the light looking along its axis, its
 * up the world's up, a square frustum whose half angle is the cone's cut-off, so the projected picture
 * fills the cone. `positions` and `axes` are the frame's spot arrays (view space, four floats each: the
 * range in the position's w, cos(cut-off) in the axis's w); 16 floats per spot into `out`.
 */
export function spotProjectors(
  positions: Float32Array,
  axes: Float32Array,
  count: number,
  up: readonly number[],
  out: Float32Array,
): Float32Array {
  if (out.length < count * 16)
    throw new Error(`render: spot projectors need ${count * 16} floats, got ${out.length}`);
  const view = mat4.create();
  const projection = mat4.create();
  const eye = vec3.create();
  const target = vec3.create();
  const upward = vec3.fromValues(up[0], up[1], up[2]);
  for (let i = 0; i < count; i++) {
    vec3.set(eye, positions[i * 4], positions[i * 4 + 1], positions[i * 4 + 2]);
    const axis = vec3.fromValues(axes[i * 4], axes[i * 4 + 1], axes[i * 4 + 2]);
    vec3.add(target, eye, axis);
    // An axis along the up vector has no sideways direction: any other up does.
    const side = Math.abs(vec3.dot(axis, upward)) > 0.999 ? vec3.fromValues(1, 0, 0) : upward;
    mat4.lookAt(view, eye, target, side);
    const cutoff = Math.acos(Math.min(1, Math.max(-1, axes[i * 4 + 3])));
    mat4.perspective(projection, 2 * cutoff, 1, near, Math.max(positions[i * 4 + 3], near * 2));
    mat4.multiply(view, projection, view);
    out.set(view as Float32Array, i * 16);
  }
  return out;
}
