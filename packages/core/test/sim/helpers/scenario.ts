import { nextFloat, seedRandom } from '../../../src/random/prng';
import type { CarInput } from '../../../src/sim/inputs';
import { World } from '../../../src/sim/world';
import { ovalRace } from './races';

/**
 * The determinism scenario: three bots of different skills and one car driven by a seeded stream
 * of random inputs on the oval (trees, a building, a tunnel: contacts happen), for `ticks` ticks.
 * Shared by the in-process test and the child process it spawns.
 */
export function scenarioWorld(seed = 7, race = ovalRace()): World {
  const world = new World({ race, seed, laps: 50, countdownTicks: 60 });
  world.addCar({ id: 0 });
  world.addCar({ id: 1, bot: { skill: 1 } });
  world.addCar({ id: 2, bot: { skill: 0.6 } });
  world.addCar({ id: 3, bot: { skill: 0.2 } });
  return world;
}

/** The seeded input of the scripted car at a tick: a new random input every 20 ticks. */
export function scriptedInput(seed: number, tick: number): CarInput {
  const random = seedRandom(seed, Math.floor(tick / 20));
  return {
    throttle: nextFloat(random),
    brake: nextFloat(random) < 0.2 ? nextFloat(random) : 0,
    steer: nextFloat(random) * 2 - 1,
    handbrake: nextFloat(random) < 0.05,
    reset: nextFloat(random) < 0.01,
  };
}

/** Steps `world` from its tick up to `until`, returning the hash every `every` ticks. */
export function runScenario(world: World, until: number, every = 1000, seed = 7): string[] {
  const hashes: string[] = [];
  while (world.tick < until) {
    world.setInput(0, scriptedInput(seed, world.tick));
    world.step();
    if (world.tick % every === 0) hashes.push(world.hash());
  }
  return hashes;
}
