import type { Ray } from '../geometry/ray';
import type { CameraPose } from '../scene/trace-scene';

/**
 * Primary rays (book §11.2, `getRay`): the image window sits at distance 1 in front of the eye,
 * w × h = 2·tan(fov_x/2) × 2·tan(fov_y/2), and the ray through the point (col + u, row + v) of a
 * cols × rows image goes from the eye through (w((col + u)/cols − 0.5), h((row + v)/rows − 0.5), −1)
 * in camera space. Row 0 is the bottom in the book; `primaryRay` takes image rows from the top.
 * The camera-to-world step uses the inverse view (eye and axes), never the projection — the book's
 * "M_camera = Prsp M" printed there must not be inverted into the direction.
 */
export class PinholeCamera {
  readonly eye: [number, number, number];
  /** World axes of the camera: right, up, forward (unit). */
  private readonly right: number[];
  private readonly up: number[];
  private readonly forward: number[];
  private readonly halfWidth: number;
  private readonly halfHeight: number;

  constructor(
    pose: CameraPose,
    readonly width: number,
    readonly height: number,
  ) {
    this.eye = [...pose.eye];
    const f = normalise(pose.target.map((t, a) => t - pose.eye[a]));
    let r = cross(f, pose.up);
    if (Math.hypot(r[0], r[1], r[2]) < 1e-9) r = cross(f, [0, 0, -1]);
    r = normalise(r);
    this.forward = f;
    this.right = r;
    this.up = cross(r, f);
    this.halfHeight = Math.tan(pose.fovY / 2);
    this.halfWidth = (this.halfHeight * width) / height;
  }

  /** The ray through image point (x + u, y + v), y counted from the top row. */
  primaryRay(x: number, y: number, u: number, v: number, ray: Ray): Ray {
    const sx = this.halfWidth * (2 * ((x + u) / this.width) - 1);
    const sy = this.halfHeight * (2 * ((this.height - y - 1 + (1 - v)) / this.height) - 1);
    const { right: r, up, forward: f } = this;
    return ray.set(
      this.eye[0],
      this.eye[1],
      this.eye[2],
      sx * r[0] + sy * up[0] + f[0],
      sx * r[1] + sy * up[1] + f[1],
      sx * r[2] + sy * up[2] + f[2],
    );
  }
}

function cross(a: number[], b: number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function normalise(v: number[]): number[] {
  const length = Math.hypot(v[0], v[1], v[2]);
  if (!(length > 0)) throw new Error('trace: camera: the eye and the target are the same point');
  return v.map((c) => c / length);
}
