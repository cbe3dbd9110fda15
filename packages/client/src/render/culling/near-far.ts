import type { ReadonlyMat4 } from 'gl-matrix';
import type { DepthRange } from '../../cameras/camera';

/**
 * Near and far clipping planes from the scene, not constants (chapter 5, "Turning Vertices into
 * Pixels", the depth buffer's precision): the depth buffer spreads its precision by the ratio far / near, so the planes should
 * hug what is actually in view. Far is the farthest box corner along the view direction; near is
 * the nearest box in front of the eye, or, when the eye is inside or beside a box (the driver in the
 * race's bbox), as close as the depth precision allows: far / maxDepthRatio, but never below minNear.
 */

export interface NearFarOptions {
  /** The closest a near plane may come, metres. */
  minNear?: number;
  /** Largest far / near ratio allowed (precision of the depth buffer). */
  maxDepthRatio?: number;
  /** Fraction by which near is pulled in and far pushed out, so nothing touching them flickers. */
  margin?: number;
}

/** The depth range that holds every box [minx, miny, minz, maxx, maxy, maxz] seen through `view`. */
export function nearFarFromBoxes(
  view: ReadonlyMat4,
  boxes: readonly ArrayLike<number>[],
  { minNear = 0.1, maxDepthRatio = 10000, margin = 0.01 }: NearFarOptions = {},
): DepthRange {
  if (!(minNear > 0)) throw new Error(`render: near-far: minNear ${minNear} is not > 0`);
  if (!(maxDepthRatio > 1)) throw new Error(`render: near-far: maxDepthRatio ${maxDepthRatio} is not > 1`);
  let far = 0;
  let nearest = Number.POSITIVE_INFINITY;
  for (const box of boxes) {
    let boxNear = Number.POSITIVE_INFINITY;
    let boxFar = Number.NEGATIVE_INFINITY;
    for (let corner = 0; corner < 8; corner++) {
      const x = box[corner & 1 ? 3 : 0];
      const y = box[corner & 2 ? 4 : 1];
      const z = box[corner & 4 ? 5 : 2];
      // Distance in front of the eye: minus the eye-space z (the eye looks along −z).
      const depth = -(view[2] * x + view[6] * y + view[10] * z + view[14]);
      boxNear = Math.min(boxNear, depth);
      boxFar = Math.max(boxFar, depth);
    }
    if (boxFar <= 0) continue; // wholly behind the eye
    far = Math.max(far, boxFar);
    // A box the eye plane cuts may hold geometry right at the eye.
    nearest = Math.min(nearest, Math.max(0, boxNear));
  }
  if (far === 0) return { near: minNear, far: minNear * 2 };
  far *= 1 + margin;
  const near = Math.max(minNear, far / maxDepthRatio, nearest * (1 - margin));
  // A flat scene seen face on, with no margin, would give near = far: keep the range open.
  return { near, far: far > near ? far : near * 2 };
}
