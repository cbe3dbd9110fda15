import {
  type CarInput,
  type DrivingKeys,
  type GamepadReading,
  gamepadInput,
  KeyRamp,
  neutralInput,
} from '@nvmc/core';

/** Gamepad travel below which the pad counts as untouched, and the keys drive instead. */
const gamepadActiveThreshold = 0.05;

function gamepadInUse(input: CarInput): boolean {
  return (
    input.throttle > gamepadActiveThreshold ||
    input.brake > gamepadActiveThreshold ||
    Math.abs(input.steer) > gamepadActiveThreshold ||
    input.handbrake ||
    input.reset
  );
}

function mergeKeys(a: DrivingKeys, b: DrivingKeys): DrivingKeys {
  return {
    accelerate: a.accelerate || b.accelerate,
    brake: a.brake || b.brake,
    left: a.left || b.left,
    right: a.right || b.right,
    handbrake: a.handbrake || b.handbrake,
    reset: a.reset || b.reset,
  };
}

export interface PlayerInputSources {
  /** Keys held on the keyboard. */
  keys(): DrivingKeys;
  /** Controls held on the touch screen (none without one). */
  touch?(): DrivingKeys;
  /** The gamepad now, or null. */
  gamepad?(): GamepadReading | null;
  /**
   * The autopilot (the core's bot driving the player's car). While it is on, its decision takes the
   * devices' place: the car gets it through the same path as the keys.
   */
  autopilot?: { readonly on: boolean; decide(): CarInput };
}

/**
 * The player's car input from every device, once a frame: keyboard and touch buttons ramp smoothly
 * through `KeyRamp` (a tap steers a little, a hold goes to full lock), a gamepad in use drives with its
 * analog stick and triggers instead.
 */
export class PlayerInput {
  private readonly ramp = new KeyRamp();
  private current: CarInput = { ...neutralInput };

  constructor(private readonly sources: PlayerInputSources) {}

  /** Advances the key ramps by dt seconds of real time and returns the input to drive with. */
  update(dtSeconds: number): CarInput {
    const keys = this.sources.touch
      ? mergeKeys(this.sources.keys(), this.sources.touch())
      : this.sources.keys();
    const ramped = this.ramp.update(keys, Math.max(0, Math.min(dtSeconds, 0.25)));
    if (this.autopiloted) {
      this.current = { ...this.sources.autopilot!.decide() };
      return this.input();
    }
    const pad = this.sources.gamepad?.() ?? null;
    const padInput = pad ? gamepadInput(pad) : null;
    this.current = padInput && gamepadInUse(padInput) ? padInput : ramped;
    return this.input();
  }

  /** True while the autopilot drives (its source gives an input). */
  get autopiloted(): boolean {
    return this.sources.autopilot?.on ?? false;
  }

  /** The input of the last update. */
  input(): CarInput {
    return { ...this.current };
  }

  /** Back to rest (the window lost focus). */
  release(): void {
    this.ramp.release();
    this.current = { ...neutralInput };
  }
}
