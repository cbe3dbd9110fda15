import type { DrivingKeys, GamepadReading } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { readGamepad } from '../../src/input/gamepad';
import { noKeys } from '../../src/input/keyboard';
import { PlayerInput } from '../../src/input/player-input';

function pad(steer: number, throttle: number): GamepadReading {
  const buttons = Array.from({ length: 16 }, () => ({ value: 0, pressed: false }));
  buttons[7] = { value: throttle, pressed: throttle > 0 };
  return { axes: [steer, 0, 0, 0], buttons };
}

describe('player input', () => {
  it('ramps keys smoothly instead of slamming the pedal and the wheel', () => {
    let keys: DrivingKeys = { ...noKeys, accelerate: true, left: true };
    const input = new PlayerInput({ keys: () => keys });
    const first = input.update(0.1);
    expect(first.throttle).toBeCloseTo(0.5, 9);
    expect(first.steer).toBeCloseTo(-0.3, 9);
    for (let i = 0; i < 10; i++) input.update(0.1);
    expect(input.input()).toMatchObject({ throttle: 1, steer: -1 });
    keys = { ...noKeys };
    const released = input.update(0.05);
    expect(released.throttle).toBeCloseTo(0.6, 9);
    expect(released.steer).toBeCloseTo(-0.7, 9);
    input.release();
    expect(input.input()).toMatchObject({ throttle: 0, steer: 0 });
  });

  it('drives with the autopilot while it is on, in place of the keys, and with the keys again once off', () => {
    const autopilot = {
      on: true,
      decide: () => ({ throttle: 0.8, brake: 0, steer: 0.25, handbrake: false, reset: false }),
    };
    const input = new PlayerInput({ keys: () => ({ ...noKeys, brake: true }), autopilot });
    expect(input.autopiloted).toBe(true);
    expect(input.update(0.1)).toMatchObject({ throttle: 0.8, brake: 0, steer: 0.25 });
    autopilot.on = false;
    expect(input.autopiloted).toBe(false);
    for (let i = 0; i < 10; i++) input.update(0.1);
    expect(input.input()).toMatchObject({ throttle: 0, brake: 1, steer: 0 });
  });

  it('merges the touch buttons with the keyboard', () => {
    const input = new PlayerInput({
      keys: () => ({ ...noKeys, accelerate: true }),
      touch: () => ({ ...noKeys, right: true }),
    });
    for (let i = 0; i < 10; i++) input.update(0.1);
    expect(input.input()).toMatchObject({ throttle: 1, steer: 1 });
  });

  it('drives with a gamepad in use (analog steer), and with the keys when the pad rests', () => {
    let reading: GamepadReading | null = pad(0.56, 0.75);
    const input = new PlayerInput({ keys: () => ({ ...noKeys, brake: true }), gamepad: () => reading });
    const padDriven = input.update(0.1);
    expect(padDriven.throttle).toBe(0.75);
    expect(padDriven.steer).toBeCloseTo(0.5, 9);
    expect(padDriven.brake).toBe(0);
    reading = pad(0.01, 0);
    expect(input.update(0.1).brake).toBeGreaterThan(0);
    reading = null;
    expect(input.update(0.1).brake).toBeGreaterThan(0);
  });

  it('reads the first connected gamepad, standard mapping first', () => {
    const gamepad = (mapping: string, connected: boolean, axis: number) =>
      ({ mapping, connected, axes: [axis], buttons: [{ value: 1, pressed: true }] }) as unknown as Gamepad;
    expect(readGamepad({})).toBeNull();
    expect(readGamepad({ getGamepads: () => [null] })).toBeNull();
    const reading = readGamepad({
      getGamepads: () => [
        gamepad('', true, 0.1),
        gamepad('standard', false, 0.2),
        gamepad('standard', true, 0.3),
      ],
    });
    expect(reading).toEqual({ axes: [0.3], buttons: [{ value: 1, pressed: true }] });
  });
});
