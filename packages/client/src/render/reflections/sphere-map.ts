/**
 * The book's sphere map (7.7.1 Sphere Mapping, 7.7.1.1 Computation of Texture Coordinates): the picture
 * of a mirror ball seen from far along −z, so the reflected direction R = (x, y, z) lies at
 * s = x / m + 1/2, t = y / m + 1/2 with m = 2 √(x² + y² + (z + 1)²). The GLSL of the lit pass and of the
 * pass that makes the map (sphere-map.frag.glsl) is the same formula; these are its reference.
 */
export function sphereMapCoordinates(r: readonly [number, number, number]): [number, number] {
  const m = 2 * Math.hypot(r[0], r[1], r[2] + 1);
  if (m === 0) throw new Error('render: sphere map: the direction (0, 0, −1) has no texel (the singularity)');
  return [r[0] / m + 0.5, r[1] / m + 0.5];
}

/**
 * The unit direction a sphere map's texel (s, t) holds, inside the ball's disc (null outside it): the
 * ball's normal there n = (2s − 1, 2t − 1, √(1 − x² − y²)) reflects the view ray (0, 0, −1) into
 * R = (2 n_z n_x, 2 n_z n_y, 2 n_z² − 1).
 */
export function sphereMapDirection(s: number, t: number): [number, number, number] | null {
  const x = 2 * s - 1;
  const y = 2 * t - 1;
  const rr = x * x + y * y;
  if (rr > 1) return null;
  const z = Math.sqrt(1 - rr);
  return [2 * z * x, 2 * z * y, 2 * z * z - 1];
}
