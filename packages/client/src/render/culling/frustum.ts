import type { BBox } from '@nvmc/core';
import type { ReadonlyMat4 } from 'gl-matrix';

/**
 * The view frustum as six planes, for culling whole objects before they reach the GPU (§5.5 "Culling",
 * "Culling": what lies entirely outside the view volume need not be drawn). The planes come from
 * the view-projection matrix itself (Gribb & Hartmann): a point is inside when −w ≤ x, y, z ≤ w in
 * clip space, and each of those six inequalities is a plane in world space, a sum or difference of
 * the matrix's fourth row and one of the other rows.
 */

/** Where a volume lies with respect to the frustum. */
export type Containment = 'inside' | 'outside' | 'intersect';

/** A plane a·x + b·y + c·z + d = 0 with (a, b, c) unit length pointing into the frustum. */
export type Plane = [number, number, number, number];

export const planeNames = ['left', 'right', 'bottom', 'top', 'near', 'far'] as const;

export class Frustum {
  /** left, right, bottom, top, near, far (see `planeNames`). */
  readonly planes: Plane[];

  private constructor(planes: Plane[]) {
    this.planes = planes;
  }

  /** The frustum of a (column-major) view-projection matrix, with OpenGL's clip z in [−w, w]. */
  static fromViewProjection(m: ReadonlyMat4): Frustum {
    // Row i of a column-major matrix: m[i], m[4 + i], m[8 + i], m[12 + i].
    const row = (i: number) => [m[i], m[4 + i], m[8 + i], m[12 + i]];
    const w = row(3);
    const combine = (r: number[], sign: number): Plane =>
      normalise([w[0] + sign * r[0], w[1] + sign * r[1], w[2] + sign * r[2], w[3] + sign * r[3]]);
    const [x, y, z] = [row(0), row(1), row(2)];
    return new Frustum([
      combine(x, 1),
      combine(x, -1),
      combine(y, 1),
      combine(y, -1),
      combine(z, 1),
      combine(z, -1),
    ]);
  }

  /** Signed distance of a point from plane i (positive inside). */
  distance(i: number, x: number, y: number, z: number): number {
    const p = this.planes[i];
    return p[0] * x + p[1] * y + p[2] * z + p[3];
  }

  /** A sphere against the frustum: outside one plane → outside; inside all by its radius → inside. */
  testSphere(centre: ArrayLike<number>, radius: number): Containment {
    let result: Containment = 'inside';
    for (let i = 0; i < 6; i++) {
      const d = this.distance(i, centre[0], centre[1], centre[2]);
      if (d < -radius) return 'outside';
      if (d < radius) result = 'intersect';
    }
    return result;
  }

  /**
   * A box [minx, miny, minz, maxx, maxy, maxz] against the frustum, testing per plane the corner
   * farthest along the plane's normal (if even it is behind, the box is outside) and the nearest
   * one (if it is in front of every plane, the box is inside). Conservative: a box near a corner
   * of the frustum may be called 'intersect' while it is out, never the other way round.
   */
  testBox(box: ArrayLike<number> | BBox): Containment {
    let result: Containment = 'inside';
    for (let i = 0; i < 6; i++) {
      const [a, b, c, d] = this.planes[i];
      const farthest =
        a * (a >= 0 ? box[3] : box[0]) + b * (b >= 0 ? box[4] : box[1]) + c * (c >= 0 ? box[5] : box[2]) + d;
      if (farthest < 0) return 'outside';
      const nearest =
        a * (a >= 0 ? box[0] : box[3]) + b * (b >= 0 ? box[1] : box[4]) + c * (c >= 0 ? box[2] : box[5]) + d;
      if (nearest < 0) result = 'intersect';
    }
    return result;
  }
}

function normalise(p: number[]): Plane {
  const length = Math.hypot(p[0], p[1], p[2]);
  if (length === 0)
    throw new Error('render: frustum: degenerate view-projection matrix (a plane has no normal)');
  return [p[0] / length, p[1] / length, p[2] / length, p[3] / length];
}
