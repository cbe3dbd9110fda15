import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  type BillboardFrame,
  backToFront,
  billboardCamera,
  billboardFrame,
} from '../../../src/render/impostors/billboard-frame';

const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: number[], b: number[]) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

function expectOrthonormalRightHanded({ x, y, z }: BillboardFrame) {
  for (const v of [x, y, z]) {
    expect(v.every(Number.isFinite)).toBe(true);
    expect(Math.hypot(...v)).toBeCloseTo(1, 6);
  }
  expect(Math.abs(dot(x, y))).toBeLessThan(1e-6);
  expect(Math.abs(dot(y, z))).toBeLessThan(1e-6);
  expect(Math.abs(dot(z, x))).toBeLessThan(1e-6);
  const xy = cross(x, y);
  for (let i = 0; i < 3; i++) expect(xy[i]).toBeCloseTo(z[i], 6);
}

/** A camera at `eye` looking at `target` (lookAt with up +y, or +z-ish when looking straight down). */
function cameraAt(eye: number[], target: number[], up = [0, 1, 0]) {
  return billboardCamera(mat4.lookAt(mat4.create(), eye, target, up));
}

// Cameras all round a tree at the origin: level, above, below, from high up, and straight down (the top
// view, whose up vector is −z as the top camera's).
const tree = [3, 0, -2];
const cameras = [
  cameraAt([13, 1.5, -2], tree),
  cameraAt([3, 6, 10], tree),
  cameraAt([-5, 20, -9], tree),
  cameraAt([3.1, -4, -2], tree),
  cameraAt([3, 50, -2], tree, [0, 0, -1]),
  cameraAt([3, 0.5, -2.0000001], [3, 0.5, -30]),
];

describe('billboard frames (chapter 9, 9.2 Billboarding)', () => {
  it('recovers the eye and the axes from a view matrix', () => {
    const camera = cameraAt([4, 5, 6], [0, 1, 0]);
    expect(camera.eye[0]).toBeCloseTo(4, 5);
    expect(camera.eye[1]).toBeCloseTo(5, 5);
    expect(camera.eye[2]).toBeCloseTo(6, 5);
  });

  it('axis-aligned: keeps y_B the vertical exactly and faces the eye about it, from any camera, straight down too', () => {
    for (const camera of cameras) {
      const frame = billboardFrame('axis', tree, camera);
      expectOrthonormalRightHanded(frame);
      expect(frame.y).toEqual([0, 1, 0]);
      const toEye = [camera.eye[0] - tree[0], 0, camera.eye[2] - tree[2]];
      const horizontal = Math.hypot(toEye[0], toEye[2]);
      // z_B is the horizontal direction to the eye wherever one exists.
      if (horizontal > 1e-3) expect(dot(frame.z, toEye) / horizontal).toBeCloseTo(1, 9);
    }
  });

  it('spherical: z_B points exactly at the eye, from any camera, straight down too', () => {
    for (const camera of cameras) {
      const frame = billboardFrame('spherical', tree, camera);
      expectOrthonormalRightHanded(frame);
      const toEye = [camera.eye[0] - tree[0], camera.eye[1] - tree[1], camera.eye[2] - tree[2]];
      expect(dot(frame.z, toEye) / Math.hypot(...toEye)).toBeCloseTo(1, 12);
    }
    // From straight above, the picture's up is the screen's up.
    const top = cameras[4];
    const frame = billboardFrame('spherical', tree, top);
    expect(dot(frame.y, [...top.up])).toBeCloseTo(1, 6);
  });

  it("viewplane: the camera's own axes, the same for every billboard", () => {
    for (const camera of cameras) {
      const a = billboardFrame('viewplane', tree, camera);
      const b = billboardFrame('viewplane', [40, 2, 7], camera);
      expectOrthonormalRightHanded(a);
      expect(a).toEqual(b);
      expect(dot(a.x, [...camera.right])).toBeCloseTo(1, 6);
    }
  });

  it("the book client's frame (z not re-orthogonalised) is not orthonormal from above: ours is", () => {
    const camera = cameras[2];
    const y = [0, 1, 0];
    const toEye = [camera.eye[0] - tree[0], camera.eye[1] - tree[1], camera.eye[2] - tree[2]];
    const z = toEye.map((c) => c / Math.hypot(...toEye));
    expect(Math.abs(dot(y, z))).toBeGreaterThan(0.5);
    expectOrthonormalRightHanded(billboardFrame('axis', tree, camera));
  });

  it('sorts billboards back to front, ties by index', () => {
    const origins = new Float32Array([0, 0, 1, 0, 0, 5, 0, 0, -3, 0, 0, 5]);
    expect(backToFront(origins, [0, 0, 0])).toEqual([1, 3, 2, 0]);
  });
});
