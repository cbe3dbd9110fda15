import { mat4, vec3 } from 'gl-matrix';
import type { Box6, CameraMatrices } from '../frame';

/**
 * One cascade of the sun's shadow map (8.2.1.1 Directional Light: an orthographic light camera looking
 * along the light's direction). The book fits one camera round the whole race's bounding box; we fit
 * one round each slice of what the camera sees (cascaded shadow maps, not in the book), so the map's
 * texels are spent where the eye is.
 */
export interface SunCascade {
  /** Light camera, world → light view → clip. */
  camera: CameraMatrices;
  /** The slice of the camera's view it covers: distances along the camera's view direction, metres. */
  sliceNear: number;
  sliceFar: number;
  /** World size of one map texel, metres (biases are given in texels). */
  texelWorld: number;
  /** Metres from the light camera's near plane to its far plane (depth 0 → 1). */
  depthRange: number;
}

/** The camera's near and far distances from its projection matrix (perspective or orthographic). */
export function projectionNearFar(projection: ArrayLike<number>): { near: number; far: number } {
  const a = projection[10];
  const b = projection[14];
  if (projection[11] === -1 && projection[15] === 0) return { near: b / (a - 1), far: b / (a + 1) };
  return { near: (b + 1) / a, far: (b - 1) / a };
}

/**
 * Where the cascades split the camera's depth [near, far]: the "practical" scheme, a blend (weight λ) of
 * logarithmic splits (equal texel density per depth ratio) and uniform ones. count + 1 distances.
 */
export function cascadeSplits(near: number, far: number, count: number, lambda = 0.6): number[] {
  if (!(near > 0 && far > near))
    throw new Error(`shadows: cascade range [${near}, ${far}] is not 0 < near < far`);
  if (!Number.isInteger(count) || count < 1 || count > 4)
    throw new Error(`shadows: cascades must be an integer in [1, 4], got ${count}`);
  const splits = [near];
  for (let i = 1; i < count; i++) {
    const f = i / count;
    splits.push(lambda * near * (far / near) ** f + (1 - lambda) * (near + (far - near) * f));
  }
  splits.push(far);
  return splits;
}

/**
 * The eight corners of the camera's view between distances a and b along its view direction, in view
 * space (near quad first), from the projection's own terms: at distance d a perspective camera sees
 * x = d (x_ndc + P₈) / P₀, y = d (y_ndc + P₉) / P₅; an orthographic one x = (x_ndc − P₁₂) / P₀.
 */
export function sliceCornersInView(projection: ArrayLike<number>, a: number, b: number): vec3[] {
  const perspective = projection[11] === -1 && projection[15] === 0;
  const corners: vec3[] = [];
  for (const d of [a, b])
    for (const [x, y] of [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, 1],
    ])
      corners.push(
        perspective
          ? vec3.fromValues(
              (d * (x + projection[8])) / projection[0],
              (d * (y + projection[9])) / projection[5],
              -d,
            )
          : vec3.fromValues((x - projection[12]) / projection[0], (y - projection[13]) / projection[5], -d),
      );
  return corners;
}

/** The same corners in world space. */
export function sliceCorners(camera: CameraMatrices, a: number, b: number): vec3[] {
  const inverseView = mat4.invert(mat4.create(), camera.view as mat4);
  if (!inverseView) throw new Error("shadows: the camera's view matrix is not invertible");
  return sliceCornersInView(camera.projection, a, b).map((c) => vec3.transformMat4(c, c, inverseView));
}

/** The centre and radius of a sphere round points (their mean, the farthest from it). */
function boundingSphere(points: readonly vec3[]): { centre: vec3; radius: number } {
  const centre = vec3.create();
  for (const p of points) vec3.add(centre, centre, p);
  vec3.scale(centre, centre, 1 / points.length);
  let radius = 0;
  for (const p of points) radius = Math.max(radius, vec3.distance(p, centre));
  return { centre, radius };
}

function boxCorners(box: Box6): vec3[] {
  const corners: vec3[] = [];
  for (let i = 0; i < 8; i++)
    corners.push(vec3.fromValues(i & 1 ? box[3] : box[0], i & 2 ? box[4] : box[1], i & 4 ? box[5] : box[2]));
  return corners;
}

/**
 * The sun's light camera for one slice: an orthographic box round the slice's bounding sphere (its size
 * does not change as the camera turns, so shadows do not swim), its centre moved to whole texels of the
 * map (no shimmer as the camera moves), its depth stretched towards the sun to the scene's box so every
 * caster between the sun and the slice is in the map.
 */
export function fitSunCascade(
  camera: CameraMatrices,
  sliceNear: number,
  sliceFar: number,
  towardsSun: readonly [number, number, number],
  sceneBox: Box6,
  mapSize: number,
): SunCascade {
  // The sphere is found in view space, where the slice's corners depend on the projection alone: its
  // radius is the same however the camera turns.
  const inView = boundingSphere(sliceCornersInView(camera.projection, sliceNear, sliceFar));
  const inverseView = mat4.invert(mat4.create(), camera.view as mat4);
  if (!inverseView) throw new Error("shadows: the camera's view matrix is not invertible");
  const centre = vec3.transformMat4(vec3.create(), inView.centre, inverseView);
  // Rounded up to 1/16 m so the size, hence the texel, stays put from frame to frame.
  const radius = Math.ceil(inView.radius * 16) / 16;
  const l = vec3.normalize(vec3.create(), towardsSun as vec3);
  const up: vec3 = Math.abs(l[1]) > 0.99 ? [0, 0, 1] : [0, 1, 0];
  // The light's view: a rotation only, looking along −towardsSun (its z axis points at the sun).
  const view = mat4.lookAt(mat4.create(), [0, 0, 0], vec3.negate(vec3.create(), l), up);
  const texelWorld = (2 * radius) / mapSize;
  const c = vec3.transformMat4(vec3.create(), centre, view);
  const cx = Math.round(c[0] / texelWorld) * texelWorld;
  const cy = Math.round(c[1] / texelWorld) * texelWorld;
  // Light view z grows towards the sun: the farthest receiver has the smallest z, the nearest caster the
  // largest (the slice's sphere or the scene's box, whichever reaches further towards the sun).
  let zNearest = c[2] + radius;
  for (const p of boxCorners(sceneBox))
    zNearest = Math.max(zNearest, vec3.transformMat4(vec3.create(), p, view)[2]);
  const zFarthest = c[2] - radius;
  const margin = 0.5;
  const near = -zNearest - margin;
  const far = -zFarthest + margin;
  const projection = mat4.ortho(mat4.create(), cx - radius, cx + radius, cy - radius, cy + radius, near, far);
  return {
    camera: { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) },
    sliceNear,
    sliceFar,
    texelWorld,
    depthRange: far - near,
  };
}

/**
 * The sun's cascades for this camera: its view from its near plane to `maxDistance` (or its far plane,
 * if nearer) split into `count` slices, a light camera fitted to each.
 */
export function sunCascades(
  camera: CameraMatrices,
  towardsSun: readonly [number, number, number],
  sceneBox: Box6,
  count: number,
  mapSize: number,
  maxDistance: number,
): SunCascade[] {
  const { near, far } = projectionNearFar(camera.projection);
  const start = Math.max(near, 1e-3);
  const splits = cascadeSplits(start, Math.max(start * 1.001, Math.min(far, maxDistance)), count);
  const cascades: SunCascade[] = [];
  for (let i = 0; i < count; i++)
    cascades.push(fitSunCascade(camera, splits[i], splits[i + 1], towardsSun, sceneBox, mapSize));
  return cascades;
}
