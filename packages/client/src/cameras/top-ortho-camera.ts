import type { BBox } from '@nvmc/core';
import { mat4, vec3 } from 'gl-matrix';
import type { CameraMatrices } from '../render/frame';

export interface TopOrthoOptions {
  /** Empty border around the bbox, as a fraction of its larger half-extent (0.05 = 5 %). */
  margin?: number;
}

/** The orthographic view volume of the top view, in eye coordinates (as `mat4.ortho` takes it). */
export interface OrthoVolume {
  left: number;
  right: number;
  bottom: number;
  top: number;
  near: number;
  far: number;
}

/** How far above the bbox top the eye stands, metres (anything positive works for an orthographic view). */
const eyeClearance = 10;

/**
 * The book's client 4.0 shows the race from above with an orthographic camera whose volume is the
 * bbox: on a window that is not square the picture stretches. The exercise asks to keep the aspect
 * ratio: we grow the volume along the window's longer side, so one metre is as many pixels across as
 * down and the whole bbox (plus a margin) stays in view at any aspect (book 4.6.2.3 Orthographic
 * Projection).
 *
 * Screen axes: x to the right, −z up (north up), seen from +y.
 */
export function topOrthoVolume(
  bbox: BBox,
  aspect: number,
  { margin = 0.05 }: TopOrthoOptions = {},
): OrthoVolume {
  if (!(aspect > 0) || !Number.isFinite(aspect))
    throw new Error(`camera: aspect ${aspect} is not a positive number`);
  const [minX, minY, minZ, maxX, maxY, maxZ] = bbox;
  const halfX = (maxX - minX) / 2;
  const halfZ = (maxZ - minZ) / 2;
  const pad = margin * Math.max(halfX, halfZ);
  let halfWidth = halfX + pad;
  let halfHeight = halfZ + pad;
  // Widen whichever side is too short for the window's aspect (width / height).
  if (halfWidth / halfHeight < aspect) halfWidth = halfHeight * aspect;
  else halfHeight = halfWidth / aspect;
  // Depth along the view direction (−y) from an eye `eyeClearance` above the bbox top.
  return {
    left: -halfWidth,
    right: halfWidth,
    bottom: -halfHeight,
    top: halfHeight,
    near: eyeClearance / 2,
    far: eyeClearance + (maxY - minY) + eyeClearance / 2,
  };
}

/** The top view camera: looks straight down on the centre of the bbox and frames all of it. */
export class TopOrthoCamera {
  readonly bbox: BBox;
  private readonly options: TopOrthoOptions;

  constructor(bbox: BBox, options: TopOrthoOptions = {}) {
    this.bbox = bbox;
    this.options = options;
  }

  /** View and projection matrices for a viewport of this aspect (width / height). */
  matrices(aspect: number): CameraMatrices {
    const [minX, minY, minZ, maxX, maxY, maxZ] = this.bbox;
    const centre = vec3.fromValues((minX + maxX) / 2, minY, (minZ + maxZ) / 2);
    const eye = vec3.fromValues(centre[0], maxY + eyeClearance, centre[2]);
    // Up on screen is −z: a map with north at the top, x growing to the right.
    const view = mat4.lookAt(mat4.create(), eye, centre, [0, 0, -1]);
    const v = topOrthoVolume(this.bbox, aspect, this.options);
    const projection = mat4.ortho(mat4.create(), v.left, v.right, v.bottom, v.top, v.near, v.far);
    const viewProjection = mat4.multiply(mat4.create(), projection, view);
    return { view, projection, viewProjection };
  }
}
