import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { DriverCamera } from '../../../src/cameras/driver-camera';
import { roofBottom } from '../../../src/render/cockpit-shape';
import type { CameraMatrices } from '../../../src/render/frame';
import {
  carMirror,
  mirrorInsetRect,
  mirrorPlane,
  mirrorTextureCoordinates,
  mirrorTextureSize,
  mirrorViews,
  reflectionThroughPlane,
} from '../../../src/render/mirror/rear-mirror';

/** A car frame (car → world) turned by `yaw` about y and standing at `position`. */
function carFrame(yaw: number, position: [number, number, number]): mat4 {
  const m = mat4.fromTranslation(mat4.create(), position);
  return mat4.rotateY(m, m, yaw);
}

function driverAt(frame: mat4): { view: mat4; camera: DriverCamera } {
  const camera = new DriverCamera();
  camera.update(0, { frame });
  return { view: camera.viewMatrix(mat4.create()), camera };
}

function clip(camera: CameraMatrices, p: ArrayLike<number>): vec4 {
  return vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], camera.viewProjection);
}

const frame = carFrame(0.7, [12, 0.3, -40]);
const { view: driverView, camera: driver } = driverAt(frame);
const views = mirrorViews(driverView, frame);
/** A point in the car's coordinates (x right, y up, −z forward) in the world. */
const world = (x: number, y: number, z: number) => vec3.transformMat4(vec3.create(), [x, y, z], frame);

describe('the rear mirror (book 7.6)', () => {
  it('reflects through its plane: points on the plane stay, the normal turns round, determinant −1', () => {
    const p = vec3.fromValues(1, 2, 3);
    const n = vec3.normalize(vec3.create(), [0.3, -0.2, 0.9]);
    const r = reflectionThroughPlane(p, n);
    expect(mat4.determinant(r)).toBeCloseTo(-1, 5);
    const onPlane = vec3.add(vec3.create(), p, vec3.cross(vec3.create(), n, [1, 0, 0]));
    const stays = vec3.transformMat4(vec3.create(), onPlane, r);
    for (let k = 0; k < 3; k++) expect(stays[k]).toBeCloseTo(onPlane[k], 5);
    const front = vec3.transformMat4(vec3.create(), vec3.add(vec3.create(), p, n), r);
    const back = vec3.sub(vec3.create(), p, n);
    for (let k = 0; k < 3; k++) expect(front[k]).toBeCloseTo(back[k], 5);
  });

  it("mirrors the driver's view: a view of determinant −1 whose frustum just holds the glass", () => {
    expect(mat3.determinant(mat3.fromMat4(mat3.create(), views.mirror.view))).toBeCloseTo(-1, 5);
    expect(mat3.determinant(mat3.fromMat4(mat3.create(), views.rear.view))).toBeCloseTo(1, 5);
    // The corners' texture coordinates t = T P V′ p (divided by q) span [0, 1] on both axes.
    const uvs = views.corners.map((c) => {
      const [s, t, q] = mirrorTextureCoordinates(views.mirror, c);
      return [s / q, t / q];
    });
    for (const axis of [0, 1]) {
      expect(Math.min(...uvs.map((uv) => uv[axis]))).toBeCloseTo(0, 3);
      expect(Math.max(...uvs.map((uv) => uv[axis]))).toBeCloseTo(1, 3);
    }
    // Left stays left: the bottom-left corner of the glass is at the left of the picture.
    expect(uvs[0][0]).toBeLessThan(0.5);
    expect(uvs[1][0]).toBeGreaterThan(0.5);
  });

  it('shows what is behind the car, left on the left as in a real mirror; the rear camera flips it', () => {
    // A marker 30 m behind the car, 4 m to the driver's left, 1 m up.
    const marker = world(-4, 1, 30);
    const m = clip(views.mirror, marker);
    const ndc = [m[0] / m[3], m[1] / m[3], m[2] / m[3]];
    expect(m[3]).toBeGreaterThan(0);
    expect(Math.abs(ndc[2])).toBeLessThan(1);
    expect(ndc[0]).toBeLessThan(-0.2);
    expect(Math.abs(ndc[0])).toBeLessThan(1);
    // The same marker ahead of the car is not in the mirror (outside its frustum or behind the eye).
    const ahead = clip(views.mirror, world(-4, 1, -30));
    const aheadInside =
      ahead[3] > 0 && Math.abs(ahead[0] / ahead[3]) < 1 && Math.abs(ahead[1] / ahead[3]) < 1;
    expect(aheadInside).toBe(false);
    // The rear camera's clip coordinates are the mirror's with x negated, for any point.
    for (const p of [marker, world(3, 0, 12), world(0, 5, 80), world(-10, -1, 200)]) {
      const a = clip(views.mirror, p);
      const b = clip(views.rear, p);
      expect(b[0]).toBeCloseTo(-a[0], 4);
      for (const k of [1, 2, 3]) expect(b[k]).toBeCloseTo(a[k], 4);
    }
  });

  it("hangs in the driver's windshield, under the cockpit's roof, at 4:3 and 16:9", () => {
    for (const aspect of [4 / 3, 16 / 9]) {
      const projection = driver.projectionMatrix(mat4.create(), aspect, { near: 0.1, far: 1000 });
      const vp = mat4.multiply(mat4.create(), projection, driverView);
      for (const c of views.corners) {
        const q = vec4.transformMat4(vec4.create(), [c[0], c[1], c[2], 1], vp);
        const [x, y] = [q[0] / q[3], q[1] / q[3]];
        expect(Math.abs(x)).toBeLessThan(0.5);
        expect(y).toBeGreaterThan(0.3);
        expect(y).toBeLessThan(roofBottom);
      }
    }
  });

  it("faces between the eye and straight back; the inset has the picture's shape", () => {
    const { normal } = mirrorPlane(carMirror);
    expect(normal[2]).toBeGreaterThan(0.9);
    expect(normal[1]).toBeLessThan(0);
    const [x, y, w, h] = mirrorInsetRect(320, 180);
    expect(x + w / 2).toBeCloseTo(160, 0);
    expect(y).toBeGreaterThanOrEqual(0);
    expect(w / h).toBeCloseTo(mirrorTextureSize[0] / mirrorTextureSize[1], 0);
  });
});
