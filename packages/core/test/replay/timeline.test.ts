import { describe, expect, it } from 'vitest';
import { type Replay, ReplayRecorder, ReplayTimeline } from '../../src/replay/index';
import { ovalRace } from '../sim/helpers/races';
import { scenarioWorld, scriptedInput } from '../sim/helpers/scenario';

// The replay viewer's timeline: seeking anywhere, in any order, gives the world the recording had
// at that tick (every recorded hash is checked), however the seeks reach it.

function record(ticks: number): Replay {
  const world = scenarioWorld();
  const recorder = new ReplayRecorder(world, { checkpointInterval: 1 });
  for (let t = 0; t < ticks; t++) {
    world.setInput(0, scriptedInput(7, world.tick));
    world.step();
    recorder.record();
  }
  return recorder.finish();
}

describe('ReplayTimeline', () => {
  const replay = record(900);
  const race = ovalRace();

  it('plays forward through every recorded hash', () => {
    const timeline = new ReplayTimeline(race, replay, { snapshotInterval: 100 });
    expect(timeline.world.hash()).toBe(timeline.recordedHash(0));
    while (timeline.step()) expect(timeline.world.hash()).toBe(timeline.recordedHash(timeline.tick));
    expect(timeline.tick).toBe(900);
    expect(timeline.done).toBe(true);
    expect(timeline.step()).toBe(false);
    expect(timeline.mismatch).toBeNull();
  });

  it('keeps the first recorded hash the re-simulation does not reach', () => {
    const edited = structuredClone(replay);
    // Another throttle from tick 500 on: the hashes of tick 501 and after differ.
    let start = 0;
    const runs = edited.inputs[0];
    const k = runs.findIndex((run) => (start += run.ticks) > 500);
    const at = start - runs[k].ticks;
    runs[k].input = { ...runs[k].input, throttle: runs[k].input.throttle === 1 ? 0 : 1 };
    const timeline = new ReplayTimeline(race, edited, { snapshotInterval: 100 });
    timeline.seek(at);
    expect(timeline.mismatch).toBeNull();
    timeline.seek(899);
    expect(timeline.mismatch).toMatchObject({ tick: at + 1, expected: edited.checkpoints[at + 1].hash });
    // Going back and forth again keeps the earliest.
    timeline.seek(0);
    timeline.seek(899);
    expect(timeline.mismatch!.tick).toBe(at + 1);
  });

  it('seeks backwards, forwards and past kept snapshots to the recorded world', () => {
    const timeline = new ReplayTimeline(race, replay, { snapshotInterval: 100 });
    for (const tick of [450, 120, 899, 0, 300, 301, 299, 777, 50]) {
      timeline.seek(tick);
      expect(timeline.tick).toBe(tick);
      expect(timeline.world.hash(), `tick ${tick}`).toBe(timeline.recordedHash(tick));
    }
  });

  it('clamps a seek to the replay and refuses a non-number', () => {
    const timeline = new ReplayTimeline(race, replay);
    timeline.seek(5000);
    expect(timeline.tick).toBe(900);
    timeline.seek(-3);
    expect(timeline.tick).toBe(0);
    expect(() => timeline.seek(Number.NaN)).toThrow(/replay: seek\(NaN\)/);
  });

  it('refuses another race and a bad snapshot interval', () => {
    expect(() => new ReplayTimeline({ ...race, name: 'renamed' }, replay)).toThrow(
      /replay: recorded on race oval \([0-9a-f]{16}\), given race oval/,
    );
    expect(() => new ReplayTimeline(race, replay, { snapshotInterval: 0 })).toThrow(/snapshotInterval/);
  });
});
