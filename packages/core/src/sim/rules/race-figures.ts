import type { CarState } from '../world-state';
import type { RaceStatus } from './standings';

/**
 * What a player's race HUD shows, worked out from the rules' counters (ticks, laps, checkpoints):
 * pure functions of the race's state, never of the wall clock, so every client and test agrees.
 */

const ticksPerSecond = 60;

/** How long "GO" stays up after the start, ticks. */
export const goShownTicks = 60;

/** The countdown's call now: "3", "2", "1" while it runs, "GO" for a second after the start, then null. */
export function countdownCall(status: Pick<RaceStatus, 'tick' | 'raceStartTick'>): string | null {
  const left = status.raceStartTick - status.tick;
  if (left > 0) return String(Math.ceil(left / ticksPerSecond));
  return -left < goShownTicks ? 'GO' : null;
}

export interface LapFigures {
  /** The lap being driven, 1-based (the last lap once finished). */
  lap: number;
  laps: number;
  /** Ticks into the current lap; null before the start and once finished or out. */
  currentTicks: number | null;
  /** The last lap completed, and the best, ticks; null before the first. */
  lastTicks: number | null;
  bestTicks: number | null;
}

/** Lap n/N and the current, last and best lap times of a car at `tick`. */
export function lapFigures(
  car: Pick<CarState, 'lap' | 'lapStartTick' | 'lapTicks' | 'bestLapTicks' | 'finishTick' | 'dnf'>,
  tick: number,
  laps: number,
): LapFigures {
  const done = car.finishTick >= 0 || car.dnf;
  return {
    lap: Math.min(car.lap + 1, laps),
    laps,
    currentTicks: done || tick < car.lapStartTick ? null : tick - car.lapStartTick,
    lastTicks: car.lapTicks.length > 0 ? car.lapTicks[car.lapTicks.length - 1] : null,
    bestTicks: car.bestLapTicks > 0 ? car.bestLapTicks : null,
  };
}

/**
 * The tick each car passed each checkpoint (its `gatesPassed` counter stepping up), as a timing loop
 * records splits: the gap to the car ahead is how much later we passed the last checkpoint we both
 * passed. Fed the cars as often as they are shown; a counter that steps by several at once (a jump of
 * the clock) gets the same tick for each.
 */
export class SplitTimes {
  private readonly splits = new Map<number, number[]>();

  observe(cars: readonly Pick<CarState, 'id' | 'gatesPassed'>[], tick: number): void {
    for (const car of cars) {
      let list = this.splits.get(car.id);
      if (!list) {
        list = [];
        this.splits.set(car.id, list);
      }
      // Back to the start (a seek backwards, a new race): the counter fell below what was seen.
      if (car.gatesPassed < list.length) list.length = car.gatesPassed;
      while (list.length < car.gatesPassed) list.push(tick);
    }
  }

  /** Ticks `carId` is behind `aheadId` at the last checkpoint both passed; null before any. */
  gapTicks(carId: number, aheadId: number): number | null {
    const mine = this.splits.get(carId) ?? [];
    const theirs = this.splits.get(aheadId) ?? [];
    const shared = Math.min(mine.length, theirs.length);
    // The start line counts once for every car (the first split): a gap needs a checkpoint after it.
    if (shared < 2) return null;
    return mine[shared - 1] - theirs[shared - 1];
  }
}

/** A lap or race time for people: m:ss.mmm. */
export function formatRaceTime(ticks: number): string {
  const totalMs = Math.round((ticks * 1000) / ticksPerSecond);
  const minutes = Math.floor(totalMs / 60_000);
  const seconds = Math.floor((totalMs % 60_000) / 1000);
  const ms = totalMs % 1000;
  return `${minutes}:${String(seconds).padStart(2, '0')}.${String(ms).padStart(3, '0')}`;
}
