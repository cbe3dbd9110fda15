import { quat, type ReadonlyVec3, vec3 } from 'gl-matrix';

/**
 * The virtual trackball (book chapter 4, the virtual trackball of the observer camera): a mouse
 * position is lifted onto a surface in front of the viewer, and a drag from one point to another
 * becomes the rotation that carries the first lifted point onto the second. The surface is Bell's
 * trackball: a sphere of radius r near the centre, continued by the hyperbolic sheet z = r² / (2 d)
 * further out, which meets the sphere smoothly at d² = r²/2 so a drag never jumps when it leaves
 * the sphere. Coordinates are the viewer's (eye space): x right, y up, z towards the viewer.
 */

export interface TrackballOptions {
  /** Radius of the sphere, in the normalised units of `trackballPoint` (1 = half the viewport's smaller side). */
  radius?: number;
}

/** Lifts a point (x, y) of the normalised viewport onto the sphere-plus-hyperbolic-sheet surface. */
export function trackballPoint(
  x: number,
  y: number,
  { radius = 1 }: TrackballOptions = {},
  out = vec3.create(),
): vec3 {
  const r2 = radius * radius;
  const d2 = x * x + y * y;
  // Sphere z = √(r² − d²) inside d² ≤ r²/2; hyperbolic sheet z = r² / (2d) outside (Bell's trackball).
  const z = d2 <= r2 / 2 ? Math.sqrt(r2 - d2) : r2 / (2 * Math.sqrt(d2));
  return vec3.set(out, x, y, z);
}

/**
 * A pixel of a width × height viewport (origin top left, y down, as the DOM gives it) in normalised
 * trackball coordinates: origin at the viewport centre, y up, 1 = half the smaller side.
 */
export function normalisedViewportPoint(
  px: number,
  py: number,
  width: number,
  height: number,
): [number, number] {
  const half = Math.min(width, height) / 2;
  return [(px - width / 2) / half, (height / 2 - py) / half];
}

/**
 * The rotation carrying the direction of `from` onto the direction of `to`: axis from × to, angle
 * between them (identity when either is zero or they are parallel). Written out rather than
 * `quat.rotationTo`, which rounds rotations under about 0.08° to the identity and so would lose the
 * one-pixel steps of a slow drag.
 */
export function rotationBetween(from: ReadonlyVec3, to: ReadonlyVec3, out = quat.create()): quat {
  const axis = vec3.cross(vec3.create(), from, to);
  const sinLength = vec3.length(axis);
  if (sinLength === 0) return quat.identity(out);
  // atan2(|a × b|, a · b) is accurate at small angles, where acos of the cosine is not.
  const angle = Math.atan2(sinLength, vec3.dot(from, to));
  return quat.setAxisAngle(out, vec3.scale(axis, axis, 1 / sinLength), angle);
}

/**
 * The trackball rotation (eye space) of a drag from pixel (x0, y0) to pixel (x1, y1) in a
 * width × height viewport: the scene turns as if grabbed at the first point and moved to the second.
 */
export function trackballDrag(
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  width: number,
  height: number,
  options: TrackballOptions = {},
  out = quat.create(),
): quat {
  const [ax, ay] = normalisedViewportPoint(x0, y0, width, height);
  const [bx, by] = normalisedViewportPoint(x1, y1, width, height);
  return rotationBetween(trackballPoint(ax, ay, options), trackballPoint(bx, by, options), out);
}
