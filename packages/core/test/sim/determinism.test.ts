import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { WorldSnapshot } from '../../src/sim/world';
import { ovalRace } from './helpers/races';
import { runScenario, scenarioWorld } from './helpers/scenario';

const TICKS = 10_000;

describe('determinism of the World', () => {
  const first = runScenario(scenarioWorld(), TICKS);

  it('gives the same hashes every 1000 ticks up to 10,000 when run twice in one process', () => {
    expect(first).toHaveLength(10);
    expect(new Set(first).size).toBe(10);
    expect(runScenario(scenarioWorld(), TICKS)).toEqual(first);
  });

  it('gives the same hashes in a second Node process', () => {
    const child = fileURLToPath(new URL('./helpers/determinism-child.ts', import.meta.url));
    const out = execFileSync(process.execPath, ['--import', 'tsx', child, String(TICKS)], {
      encoding: 'utf8',
      timeout: 60_000,
    });
    expect(JSON.parse(out)).toEqual(first);
  });

  it('gives a different history for a different seed', () => {
    expect(runScenario(scenarioWorld(8), 3000)).not.toEqual(first.slice(0, 3));
  });

  it('continues from snapshot → JSON → restore exactly as the uninterrupted run', () => {
    const world = scenarioWorld();
    runScenario(world, 4000);
    const snapshot = JSON.parse(JSON.stringify(world.snapshot())) as WorldSnapshot;
    const hashAtSnapshot = world.hash();
    // Run on, then go back in time: the same world restored must retrace its steps.
    const onward = runScenario(world, 6000, 100);
    world.restore(snapshot);
    expect(world.tick).toBe(4000);
    expect(world.hash()).toBe(hashAtSnapshot);
    expect(runScenario(world, 6000, 100)).toEqual(onward);
    // And a fresh world of the same race restored from it.
    const fresh = scenarioWorld();
    fresh.restore(snapshot);
    expect(fresh.hash()).toBe(hashAtSnapshot);
    expect(runScenario(fresh, TICKS)).toEqual(first.slice(4));
  });

  it('has a hash that is a pure function of the state (no hidden mutation by hashing or snapshots)', () => {
    const world = scenarioWorld();
    runScenario(world, 500);
    const h = world.hash();
    world.snapshot();
    expect(world.hash()).toBe(h);
    expect(world.hash()).toMatch(/^[0-9a-f]{16}$/);
  });

  it('shares what it derives from a race between Worlds of it, which then run as if alone', () => {
    const race = ovalRace();
    const alone = scenarioWorld(7, race);
    const hashesAlone = runScenario(alone, 4000);
    const a = scenarioWorld(7, race);
    const b = scenarioWorld(8, race);
    expect(a.track).toBe(b.track);
    expect(a.statics).toBe(b.statics);
    expect(a.racingLine).toBe(b.racingLine);
    // Interleaved tick by tick, each World's history is its own.
    const hashesA: string[] = [];
    const hashesB: string[] = [];
    while (a.tick < 4000) {
      hashesA.push(...runScenario(a, a.tick + 1));
      hashesB.push(...runScenario(b, b.tick + 1, 1000, 8));
    }
    expect(hashesA).toEqual(hashesAlone);
    expect(hashesB).toEqual(runScenario(scenarioWorld(8, race), 4000, 1000, 8));
    expect(scenarioWorld(7).track).not.toBe(a.track); // another race object, its own derivation
  });

  it('refuses a snapshot of another seed', () => {
    const snapshot = scenarioWorld(9).snapshot();
    expect(() => scenarioWorld().restore(snapshot)).toThrow(/seed/);
  });
});
