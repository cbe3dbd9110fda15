import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import type { CameraMatrices } from '../frame';

/**
 * The rear-view mirror of book client 7.1 (7.6 Upgrade Your Client: Add the Rear Mirror): a rectangle
 * fixed in the car above the windshield, turned so the driver's eye sees the road behind in it. Its
 * corners are in the car's coordinates as the driver camera uses them (x right, y up, −z forward,
 * metres): the eye is at (0, 1.2, 0).
 */
export interface MirrorShape {
  /** The mirror's centre in the car's coordinates. */
  centre: readonly [number, number, number];
  /** Half its width and half its height, metres. */
  halfSize: readonly [number, number];
  /** The driver's eye in the car's coordinates (the mirror faces between it and straight back). */
  eye: readonly [number, number, number];
}

/** Our car's mirror: 24 × 7 cm, 55 cm ahead of the eye and 15 cm above it. */
export const carMirror: MirrorShape = { centre: [0, 1.35, -0.55], halfSize: [0.12, 0.035], eye: [0, 1.2, 0] };

/** Texels of the mirror's picture (the frustum through the mirror is about 3.4 times wider than high). */
export const mirrorTextureSize: readonly [number, number] = [384, 112];

/** The far plane of the mirror's view, metres (the book clients' far plane). */
export const mirrorFar = 1000;

/** The mirror's plane: its normal (towards the eye's side) and its corners, all in the car's coordinates. */
export function mirrorPlane(shape: MirrorShape): { normal: vec3; corners: vec3[] } {
  const c = vec3.fromValues(...shape.centre);
  // A real mirror is turned so the eye sees straight back: its normal halves the angle between the
  // direction to the eye and the car's backward direction (+z).
  const toEye = vec3.normalize(vec3.create(), vec3.sub(vec3.create(), vec3.fromValues(...shape.eye), c));
  const normal = vec3.normalize(vec3.create(), vec3.add(vec3.create(), toEye, [0, 0, 1]));
  const right = vec3.fromValues(1, 0, 0);
  const up = vec3.normalize(vec3.create(), vec3.cross(vec3.create(), normal, right));
  const [w, h] = shape.halfSize;
  const corner = (sx: number, sy: number) =>
    vec3.scaleAndAdd(vec3.create(), vec3.scaleAndAdd(vec3.create(), c, right, sx * w), up, sy * h);
  // Counter-clockwise seen from the eye: bottom left, bottom right, top right, top left.
  return { normal, corners: [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)] };
}

/**
 * The reflection through a plane (point `p`, unit normal `n`), world to world: book 7.6's M Z_m M⁻¹ — go
 * to the mirror's frame, negate its z (the normal), come back — written out as I − 2nnᵀ plus the
 * translation 2(p·n)n. Its determinant is −1.
 */
export function reflectionThroughPlane(p: vec3, n: vec3): mat4 {
  const d = vec3.dot(p, n);
  const [x, y, z] = n;
  // Column-major.
  return mat4.fromValues(
    1 - 2 * x * x,
    -2 * x * y,
    -2 * x * z,
    0,
    -2 * x * y,
    1 - 2 * y * y,
    -2 * y * z,
    0,
    -2 * x * z,
    -2 * y * z,
    1 - 2 * z * z,
    0,
    2 * d * x,
    2 * d * y,
    2 * d * z,
    1,
  );
}

/** What the frame needs of the mirror: its camera, the rear camera to compare with, its corners. */
export interface MirrorViews {
  /** The mirrored view V′ = V · R (R the reflection through the mirror), through the mirror only. */
  mirror: CameraMatrices;
  /**
   * A plain camera at the eye's reflection looking back through the same window, not mirrored (what the
   * later book clients use instead of a mirror): its picture is the mirror's flipped left to right.
   */
  rear: CameraMatrices;
  /** The mirror's corners in world space, counter-clockwise from the eye (bottom left first). */
  corners: vec3[];
}

/**
 * The mirror's views for the driver's view matrix `driverView` (world → eye) in a car whose frame is
 * `carFrame` (car → world, the driver camera's): V′ = V·R sees through the mirror what the eye sees in it,
 * with an off-axis frustum that just holds the mirror (the texture is spent on the mirror, not on the
 * driver's whole field of view as in the book's client), its near plane at the mirror's nearest corner.
 */
export function mirrorViews(
  driverView: mat4,
  carFrame: ArrayLike<number>,
  shape: MirrorShape = carMirror,
): MirrorViews {
  const frame = carFrame as mat4;
  const plane = mirrorPlane(shape);
  const corners = plane.corners.map((c) => vec3.transformMat4(vec3.create(), c, frame));
  const centre = vec3.transformMat4(vec3.create(), vec3.fromValues(...shape.centre), frame);
  const rotation = mat3.fromMat4(mat3.create(), frame);
  const normal = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), plane.normal, rotation));
  const reflection = reflectionThroughPlane(centre, normal);
  const view = mat4.multiply(mat4.create(), driverView, reflection);
  // The mirror's corners are on the plane, which the reflection leaves where it is: in V′ they are where
  // the eye sees them.
  let near = Number.POSITIVE_INFINITY;
  const slopes = corners.map((c) => {
    const e = vec3.transformMat4(vec3.create(), c, driverView);
    near = Math.min(near, -e[2]);
    return [e[0] / -e[2], e[1] / -e[2]];
  });
  if (!(near > 0)) throw new Error("render: mirror: the mirror is not in front of the driver's eye");
  const l = Math.min(...slopes.map((s) => s[0])) * near;
  const r = Math.max(...slopes.map((s) => s[0])) * near;
  const b = Math.min(...slopes.map((s) => s[1])) * near;
  const t = Math.max(...slopes.map((s) => s[1])) * near;
  const projection = mat4.frustum(mat4.create(), l, r, b, t, near, mirrorFar);
  const flip = mat4.fromScaling(mat4.create(), [-1, 1, 1]);
  const rearView = mat4.multiply(mat4.create(), flip, view);
  const rearProjection = mat4.frustum(mat4.create(), -r, -l, b, t, near, mirrorFar);
  const camera = (v: mat4, p: mat4): CameraMatrices => ({
    view: v,
    projection: p,
    viewProjection: mat4.multiply(mat4.create(), p, v),
  });
  return { mirror: camera(view, projection), rear: camera(rearView, rearProjection), corners };
}

/**
 * The texture coordinates of a world point on the mirror (book 7.6: t = T P V′ p, T taking [−1, 1] to
 * [0, 1]) as (s, t, q) before the division by q, so that a polygon interpolates them projectively.
 */
export function mirrorTextureCoordinates(mirror: CameraMatrices, point: vec3): [number, number, number] {
  const c = vec4.transformMat4(vec4.create(), [point[0], point[1], point[2], 1], mirror.viewProjection);
  return [(c[0] + c[3]) / 2, (c[1] + c[3]) / 2, c[3]];
}

/**
 * Where the rear-view inset of the cameras outside the car lies on a canvas of this size: pixels, x and y
 * of its top-left corner (y down from the top) and its size, centred at the top, 40 % of the width and
 * the mirror picture's shape.
 */
export function mirrorInsetRect(width: number, height: number): [number, number, number, number] {
  const w = Math.round(0.4 * width);
  const h = Math.max(1, Math.round((w * mirrorTextureSize[1]) / mirrorTextureSize[0]));
  return [Math.round((width - w) / 2), Math.round(0.04 * height), w, h];
}
