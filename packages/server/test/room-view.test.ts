import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { type CarInput, netCarState, parseRace, type Race, World } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { RoomView } from '../src/bots/room-view';
import { racesDir } from '../src/paths';

const CARS = 8;
const TICKS = 1800;
const SNAPSHOT_EVERY = 3;
const LEAD = 2;
const skillOf = (id: number) => 0.6 + 0.05 * id;

interface Outcome {
  gates: number;
  wallTicks: number;
  carTicks: number;
}

function outcome(world: World): Outcome {
  const cars = world.cars();
  return {
    gates: cars.reduce((sum, c) => sum + c.gatesPassed, 0),
    wallTicks: cars.reduce((sum, c) => sum + c.wallContactTicks, 0),
    carTicks: cars.reduce((sum, c) => sum + c.carContactTicks, 0),
  };
}

/** The core's bots driving in the authoritative World itself: the reference. */
function coreBots(race: Race, seed = 3): Outcome {
  const world = new World({ race, seed, laps: 5, countdownTicks: 30 });
  for (let id = 0; id < CARS; id++) world.addCar({ id, bot: { skill: skillOf(id) } });
  for (let t = 0; t < TICKS; t++) world.step();
  return outcome(world);
}

/**
 * The same cars driven through a RoomView as bot clients do, without sockets: a snapshot every
 * third tick, inputs stamped LEAD ticks ahead, applied by the authoritative World at their tick.
 */
function viewBots(race: Race, lead = LEAD, plan = SNAPSHOT_EVERY, seed = 3): Outcome {
  const world = new World({ race, seed, laps: 5, countdownTicks: 30 });
  const view = new RoomView(race, 'arcade', 5, seed);
  for (let id = 0; id < CARS; id++) {
    world.addCar({ id });
    view.drive(id, skillOf(id));
  }
  const queued = new Map<number, Map<number, CarInput>>();
  for (let t = 0; t < TICKS; t++) {
    for (const [id, input] of queued.get(world.tick) ?? []) world.setInput(id, input);
    queued.delete(world.tick);
    world.step();
    if (world.tick % SNAPSHOT_EVERY !== 0) continue;
    const { phase, countdownTicksLeft } = world.racePhase();
    view.update(
      {
        tick: world.tick,
        status: { phase, countdownTicks: countdownTicksLeft },
        cars: world.cars().map((car) => netCarState(car, 0)),
      },
      lead,
      plan,
    );
    for (let k = 0; k < SNAPSHOT_EVERY; k++) {
      const tick = world.tick + LEAD + k;
      const inputs = new Map<number, CarInput>();
      for (let id = 0; id < CARS; id++) {
        const input = view.inputAt(id, tick);
        if (input) inputs.set(id, input);
      }
      queued.set(tick, inputs);
    }
  }
  return outcome(world);
}

/** Sums over seeds: one race is chaotic (a single crash makes many contact ticks), several are not. */
function overSeeds(drive: (seed: number) => Outcome): Outcome {
  const total = { gates: 0, wallTicks: 0, carTicks: 0 };
  for (let seed = 1; seed <= 4; seed++) {
    const one = drive(seed);
    total.gates += one.gates;
    total.wallTicks += one.wallTicks;
    total.carTicks += one.carTicks;
  }
  return total;
}

describe('room view (how bot clients decide)', () => {
  it('drives cars through the network loop about as well as the core bots drive them in the World', () => {
    const { race } = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'));
    const reference = overSeeds((seed) => coreBots(race, seed));
    const predicted = overSeeds((seed) => viewBots(race, LEAD, SNAPSHOT_EVERY, seed));
    // What bot clients did before: decide once from the snapshot itself, hold it three ticks.
    const stale = overSeeds((seed) => viewBots(race, 0, 1, seed));
    expect(reference.gates).toBeGreaterThan(4 * CARS * 5);
    expect(predicted.gates).toBeGreaterThanOrEqual(0.93 * reference.gates);
    // Walls: since the core's driver keeps a pass inside the free room of every point ahead (issue 18,
    // core bots/free-room.ts), bots of every kind seldom touch one (city, seeds 1–4: stale 0 ticks,
    // predicted 85, core 233, against 2073, 925 and 371 before), so "30 % fewer than stale" compared
    // noise with zero. The bound is absolute instead: under 0.5 % of the cars' ticks (it was 1.6 %).
    expect(predicted.wallTicks).toBeLessThanOrEqual(0.005 * CARS * TICKS * 4);
    expect(predicted.wallTicks).toBeLessThanOrEqual(3 * reference.wallTicks);
    expect(predicted.carTicks).toBeLessThanOrEqual(0.9 * stale.carTicks);
  });
});
