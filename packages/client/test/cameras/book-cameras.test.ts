import type { Race } from '@nvmc/core';
import { mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  cameraNames,
  createBookCameras,
  photographerByStart,
  photographerStartOffset,
} from '../../src/cameras/book-cameras';
import { CameraRig } from '../../src/cameras/camera-rig';
import { TopOrthoCamera } from '../../src/cameras/top-ortho-camera';
import { carAt, eyeOf, maxDifference } from './helpers';

// Only what the cameras read from a race.
const race = {
  bbox: [-50, 0, -50, 50, 10, 50],
  photoPosition: [30, 0, 0],
  observerPosition: [0, 20, 40],
  // The start on the circuit's north edge, heading +x (forward is (sin h, 0, cos h)).
  startPosition: [10, 0, 40],
  startHeading: Math.PI / 2,
} as unknown as Race;
const depth = () => ({ near: 0.5, far: 300 });

describe('the book cameras', () => {
  it('come in number-key order, photographer and observer where the race puts them', () => {
    const cameras = createBookCameras(race);
    expect(cameras.map((c) => c.name)).toEqual([...cameraNames]);
    const car = carAt(0, -20, 0);
    for (const camera of cameras) camera.update(1 / 60, car);
    const eye = (i: number) =>
      Array.from(eyeOf(cameras[i].viewMatrix(mat4.create()))).map((x) => Math.round(x * 100) / 100 + 0);
    expect(eye(2)).toEqual([30, 1.7, 0]);
    expect(eye(3)).toEqual([0, 20, 40]);
  });

  it('the top camera is the top orthographic view of the race', () => {
    const [top] = createBookCameras(race);
    const reference = new TopOrthoCamera(race.bbox).matrices(16 / 9);
    expect(maxDifference(top.viewMatrix(mat4.create()), reference.view)).toBe(0);
    expect(maxDifference(top.projectionMatrix(mat4.create(), 16 / 9, depth()), reference.projection)).toBe(0);
  });

  it('the rig glides from the orthographic top view to the chase camera with no cut', () => {
    const cameras = createBookCameras(race);
    const rig = new CameraRig(cameras, { transitionSeconds: 0.5 });
    const car = carAt(0, -20, 0);
    rig.update(1 / 60, car);
    const top = rig.matrices(1, depth);
    rig.onKeyDown('Digit2');
    const start = rig.matrices(1, depth);
    expect(maxDifference(start.viewProjection, top.viewProjection)).toBe(0);
    // No cut: frame to frame the eye moves and turns by a small part of the whole glide.
    const chase = cameras[1];
    const turnOf = (view: mat4) => mat4.getRotation(quat.create(), mat4.invert(mat4.create(), view)!);
    const chaseView = () => chase.viewMatrix(mat4.create());
    const wholeMove = vec3.distance(eyeOf(top.view), eyeOf(chaseView()));
    const wholeTurn = quat.getAngle(turnOf(top.view), turnOf(chaseView()));
    expect(wholeMove).toBeGreaterThan(10);
    expect(wholeTurn).toBeGreaterThan(1);
    let previous = start.view;
    for (let i = 0; i < 30; i++) {
      rig.update(1 / 60, car);
      const { view } = rig.matrices(1, depth);
      expect(vec3.distance(eyeOf(view), eyeOf(previous))).toBeLessThan(wholeMove / 10);
      expect(quat.getAngle(turnOf(view), turnOf(previous))).toBeLessThan(wholeTurn / 10);
      previous = view;
    }
    expect(rig.transitioning).toBe(false);
    expect(maxDifference(rig.matrices(1, depth).view, chaseView())).toBe(0);
  });

  it("chapter 10's photographer stands by the start, to the inside of the circuit, and looks at the car", () => {
    const { ahead, side } = photographerStartOffset;
    // Ahead along +x, and towards the race's centre (−z) from the north edge.
    const place = photographerByStart(race).map((x) => Math.round(x * 1e6) / 1e6 + 0);
    expect(place).toEqual([10 + ahead, 0, 40 - side]);
    const cameras = createBookCameras(race, { photographerLocked: true });
    const car = carAt(10, 40, 0);
    cameras[2].update(1 / 60, car);
    const view = cameras[2].viewMatrix(mat4.create());
    expect(Array.from(eyeOf(view)).map((x) => Math.round(x * 100) / 100 + 0)).toEqual([
      10 + ahead,
      1.7,
      40 - side,
    ]);
    // Locked: the car's frame origin is straight ahead (on the view's −z axis).
    const inView = vec3.transformMat4(vec3.create(), [10, 0, 40], view);
    expect(Math.hypot(inView[0], inView[1])).toBeLessThan(1e-5);
    expect(inView[2]).toBeLessThan(0);
    expect(cameras[2].focusDistance?.()).toBeCloseTo(Math.hypot(ahead, side, 1.7), 6);
  });
});
