import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseRace } from '../../src/race/parse-race';
import { TICK_RATE, World } from '../../src/sim/world';

function shippedRace(id: string) {
  const file = fileURLToPath(new URL(`../../../../races/${id}.json`, import.meta.url));
  return parseRace(readFileSync(file, 'utf8')).race;
}

/** Runs a race of bots to the end; returns the world and each car's longest stop while racing (ticks). */
function raceBots(id: string, skills: number[], laps: number) {
  // Every car must finish: the DNF timeout is long (two minutes after the winner), not the
  // default thirty seconds, which a bot that lost time in a pile-up may miss.
  const world = new World({ race: shippedRace(id), seed: 11, laps, dnfTimeoutTicks: 120 * TICK_RATE });
  for (const [id, skill] of skills.entries()) world.addCar({ id, bot: { skill } });
  const still = skills.map(() => 0);
  const longestStop = skills.map(() => 0);
  while (world.raceStatus().phase !== 'finished' && world.tick < 60 * 60 * 6) {
    world.step();
    world.cars().forEach((car, k) => {
      const racing = world.tick > world.countdownTicks && car.finishTick < 0;
      still[k] = racing && car.speed < 1 ? still[k] + 1 : 0;
      longestStop[k] = Math.max(longestStop[k], still[k]);
    });
  }
  return { world, longestStop };
}

describe.each(['city', 'countryside'])('bots on the shipped race %s', (id) => {
  it('8 skill-1 bots finish 3 laps, none stuck for more than 5 s', () => {
    const { world, longestStop } = raceBots(id, new Array(8).fill(1), 3);
    const status = world.raceStatus();
    expect(status.phase).toBe('finished');
    expect(status.standings.map((s) => [s.lap, s.finished, s.dnf])).toEqual(
      new Array(8).fill([3, true, false]),
    );
    expect(new Set(status.standings.map((s) => s.rank)).size).toBe(8);
    expect(Math.max(...longestStop)).toBeLessThanOrEqual(5 * TICK_RATE);
    for (const car of world.cars()) expect(car.position.every(Number.isFinite)).toBe(true);
  });

  it('a lone skill-1 bot laps without touching a wall; skill 0.3 is measurably slower', () => {
    const fast = raceBots(id, [1], 2).world.car(0)!;
    expect(fast.lap).toBe(2);
    expect(fast.wallContactTicks).toBe(0);
    expect(fast.resets).toBe(0);
    const slow = raceBots(id, [0.3], 1).world.car(0)!;
    expect(slow.lap).toBe(1);
    // More than 5 % slower over a lap (the flying lap of the fast bot against the slow bot's first).
    expect(slow.lapTicks[0]).toBeGreaterThan(fast.lapTicks[0] * 1.05);
    expect(slow.lapTicks[0]).toBeGreaterThan(fast.lapTicks[1] * 1.05);
  });
});
