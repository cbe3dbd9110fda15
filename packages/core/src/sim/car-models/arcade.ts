import { atan2 } from '../../math/arctangent';
import { cos as cosine, sin as sine } from '../../math/trig';
import { defaultArcadeSpec, yawInertia } from '../car-spec';
import type { CarInput } from '../inputs';
import type { CarModel, DrivenCar, WheelSurface } from './car-model';
import { clampMotion, spinWheels } from './car-model';

/**
 * The game's default car: a top-down bicycle model (one front and one rear axle on the car's
 * centreline). Each axle's tyres push sideways against their slip angle, linearly up to the grip
 * limit μ·N and flat beyond it, which is where the car drifts; the rear axle also carries the drive
 * and shares its grip with it (friction circle), so too much throttle in a corner slides the tail.
 * Engine force falls linearly to zero at `engineCutoffSpeed`; air drag ∝ v², rolling drag ∝ v,
 * both scaled by the surface (grass grips less and drags more). Forces are summed in the world
 * frame and integrated with the tick (semi-implicit Euler; the contact step moves the car).
 */

const GRAVITY = 9.81;
/** Below this speed the slip angle is measured against it, so standing still is not a singularity. */
const SLIP_REFERENCE_SPEED = 4;
/** Under this forward speed, the brake pedal with no throttle selects reverse. */
const REVERSE_SELECT_SPEED = 1;

function approach(current: number, target: number, step: number): number {
  return current < target ? Math.min(target, current + step) : Math.max(target, current - step);
}

function clampAbs(value: number, limit: number): number {
  return value > limit ? limit : Math.max(value, -limit);
}

export const arcadeCarModel: CarModel = {
  name: 'arcade',
  defaultSpec: defaultArcadeSpec,
  drive(car: DrivenCar, input: CarInput, front: WheelSurface, rear: WheelSurface, dt: number): void {
    const s = car.spec;
    const sin = sine(car.orientation);
    const cos = cosine(car.orientation);
    // Forward f = (sin θ, cos θ) and left l = up × f = (cos θ, −sin θ) on the ground.
    const v = car.linearVelocity;
    const u = v[0] * sin + v[2] * cos;
    const w = v[0] * cos - v[2] * sin;
    const omega = car.angularVelocity;

    // Steering: the lock shrinks with speed; the wheels turn towards the request at steerRate.
    const lock = s.maxSteerAngle / (1 + Math.abs(u) / s.steerFalloffSpeed);
    const requested = -input.steer * lock;
    const delta = clampAbs(approach(car.steerAngle, requested, s.steerRate * dt), lock);
    car.steerAngle = delta;
    const cosDelta = cosine(delta);
    const sinDelta = sine(delta);

    const a = s.centreToFrontAxle;
    const b = s.centreToRearAxle;
    const wheelbase = a + b;
    const m = s.mass;
    const loadFront = (m * GRAVITY * b) / wheelbase;
    const loadRear = (m * GRAVITY * a) / wheelbase;
    const massFront = (m * b) / wheelbase;
    const massRear = (m * a) / wheelbase;
    const gripFront = s.tyreGrip * front.grip * loadFront;
    const gripRear = s.tyreGrip * rear.grip * (input.handbrake ? s.handbrakeGrip : 1) * loadRear;

    // Axle velocities in the car frame; the front one turned into the wheel's frame.
    const wFront = w + omega * a;
    const wRear = w - omega * b;
    const uWheel = u * cosDelta + wFront * sinDelta;
    const wWheel = -u * sinDelta + wFront * cosDelta;
    const slipFront = atan2(wWheel, Math.max(Math.abs(uWheel), SLIP_REFERENCE_SPEED));
    const slipRear = atan2(wRear, Math.max(Math.abs(u), SLIP_REFERENCE_SPEED));
    // Linear up to the grip limit, and never more than stops the axle's sideways motion in one tick.
    let lateralFront = clampAbs(-s.corneringStiffnessFront * loadFront * slipFront, gripFront);
    lateralFront = clampAbs(lateralFront, (massFront * Math.abs(wWheel)) / dt);
    let lateralRear = clampAbs(-s.corneringStiffnessRear * loadRear * slipRear, gripRear);
    lateralRear = clampAbs(lateralRear, (massRear * Math.abs(wRear)) / dt);

    // Drive and brakes along the heading.
    let drive = 0;
    let braking = input.handbrake ? s.handbrakeForce : 0;
    if (input.brake > 0 && input.throttle === 0 && u < REVERSE_SELECT_SPEED) {
      drive = -input.brake * s.reverseForce * Math.max(0, 1 + Math.min(0, u) / s.reverseTopSpeed);
    } else {
      drive = input.throttle * s.engineForce * Math.min(1, Math.max(0, 1 - u / s.engineCutoffSpeed));
      braking += input.brake * s.brakeForce;
    }
    // The rear tyres share their grip between drive and cornering (friction circle).
    drive = clampAbs(drive, gripRear);
    const rearTotal = Math.hypot(drive, lateralRear);
    if (rearTotal > gripRear) {
      const k = gripRear / rearTotal;
      drive *= k;
      lateralRear *= k;
    }
    // Brakes oppose the motion and stop the car, never push it backwards.
    const brakeForce = -Math.sign(u) * Math.min(braking, gripFront + gripRear, (m * Math.abs(u)) / dt);

    const along = drive + brakeForce - lateralFront * sinDelta;
    const across = lateralFront * cosDelta + lateralRear;
    const torque = a * lateralFront * cosDelta - b * lateralRear;

    const speed = Math.hypot(v[0], v[2]);
    const rolling = (s.rollingDrag * (front.rollingDrag + rear.rollingDrag)) / 2;
    const drag = s.airDrag * speed + rolling;
    const forceX = along * sin + across * cos - drag * v[0];
    const forceZ = along * cos - across * sin - drag * v[2];
    v[0] += (forceX / m) * dt;
    v[2] += (forceZ / m) * dt;
    car.angularVelocity = omega + (torque / yawInertia(s)) * dt;
    clampMotion(car);
    spinWheels(car, u, dt);
  },
};
