/**
 * Where the photographer's lens focuses (book 10.1.2, client 10.0): on the player's car, in every
 * camera. The depth-of-field pass compares this with each pixel's distance along the view axis (the
 * depth buffer's −z_V), so the focus is the car's own −z_V: its body's middle, `bodyHeight` above its
 * origin along its up axis.
 */
export const bodyHeight = 0.6;

/**
 * The distance to focus on, metres, from the camera's view matrix and the car's frame (column-major
 * 4×4 world matrices): null when the car's middle is nearer than `nearest` in front of the eye (the
 * driver sits inside it; behind the camera there is nothing of it to keep sharp), so the setting's
 * fixed distance applies.
 */
export function carFocusDistance(
  view: ArrayLike<number>,
  carFrame: ArrayLike<number>,
  nearest = 2,
): number | null {
  const x = carFrame[12] + carFrame[4] * bodyHeight;
  const y = carFrame[13] + carFrame[5] * bodyHeight;
  const z = carFrame[14] + carFrame[6] * bodyHeight;
  const depth = -(view[2] * x + view[6] * y + view[10] * z + view[14]);
  return depth >= nearest ? depth : null;
}
