import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { carInputFromNet, netInputFromCar } from '../../src/net/net-input';
import { neutralInput } from '../../src/sim/inputs';

const carInput = fc.record({
  throttle: fc.double({ min: 0, max: 1, noNaN: true }),
  brake: fc.double({ min: 0, max: 1, noNaN: true }),
  steer: fc.double({ min: -1, max: 1, noNaN: true }),
  handbrake: fc.boolean(),
  reset: fc.boolean(),
});

describe('net inputs', () => {
  it('puts pedals on 0–255 and steer on −127…127, stamped with seq and tick', () => {
    expect(
      netInputFromCar({ throttle: 1, brake: 0.5, steer: -1, handbrake: true, reset: false }, 7, 120),
    ).toEqual({ seq: 7, tick: 120, throttle: 255, brake: 128, steer: -127, handbrake: true, reset: false });
    expect(netInputFromCar({ ...neutralInput, steer: 1, reset: true }, 1, 0)).toEqual({
      seq: 1,
      tick: 0,
      throttle: 0,
      brake: 0,
      steer: 127,
      handbrake: false,
      reset: true,
    });
  });

  it('clamps out-of-range values into the bytes', () => {
    const net = netInputFromCar({ throttle: 2, brake: -1, steer: 3, handbrake: false, reset: false }, 1, 1);
    expect([net.throttle, net.brake, net.steer]).toEqual([255, 0, 127]);
  });

  it('reads the bytes back as [0, 1] and [−1, 1]', () => {
    expect(
      carInputFromNet({
        seq: 3,
        tick: 9,
        throttle: 255,
        brake: 51,
        steer: -127,
        handbrake: false,
        reset: true,
      }),
    ).toEqual({ throttle: 1, brake: 0.2, steer: -1, handbrake: false, reset: true });
  });

  it('round-trips to within half a step, flags exactly, and a second trip changes nothing', () => {
    fc.assert(
      fc.property(carInput, (input) => {
        const back = carInputFromNet(netInputFromCar(input, 1, 1));
        expect(Math.abs(back.throttle - input.throttle)).toBeLessThanOrEqual(0.5 / 255 + 1e-12);
        expect(Math.abs(back.brake - input.brake)).toBeLessThanOrEqual(0.5 / 255 + 1e-12);
        expect(Math.abs(back.steer - input.steer)).toBeLessThanOrEqual(0.5 / 127 + 1e-12);
        expect([back.handbrake, back.reset]).toEqual([input.handbrake, input.reset]);
        // What the server applies is what the client predicted with: quantising it again is a no-op.
        expect(carInputFromNet(netInputFromCar(back, 1, 1))).toEqual(back);
      }),
    );
  });
});
