import { carFrame } from '@nvmc/core';
import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { carPartMatrices, type WheelHubs } from '../../src/render/car-hierarchy';
import { MatrixStack } from '../../src/render/math/matrix-stack';

const hubs: WheelHubs = [
  [0.78, 0.34, 1.35],
  [-0.78, 0.34, 1.35],
  [0.78, 0.34, -1.3],
  [-0.78, 0.34, -1.3],
];

function place(
  pose: { position: [number, number, number]; yaw: number; steer: number; spin: number },
  animate = true,
) {
  const stack = new MatrixStack();
  const body = mat4.create();
  const wheels = hubs.map(() => mat4.create());
  carPartMatrices(
    stack,
    { frame: carFrame(pose.position, pose.yaw), steerAngle: pose.steer, wheelSpin: pose.spin },
    hubs,
    { animateWheels: animate },
    body,
    wheels,
  );
  return { stack, body, wheels };
}

/** Where a point of the car model (forward +z, left +x) ends up. */
function moved(m: mat4, p: [number, number, number]): vec3 {
  return vec3.transformMat4(vec3.create(), p, m);
}

/** A direction of the car model carried by m (no translation). */
function turned(m: mat4, d: [number, number, number]): vec3 {
  return vec3.sub(vec3.create(), moved(m, d), moved(m, [0, 0, 0]));
}

function expectClose(actual: ArrayLike<number>, expected: number[], digits = 6): void {
  expected.forEach((value, i) => {
    expect(actual[i]).toBeCloseTo(value, digits);
  });
}

describe('the car as a hierarchy on the matrix stack (book 4.4.2 Hierarchies of Frames)', () => {
  it('carries the model with the car frame: model forward (+z) is the car heading, the stack is left as found', () => {
    const yaw = 0.7;
    const { stack, body } = place({ position: [10, 0, -5], yaw, steer: 0, spin: 0 });
    expect(stack.size).toBe(1);
    expectClose(moved(body, [0, 0, 0]), [10, 0, -5]);
    // Book heading: forward = [sin θ, 0, cos θ].
    expectClose(turned(body, [0, 0, 1]), [Math.sin(yaw), 0, Math.cos(yaw)]);
    expectClose(turned(body, [0, 1, 0]), [0, 1, 0]);
  });

  it('puts each wheel at its hub, and with no steer or spin turns it like the body', () => {
    const { body, wheels } = place({ position: [3, 0, 4], yaw: -1.2, steer: 0, spin: 0 });
    hubs.forEach((hub, i) => {
      expectClose(moved(wheels[i], [0, 0, 0]), Array.from(moved(body, [hub[0], hub[1], hub[2]])));
      expectClose(turned(wheels[i], [0, 0, 1]), Array.from(turned(body, [0, 0, 1])));
    });
  });

  it('steers the front wheels only, to the left for a positive angle', () => {
    const steer = 0.4;
    const { wheels } = place({ position: [0, 0, 0], yaw: 0, steer, spin: 0 });
    // Yaw 0 heads along +z with the car's left at +x: a left-steered wheel points between +z and +x.
    for (const front of [0, 1])
      expectClose(turned(wheels[front], [0, 0, 1]), [Math.sin(steer), 0, Math.cos(steer)]);
    for (const rear of [2, 3]) expectClose(turned(wheels[rear], [0, 0, 1]), [0, 0, 1]);
  });

  it('spins every wheel about its axle by the angle rolled: the top of the tyre moves forward', () => {
    const spin = Math.PI / 2;
    const { wheels } = place({ position: [0, 0, 0], yaw: 0, steer: 0.3, spin });
    for (const w of wheels) {
      // The axle (x in the wheel's own space) stays horizontal; a quarter turn takes "up" to "forward".
      expect(turned(w, [1, 0, 0])[1]).toBeCloseTo(0, 6);
      expect(turned(w, [0, 1, 0])[1]).toBeCloseTo(0, 6);
    }
    expectClose(turned(wheels[2], [0, 1, 0]), [0, 0, 1]);
  });

  it('keeps the wheels fixed to the body when the hierarchy is switched off (chapter 3)', () => {
    const { body, wheels } = place({ position: [1, 0, 2], yaw: 0.5, steer: 0.4, spin: 1 }, false);
    for (const w of wheels) expectClose(turned(w, [0, 0, 1]), Array.from(turned(body, [0, 0, 1])));
  });
});
