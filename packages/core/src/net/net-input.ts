import type { CarInput } from '../sim/inputs';
import type { NetInput } from './messages';
import { dequantiseSigned, dequantiseUnit, quantiseSigned, quantiseUnit } from './quantise';

/**
 * A car's input as it travels in protocol v2 (pedals to bytes, steer to −127…127), stamped with the
 * sender's sequence number and the tick it is meant for. The one place this is written: the client
 * predicts with what the server will apply, so both sides must quantise the same way.
 */
export function netInputFromCar(input: CarInput, seq: number, tick: number): NetInput {
  return {
    seq,
    tick,
    throttle: quantiseUnit(input.throttle),
    brake: quantiseUnit(input.brake),
    steer: quantiseSigned(input.steer),
    handbrake: input.handbrake,
    reset: input.reset,
  };
}

/** A v2 input back to the World's input (bytes back to [0, 1] and [−1, 1]). */
export function carInputFromNet(input: NetInput): CarInput {
  return {
    throttle: dequantiseUnit(input.throttle),
    brake: dequantiseUnit(input.brake),
    steer: dequantiseSigned(input.steer),
    handbrake: input.handbrake,
    reset: input.reset,
  };
}
