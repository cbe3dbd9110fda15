/**
 * The frame B of a billboard (book chapter 9, 9.2 Billboarding, Figure 9.3): a textured rectangle in B's
 * XY plane, symmetric about its y axis, standing in its Y+ half, turned towards the viewer as its class
 * says. Printed just before Figure 9.9, the view-point oriented frame is
 *
 *   y_B = y_V,  z′_B = (o_V − o_B) / ‖o_V − o_B‖,  x_B = y_B × z′_B,  z_B = x_B × y_B;
 *
 * `axis` (cylindrical, Figure 9.9 left) keeps y_B the world's up and turns only about it (trees);
 * `spherical` (right) points z_B exactly at the eye (clouds, smoke); `viewplane` takes the camera's own
 * axes, so every billboard is parallel to the screen (the screen-aligned frame of an orthographic camera).
 * The book's client 9.2 skips the last step (z_B = x_B × y_B), so its frame stops being orthonormal when
 * the camera is above the tree; every frame here is orthonormal and right-handed, including from straight
 * above, where the formula's cross product vanishes and the camera's right-hand axis stands in for x_B.
 */

export type BillboardMode = 'axis' | 'viewplane' | 'spherical';
type V3 = [number, number, number];

export interface BillboardFrame {
  x: V3;
  y: V3;
  z: V3;
}

/** The camera as billboards see it: where the eye is and its right and up axes, world space. */
export interface BillboardCamera {
  eye: readonly number[];
  right: readonly number[];
  up: readonly number[];
}

const cross = (a: readonly number[], b: readonly number[]): V3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

function normalise(v: readonly number[]): V3 | null {
  const length = Math.hypot(v[0], v[1], v[2]);
  return length > 1e-9 ? [v[0] / length, v[1] / length, v[2] / length] : null;
}

/** The camera's eye, right and up from its view matrix (column-major: rows of the rotation are its axes). */
export function billboardCamera(view: ArrayLike<number>): BillboardCamera {
  const right: V3 = [view[0], view[4], view[8]];
  const up: V3 = [view[1], view[5], view[9]];
  const back: V3 = [view[2], view[6], view[10]];
  // eye = −Rᵀ t
  const t = [view[12], view[13], view[14]];
  const eye = [0, 1, 2].map((i) => -(right[i] * t[0] + up[i] * t[1] + back[i] * t[2]));
  return { eye, right, up };
}

/** The frame of a billboard at `origin` seen by `camera`, in `mode`. */
export function billboardFrame(
  mode: BillboardMode,
  origin: readonly number[],
  camera: BillboardCamera,
): BillboardFrame {
  if (mode === 'viewplane') {
    const x = normalise(camera.right)!;
    const y = normalise(camera.up)!;
    return { x, y, z: cross(x, y) };
  }
  const toEye = normalise([camera.eye[0] - origin[0], camera.eye[1] - origin[1], camera.eye[2] - origin[2]]);
  if (mode === 'axis') {
    const y: V3 = [0, 1, 0];
    // x_B = y_B × z′_B; with the eye straight above (or on the billboard) that vanishes.
    const x = (toEye && normalise(cross(y, toEye))) ??
      normalise([camera.right[0], 0, camera.right[2]]) ?? [1, 0, 0];
    return { x, y, z: cross(x, y) };
  }
  // Spherical: z_B towards the eye, y_B as near the camera's up as that allows.
  const z = toEye ?? normalise(cross(camera.right, camera.up))!;
  const x = normalise(cross(camera.up, z)) ?? normalise(camera.right)!;
  return { x, y: cross(z, x), z };
}

/**
 * Billboards that blend are drawn back to front (the book's client 9.2 sorts its trees each frame): the
 * indices of `origins` (3 floats each) from the farthest from the eye to the nearest.
 */
export function backToFront(origins: Float32Array, eye: readonly number[]): number[] {
  const count = origins.length / 3;
  const distance = new Float64Array(count);
  for (let i = 0; i < count; i++)
    distance[i] = Math.hypot(
      origins[3 * i] - eye[0],
      origins[3 * i + 1] - eye[1],
      origins[3 * i + 2] - eye[2],
    );
  return Array.from({ length: count }, (_, i) => i).sort((a, b) => distance[b] - distance[a] || a - b);
}
