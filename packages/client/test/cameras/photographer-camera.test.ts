import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { PhotographerCamera } from '../../src/cameras/photographer-camera';
import { carAt, eyeOf, forwardOf, maxDifference, view } from './helpers';

function photographer(): PhotographerCamera {
  return new PhotographerCamera({ position: [30, 0, 0], lookAt: [0, 0, 0], minHeight: 1, maxHeight: 12 });
}

describe('PhotographerCamera', () => {
  it('stands at the photo position at eye height, looking at the given point', () => {
    const camera = photographer();
    camera.update(0, carAt(0, 20, 0));
    const v = view(camera);
    expect(vec3.distance(eyeOf(v), [30, 1.7, 0])).toBeLessThan(1e-4);
    const towards = vec3.normalize(vec3.create(), [-30, -1.7, 0]);
    expect(vec3.dot(forwardOf(v), towards)).toBeCloseTo(1, 5);
  });

  it('Q raises and E lowers the eye, never beyond the limits', () => {
    const camera = photographer();
    const car = carAt(0, 0, 0);
    expect(camera.onKeyDown('KeyQ')).toBe(true);
    camera.update(1, car);
    expect(camera.eye[1]).toBeCloseTo(1.7 + camera.heightSpeed, 5);
    camera.update(100, car);
    expect(camera.eye[1]).toBe(12);
    camera.onKeyUp('KeyQ');
    camera.onKeyDown('KeyE');
    camera.update(100, car);
    expect(camera.eye[1]).toBe(1);
    camera.onKeyUp('KeyE');
    camera.update(1, car);
    expect(camera.eye[1]).toBe(1);
  });

  it('L locks the view onto the car wherever it goes; U unlocks without a jump', () => {
    const camera = photographer();
    camera.onKeyDown('KeyL');
    for (const [x, z] of [
      [0, 20],
      [-15, -5],
    ]) {
      camera.update(1 / 60, carAt(x, z, 1));
      const inView = vec3.transformMat4(vec3.create(), [x, 0, z], view(camera));
      expect(Math.hypot(inView[0], inView[1])).toBeLessThan(1e-4);
      expect(inView[2]).toBeLessThan(0);
    }
    const locked = view(camera);
    camera.onKeyDown('KeyU');
    expect(camera.locked).toBe(false);
    expect(maxDifference(view(camera), locked)).toBeLessThan(1e-5);
    // Unlocked: the car drives away, the view stays.
    camera.update(1 / 60, carAt(20, 20, 0));
    expect(maxDifference(view(camera), locked)).toBeLessThan(1e-5);
  });

  it('locked on the car, focuses at its distance (depth of field, book 10.1.2); unlocked, not at all', () => {
    const camera = photographer();
    camera.update(1 / 60, carAt(0, 20, 0));
    expect(camera.focusDistance()).toBeNull();
    camera.onKeyDown('KeyL');
    for (const [x, z] of [
      [0, 20],
      [-15, -5],
    ]) {
      camera.update(1 / 60, carAt(x, z, 0));
      expect(camera.focusDistance()).toBeCloseTo(vec3.distance(camera.eye, [x, 0, z]), 9);
    }
    camera.onKeyDown('KeyU');
    expect(camera.focusDistance()).toBeNull();
  });

  it('dragging looks around when unlocked and does nothing when locked', () => {
    const camera = photographer();
    camera.update(0, carAt(0, 0, 0));
    const before = view(camera);
    camera.onMouseDrag(100, 0, 0, 0, 800, 600);
    const after = view(camera);
    // A yaw of Δ at pitch p turns the direction so that cos(angle) = cos²p·cos Δ + sin²p.
    const p = camera.pitch;
    const expected = Math.cos(p) ** 2 * Math.cos(100 * camera.dragSensitivity) + Math.sin(p) ** 2;
    expect(p).toBeCloseTo(Math.atan2(-1.7, 30), 6);
    expect(vec3.dot(forwardOf(after), forwardOf(before))).toBeCloseTo(expected, 5);
    // Eye unchanged: only the head turned.
    expect(vec3.distance(eyeOf(after), eyeOf(before))).toBeLessThan(1e-4);
    camera.onKeyDown('KeyL');
    const locked = view(camera);
    camera.onMouseDrag(50, 50, 0, 0, 800, 600);
    expect(maxDifference(view(camera), locked)).toBe(0);
  });

  it('rejects limits the wrong way round', () => {
    expect(() => new PhotographerCamera({ position: [0, 0, 0], minHeight: 5, maxHeight: 2 })).toThrow(
      'camera: photographer minHeight 5 is above maxHeight 2',
    );
  });
});
