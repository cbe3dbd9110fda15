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

// Issue 18 item 9: a pack of eight bots of the client's local race's skills (0.9, spread 0.35 below it)
// finishes three laps with the default DNF timeout (30 s after the winner) on both shipped races. Before,
// bots side by side leaned on each other for seconds until one was pushed off the road, and a car stuck
// off the road tried to reverse out twice before it asked for a reset: some lost more than the timeout.
// Each race runs once (8 × 3 laps is ~9000 ticks); its standings serve both checks.
const packSkills = Array.from({ length: 8 }, (_, k) => 0.9 - (0.35 * k) / 7);
describe.each(['city', 'countryside'])('a pack of eight bots on %s', (id) => {
  it.each([1, 2, 3])(
    'seed %i: all finish three laps within the default DNF timeout, skill orders lap times',
    (seed) => {
      const world = new World({ race: shippedRace(id), seed, laps: 3 });
      expect(world.dnfTimeoutTicks).toBe(30 * TICK_RATE);
      for (const [k, skill] of packSkills.entries()) world.addCar({ id: k + 1, bot: { skill } });
      while (world.raceStatus().phase !== 'finished' && world.tick < 60 * 60 * 6) world.step();
      const standings = world.raceStatus().standings;
      expect(standings.filter((s) => s.dnf).map((s) => s.carId)).toEqual([]);
      expect(standings.every((s) => s.finished && s.lap === 3)).toBe(true);
      // Skill still tells: the strongest bot's best lap beats the weakest's, and the stronger half's
      // best laps are faster on average than the weaker half's (an incident can spoil one bot's laps).
      const bestLap = (carId: number) => standings.find((s) => s.carId === carId)!.bestLapTicks;
      const mean = (carIds: number[]) => carIds.reduce((sum, c) => sum + bestLap(c), 0) / carIds.length;
      expect(bestLap(1)).toBeLessThan(bestLap(8));
      expect(mean([1, 2, 3, 4])).toBeLessThan(mean([5, 6, 7, 8]));
    },
  );
});

// The default race as the client sets it up when the page opens (url-params.ts defaults: city, seed 1,
// 3 bots, top skill 0.9; local-session.ts spreads the bots' skills 0.35 below it, 3 s countdown;
// main.ts's autopilot, seeded with the race's seed, drives the player's car once the race is on, as in
// the attract mode and the speedometer's e2e test). A pass shifted off the line used to be checked only
// at the point steered to, so a car abreast of another ran into the first tunnel's mouth ~7 s in (65 →
// 1 km/h); now the shift stays inside the free room of every point ahead (free-room.ts).
describe("the default race's start", () => {
  it('for 15 s of racing: no car touches a wall, none falls under 20 km/h after its first 3 s', () => {
    const race = shippedRace('city');
    const countdownTicks = 3 * TICK_RATE;
    const world = new World({ race, seed: 1, laps: 3, countdownTicks });
    world.addCar({ id: 0, name: 'You' });
    for (const k of [0, 1, 2]) world.addCar({ id: k + 1, bot: { skill: 0.9 - (0.35 * k) / 2 } });
    const autopilot = new Autopilot(race, { seed: 1 });
    const slowest = new Map<number, number>();
    while (world.tick < countdownTicks + 15 * TICK_RATE) {
      const racing = world.raceStatus().phase === 'racing';
      world.setInput(0, racing ? autopilot.input(world.car(0)!, world.cars()) : neutralInput);
      world.step();
      if (world.tick < countdownTicks + 3 * TICK_RATE) continue;
      for (const car of world.cars())
        slowest.set(car.id, Math.min(slowest.get(car.id) ?? Number.POSITIVE_INFINITY, car.speed * 3.6));
    }
    for (const car of world.cars()) {
      expect(car.wallContactTicks, `car ${car.id}'s ticks against a wall`).toBe(0);
      expect(slowest.get(car.id), `car ${car.id}'s lowest speed, km/h`).toBeGreaterThan(20);
      // Through the first tunnel (centreline points 12–18 of the city) and beyond.
      expect(car.trackDistance, `car ${car.id}'s distance along the lap, m`).toBeGreaterThan(200);
    }
  });
});
