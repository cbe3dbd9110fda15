import { cos, sin } from '../../math/trig';
import type { Vec3 } from '../../race/model';
import { defaultClassicSpec } from '../car-spec';
import type { CarInput } from '../inputs';
import type { CarModel, DrivenCar } from './car-model';
import { spinWheels } from './car-model';
import { type ClassicDynamicState, type ClassicInput, classicStep } from './classic-physics';

/**
 * The book's car model behind the CarModel interface, for the book's clients and protocol: the
 * book's step (classic-physics.ts) runs unchanged on a scratch copy of the position and heading,
 * and the car keeps the new velocities; the contact step then moves it by exactly p + v·dt and
 * θ + ω·dt, the book's own position update, so on open ground the car follows the book step for
 * step. Analog inputs become the book's booleans at one half (the book's model is digital).
 */

/** The book's four booleans from a CarInput (steer −1 is left). */
export function classicInputOf(input: CarInput): ClassicInput {
  return {
    accelerate: input.throttle >= 0.5,
    brake: input.brake >= 0.5,
    steerLeft: input.steer <= -0.5,
    steerRight: input.steer >= 0.5,
  };
}

export const classicCarModel: CarModel = {
  name: 'classic',
  defaultSpec: defaultClassicSpec,
  drive(car: DrivenCar, input: CarInput, _front, _rear, dt: number): void {
    const scratch: ClassicDynamicState = {
      position: [car.position[0], car.position[1], car.position[2]] as Vec3,
      linearVelocity: car.linearVelocity,
      orientation: car.orientation,
      angularVelocity: car.angularVelocity,
    };
    const book = classicInputOf(input);
    classicStep(car.spec, scratch, book, dt);
    car.angularVelocity = scratch.angularVelocity;
    car.steerAngle = book.steerLeft === book.steerRight ? 0 : book.steerLeft ? 0.4 : -0.4;
    const forward =
      car.linearVelocity[0] * sin(car.orientation) + car.linearVelocity[2] * cos(car.orientation);
    spinWheels(car, forward, dt);
  },
};
