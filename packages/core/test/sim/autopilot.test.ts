import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseRace } from '../../src/race/parse-race';
import { Autopilot } from '../../src/sim/bots/autopilot';
import { neutralInput } from '../../src/sim/inputs';
import { TICK_RATE, World } from '../../src/sim/world';

function shippedRace(id: string) {
  const file = fileURLToPath(new URL(`../../../../races/${id}.json`, import.meta.url));
  return parseRace(readFileSync(file, 'utf8')).race;
}

/** A one-lap race of the player's car alone, its input set each tick by `drive` (as a client would). */
function onePlayerLap(drive: (world: World) => void) {
  const world = new World({ race: shippedRace('city'), seed: 3, laps: 1 });
  world.addCar({ id: 0, name: 'You' });
  while (world.raceStatus().phase !== 'finished' && world.tick < 4 * 60 * TICK_RATE) {
    drive(world);
    world.step();
  }
  return world;
}

describe('the autopilot', () => {
  it('drives a car the world does not drive through its input, as the keys do: it finishes a lap', () => {
    const race = shippedRace('city');
    const world = new World({ race, seed: 3, laps: 1 });
    world.addCar({ id: 0, name: 'You' });
    const autopilot = new Autopilot(race);
    while (world.raceStatus().phase !== 'finished' && world.tick < 4 * 60 * TICK_RATE) {
      const car = world.car(0)!;
      world.setInput(0, autopilot.input(car, world.cars()));
      world.step();
    }
    const player = world.car(0)!;
    expect(player.bot).toBeNull();
    expect(player.finishTick).toBeGreaterThan(0);
    expect(player.lapTicks).toHaveLength(1);
    // A lap of the city at racing speed: well under two minutes.
    expect(player.lapTicks[0]).toBeLessThan(120 * TICK_RATE);
  });

  it('is deterministic: the same race with the same seed gives the same world', () => {
    const race = shippedRace('city');
    const run = () => {
      const autopilot = new Autopilot(race, { seed: 5 });
      const world = onePlayerLap((w) => w.setInput(0, autopilot.input(w.car(0)!, w.cars())));
      return world.hash();
    };
    expect(run()).toBe(run());
  });

  it('without it, a car with no input does not finish', () => {
    const world = onePlayerLap((w) => w.setInput(0, neutralInput));
    expect(world.car(0)!.finishTick).toBe(-1);
  });
});
