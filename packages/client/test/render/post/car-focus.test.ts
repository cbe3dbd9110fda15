import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { bodyHeight, carFocusDistance } from '../../../src/render/post/car-focus';

describe('depth of field focused on the player’s car (book 10.1.2)', () => {
  const car = mat4.fromTranslation(mat4.create(), [10, 0, -30]);

  it('is the depth of the car’s middle along the view axis, whatever the camera', () => {
    // A chase camera 8 m behind and 3 m above a car 30 m down −z, looking along −z.
    const chase = mat4.lookAt(mat4.create(), [10, 3, -22], [10, 3, -40], [0, 1, 0]);
    expect(carFocusDistance(chase, car)).toBeCloseTo(8, 5);
    // From the side, 5 m off its flank and 2 m up, looking at a point 4 m beside the car: the depth, not
    // the distance (the pixel's distance in the depth-of-field pass is a depth too).
    const side = mat4.lookAt(mat4.create(), [15, 2, -30], [10, 2, -34], [0, 1, 0]);
    const eyeToCar = [10 - 15, bodyHeight - 2, -30 + 30];
    const axis = [-5, 0, -4].map((c) => c / Math.hypot(5, 4));
    const depth = eyeToCar[0] * axis[0] + eyeToCar[1] * axis[1] + eyeToCar[2] * axis[2];
    expect(carFocusDistance(side, car)).toBeCloseTo(depth, 5);
    // The car's up axis carries the body's middle: a car tipped up on its tail (up along +z, towards
    // the chase camera) has its middle 0.6 m nearer.
    const tipped = mat4.rotateX(mat4.create(), car, Math.PI / 2);
    expect(carFocusDistance(chase, tipped)).toBeCloseTo(8 - bodyHeight, 5);
  });

  it('falls back on the setting when the car is at the eye or behind it', () => {
    const driver = mat4.lookAt(mat4.create(), [10, 0.6, -30], [10, 0.6, -40], [0, 1, 0]);
    expect(carFocusDistance(driver, car)).toBeNull();
    const ahead = mat4.lookAt(mat4.create(), [10, 3, -40], [10, 3, -60], [0, 1, 0]);
    expect(carFocusDistance(ahead, car)).toBeNull();
  });
});
