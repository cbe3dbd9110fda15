import { describe, expect, it } from 'vitest';
import { countdownCall, formatRaceTime, lapFigures, SplitTimes } from '../../src/sim/rules/race-figures';

const racing = {
  lap: 0,
  lapStartTick: 180,
  lapTicks: [] as number[],
  bestLapTicks: 0,
  finishTick: -1,
  dnf: false,
};

describe('the race HUD figures', () => {
  it('calls the countdown 3, 2, 1 from the ticks left, GO for a second after the start, then nothing', () => {
    const calls = [0, 59, 60, 119, 120, 179, 180, 239, 240].map((tick) =>
      countdownCall({ tick, raceStartTick: 180 }),
    );
    expect(calls).toEqual(['3', '3', '2', '2', '1', '1', 'GO', 'GO', null]);
    expect(countdownCall({ tick: 0, raceStartTick: 0 })).toBe('GO');
  });

  it('counts lap n of N and the current, last and best lap times in ticks', () => {
    expect(lapFigures(racing, 100, 3)).toEqual({
      lap: 1,
      laps: 3,
      currentTicks: null,
      lastTicks: null,
      bestTicks: null,
    });
    expect(lapFigures(racing, 300, 3)).toMatchObject({ lap: 1, currentTicks: 120 });
    const third = { ...racing, lap: 2, lapStartTick: 5000, lapTicks: [2500, 2300], bestLapTicks: 2300 };
    expect(lapFigures(third, 5060, 3)).toEqual({
      lap: 3,
      laps: 3,
      currentTicks: 60,
      lastTicks: 2300,
      bestTicks: 2300,
    });
    const finished = { ...third, lap: 3, lapTicks: [2500, 2300, 2400], finishTick: 7400 };
    expect(lapFigures(finished, 8000, 3)).toEqual({
      lap: 3,
      laps: 3,
      currentTicks: null,
      lastTicks: 2400,
      bestTicks: 2300,
    });
  });

  it('gives the gap to the car ahead at the last checkpoint both passed', () => {
    const splits = new SplitTimes();
    splits.observe(
      [
        { id: 1, gatesPassed: 1 },
        { id: 2, gatesPassed: 1 },
      ],
      0,
    );
    expect(splits.gapTicks(2, 1)).toBeNull();
    splits.observe(
      [
        { id: 1, gatesPassed: 2 },
        { id: 2, gatesPassed: 1 },
      ],
      600,
    );
    // Car 2 has not reached checkpoint 2 yet: no gap at it.
    expect(splits.gapTicks(2, 1)).toBeNull();
    splits.observe(
      [
        { id: 1, gatesPassed: 3 },
        { id: 2, gatesPassed: 2 },
      ],
      690,
    );
    expect(splits.gapTicks(2, 1)).toBe(90);
    splits.observe(
      [
        { id: 1, gatesPassed: 3 },
        { id: 2, gatesPassed: 3 },
      ],
      720,
    );
    expect(splits.gapTicks(2, 1)).toBe(30);
    // Back to the start (a seek backwards): the old splits are gone.
    splits.observe(
      [
        { id: 1, gatesPassed: 1 },
        { id: 2, gatesPassed: 1 },
      ],
      0,
    );
    expect(splits.gapTicks(2, 1)).toBeNull();
  });

  it('writes times as m:ss.mmm', () => {
    expect(formatRaceTime(0)).toBe('0:00.000');
    expect(formatRaceTime(61)).toBe('0:01.017');
    expect(formatRaceTime(60 * 83 + 30)).toBe('1:23.500');
  });
});
