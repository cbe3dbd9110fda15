import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Autopilot, type CarState, parseRace } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import {
  type GhostLap,
  ghostFormat,
  ghostPoseAt,
  readGhostFile,
  writeGhostFile,
} from '../../src/ghost/ghost-lap';
import { bestGhost, ghostKey, keepIfBest } from '../../src/ghost/ghost-store';
import { LapRecorder } from '../../src/ghost/lap-recorder';
import { LocalSession } from '../../src/session/local-session';

const race = parseRace(
  readFileSync(fileURLToPath(new URL('../../../../races/city.json', import.meta.url)), 'utf8'),
).race;
const raceKey = { raceId: 'r1', raceName: 'city', carModel: 'arcade' };

function lap(lapTicks: number, samples: number[]): GhostLap {
  return { format: ghostFormat, ...raceKey, lapTicks, samples };
}

function memoryStorage(): Pick<Storage, 'getItem' | 'setItem'> & { items: Map<string, string> } {
  const items = new Map<string, string>();
  return {
    items,
    getItem: (key) => items.get(key) ?? null,
    setItem: (key, value) => void items.set(key, value),
  };
}

/** Races the player's car on autopilot, one frame every `ticksPerFrame` ticks, through `laps` laps. */
function raceLaps(laps: number, ticksPerFrame: number) {
  const session = new LocalSession({ race, bots: 0, laps: laps + 1, countdownTicks: 60 });
  const pilot = new Autopilot(race, { seed: 3 });
  // Given more than the race's key (as ghosts.ts gives its session's), it keeps only the key.
  const keyWithSession = { ...raceKey, session };
  const recorder = new LapRecorder(keyWithSession);
  const recorded: GhostLap[] = [];
  /** The player's pose at every tick, by tick. */
  const truth = new Map<number, CarState>();
  while (session.playerCar.lapTicks.length < laps) {
    for (let k = 0; k < ticksPerFrame; k++) {
      session.setInput(pilot.input(session.playerCar, session.cars()));
      session.step();
      truth.set(session.tick, structuredClone(session.playerCar));
    }
    const done = recorder.sample(session.playerCar, session.tick);
    if (done) recorded.push(done);
  }
  return { session, recorded, truth };
}

describe('a ghost lap', () => {
  it('interpolates between its samples, the heading the short way round', () => {
    const ghost = lap(20, [-2, 0, 0, 3.1, 10, 10, 0, -3.1, 30, 30, 0, 0]);
    expect(ghostPoseAt(ghost, -3)).toBeNull();
    expect(ghostPoseAt(ghost, 21)).toBeNull();
    expect(ghostPoseAt(ghost, 10)).toEqual({ x: 10, z: 0, yaw: -3.1 });
    const between = ghostPoseAt(ghost, 4)!;
    expect(between.x).toBeCloseTo(5, 10);
    // From 3.1 to −3.1 rad is 0.083 rad through π, not 6.2 rad back through 0.
    expect(Math.abs(between.yaw)).toBeGreaterThan(3.1);
    expect(ghostPoseAt(ghost, 20)!.x).toBeCloseTo(20, 10);
  });

  it('reads back its own file and names what is wrong in a broken one', () => {
    const ghost = lap(20, [-2, 0, 0, 0, 25, 1, 2, 3]);
    expect(readGhostFile(writeGhostFile(ghost), 'a.json')).toEqual(ghost);
    const broken = (change: Record<string, unknown>) => () =>
      readGhostFile(JSON.stringify({ ...ghost, ...change }), 'b.json');
    expect(() => readGhostFile('{', 'b.json')).toThrow(/^ghost: b\.json: not JSON/);
    expect(broken({ format: 'nvmc-replay/1' })).toThrow('ghost: b.json: format: expected "nvmc-ghost/1"');
    expect(broken({ lapTicks: 0 })).toThrow('lapTicks: expected a whole number ≥ 1, got 0');
    expect(broken({ samples: [0, 1, 2, 3, 0, 1, 2, 3] })).toThrow('samples[4]: tick 0 is not after');
    expect(broken({ samples: [0, 1, 2, 'x', 30, 1, 2, 3] })).toThrow('samples[3]: expected a finite number');
    expect(broken({ samples: [5, 1, 2, 3, 30, 1, 2, 3] })).toThrow("after the lap's start");
    expect(broken({ samples: [0, 1, 2, 3, 10, 1, 2, 3] })).toThrow("before the lap's end (tick 20)");
    expect(broken({ raceId: '' })).toThrow('raceId: expected a non-empty string');
  });
});

describe('the ghost store', () => {
  it('keeps the best lap only, per race and car model', () => {
    const storage = memoryStorage();
    const samples = [0, 0, 0, 0, 3000, 0, 0, 0];
    expect(keepIfBest(storage, lap(2500, samples))).toBe(true);
    expect(keepIfBest(storage, lap(2600, samples))).toBe(false);
    expect(keepIfBest(storage, lap(2500, samples))).toBe(false);
    expect(bestGhost(storage, 'r1', 'arcade')!.lapTicks).toBe(2500);
    expect(keepIfBest(storage, lap(2400, samples))).toBe(true);
    expect(bestGhost(storage, 'r1', 'arcade')!.lapTicks).toBe(2400);
    expect(keepIfBest(storage, { ...lap(2900, samples), carModel: 'classic' })).toBe(true);
    expect(bestGhost(storage, 'r1', 'arcade')!.lapTicks).toBe(2400);
    expect(bestGhost(storage, 'r1', 'classic')!.lapTicks).toBe(2900);
    expect(bestGhost(storage, 'r2', 'arcade')).toBeNull();
    storage.items.set(ghostKey('r1', 'arcade'), 'broken');
    expect(bestGhost(storage, 'r1', 'arcade')).toBeNull();
    expect(keepIfBest(null, lap(100, samples))).toBe(false);
  });
});

describe('the lap recorder', () => {
  it("records each lap whole, with the car's lap time, on the car's path at every tick", () => {
    const { session, recorded, truth } = raceLaps(2, 1);
    expect(recorded).toHaveLength(2);
    const car = session.playerCar;
    for (const [k, ghost] of recorded.entries()) {
      expect(ghost.lapTicks).toBe(car.lapTicks[k]);
      // The first lap starts at the race's start, each next where the one before ended.
      const lapStart =
        session.raceStatus().raceStartTick + car.lapTicks.slice(0, k).reduce((a, b) => a + b, 0);
      for (let t = 0; t <= ghost.lapTicks; t += 7) {
        const pose = ghostPoseAt(ghost, t)!;
        const at = truth.get(lapStart + t)!;
        expect(Math.abs(pose.x - at.position[0])).toBeLessThanOrEqual(0.005 + 1e-9);
        expect(Math.abs(pose.z - at.position[2])).toBeLessThanOrEqual(0.005 + 1e-9);
        expect(Math.abs(pose.yaw - at.orientation)).toBeLessThanOrEqual(5e-5 + 1e-9);
      }
      expect(Object.keys(ghost).sort()).toEqual([
        'carModel',
        'format',
        'lapTicks',
        'raceId',
        'raceName',
        'samples',
      ]);
      expect(readGhostFile(writeGhostFile(ghost), 'lap.json')).toEqual(ghost);
    }
  });

  it('with a frame every half second, still covers the lap from its start to its end', () => {
    const { recorded } = raceLaps(1, 30);
    expect(recorded).toHaveLength(1);
    const [ghost] = recorded;
    expect(ghost.samples[0]).toBeLessThanOrEqual(0);
    expect(ghost.samples[ghost.samples.length - 4]).toBeGreaterThanOrEqual(ghost.lapTicks);
    expect(ghostPoseAt(ghost, 0)).not.toBeNull();
    expect(ghostPoseAt(ghost, ghost.lapTicks)).not.toBeNull();
  });

  it('does not hand back a lap it saw only part of, and starts over when the clock goes back', () => {
    const session = new LocalSession({ race, bots: 0, laps: 3, countdownTicks: 60 });
    const pilot = new Autopilot(race, { seed: 3 });
    // Attached half a lap in: the first lap is not whole.
    while (session.tick < 1200) {
      session.setInput(pilot.input(session.playerCar, session.cars()));
      session.step();
    }
    const recorder = new LapRecorder(raceKey);
    const laps: GhostLap[] = [];
    while (session.playerCar.lapTicks.length < 1) {
      session.setInput(pilot.input(session.playerCar, session.cars()));
      session.step();
      const done = recorder.sample(session.playerCar, session.tick);
      if (done) laps.push(done);
    }
    expect(laps).toHaveLength(0);
    // Back to the grid: a fresh start, and nothing is handed back for the jump.
    session.seek(0);
    expect(recorder.sample(session.playerCar, session.tick)).toBeNull();
  });
});
