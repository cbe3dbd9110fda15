import type { EmitterCar } from './particle-emitters';

/** What the particles of a frame are made from (the race's state; FrameSetup.effects). */
export interface ParticleInput {
  /** The simulation's clock, seconds: the particles move with it (paused, they hold still). */
  time: number;
  /** The session's seed (the effects' random numbers start from it). */
  seed: number;
  /** How hard it rains, 0–1: the `rain` setting, or the race's `weather.rainStrength`. */
  rain: number;
  playerCarId: number;
  cars: readonly EmitterCar[];
}
