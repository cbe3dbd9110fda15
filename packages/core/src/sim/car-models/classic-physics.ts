import { cos as cosine, sin as sine } from '../../math/trig';
import type { Vec3 } from '../../race/model';

/**
 * The book's car model, exactly (shared/formats/book-race-format.md, "The classic car model"):
 * a point mass pushed along its heading, with linear friction, turned at a constant rate.
 * The velocity is not tied to the heading, so the car slides; top speed = forwardForce / linearFriction.
 */

/** The book's `PhysicsStaticState`. */
export interface ClassicStaticState {
  mass: number;
  forwardForce: number;
  backwardForce: number;
  linearFriction: number;
  steerAcceleration: number;
}

/** The book's `PhysicsDynamicState` without the frame (derived: see `carFrame`). */
export interface ClassicDynamicState {
  position: Vec3;
  linearVelocity: Vec3;
  /** Yaw θ; forward is [sin θ, 0, cos θ]. */
  orientation: number;
  angularVelocity: number;
}

/** The book's four input booleans. */
export interface ClassicInput {
  accelerate: boolean;
  brake: boolean;
  steerLeft: boolean;
  steerRight: boolean;
}

export const bookStaticState: Readonly<ClassicStaticState> = {
  mass: 1,
  forwardForce: 20,
  backwardForce: 20,
  linearFriction: 1,
  steerAcceleration: 5,
};

/** One step of length dt, in place: velocity first, then position with the new velocity. */
export function classicStep(
  spec: ClassicStaticState,
  state: ClassicDynamicState,
  input: ClassicInput,
  dt: number,
): void {
  const force = (input.accelerate ? spec.forwardForce : 0) - (input.brake ? spec.backwardForce : 0);
  const sin = sine(state.orientation);
  const cos = cosine(state.orientation);
  const v = state.linearVelocity;
  const ax = (force * sin - spec.linearFriction * v[0]) / spec.mass;
  const ay = (0 - spec.linearFriction * v[1]) / spec.mass;
  const az = (force * cos - spec.linearFriction * v[2]) / spec.mass;
  v[0] += ax * dt;
  v[1] += ay * dt;
  v[2] += az * dt;
  const p = state.position;
  p[0] += v[0] * dt;
  p[1] += v[1] * dt;
  p[2] += v[2] * dt;
  state.angularVelocity =
    (input.steerLeft ? spec.steerAcceleration : 0) - (input.steerRight ? spec.steerAcceleration : 0);
  state.orientation += state.angularVelocity * dt;
}

/**
 * The book's car frame: a 4×4 column-major matrix whose columns are −x, y, −z and the position,
 * with z = [sin θ, 0, cos θ] and x = [0, 1, 0] × z.
 */
export function carFrame(position: Vec3, orientation: number, out: number[] = new Array(16)): number[] {
  const zx = sine(orientation);
  const zz = cosine(orientation);
  // x = [0,1,0] × [zx, 0, zz] = [zz, 0, −zx]
  const xx = zz;
  const xz = -zx;
  out[0] = -xx;
  out[1] = 0;
  out[2] = -xz;
  out[3] = 0;
  out[4] = 0;
  out[5] = 1;
  out[6] = 0;
  out[7] = 0;
  out[8] = -zx;
  out[9] = 0;
  out[10] = -zz;
  out[11] = 0;
  out[12] = position[0];
  out[13] = position[1];
  out[14] = position[2];
  out[15] = 1;
  return out;
}
