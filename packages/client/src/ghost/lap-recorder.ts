import type { CarState } from '@nvmc/core';
import { type GhostLap, ghostFormat } from './ghost-lap';

/** What a ghost lap is recorded for: the race (content id and name) and the car model. */
export interface LapRecorderRace {
  raceId: string;
  raceName: string;
  carModel: string;
}

/** Positions are kept to the centimetre and headings to 0.1 mrad: the file stays small, the path exact enough. */
const quantise = (value: number, step: number) => Math.round(value / step) * step;

/**
 * Records the player's laps as ghost laps: given the player's car once an animation frame, it keeps
 * the car's pose at ticks into the current lap and hands back the lap when the car crosses the line.
 * A lap counts only when its recording began at or before the lap's start (the recorder may have
 * been attached in the middle of one); a clock moved backwards (a seek, Race again) starts over.
 */
export class LapRecorder {
  private samples: number[] = [];
  /** The lap being recorded: laps completed before it and its start tick; null before the first frame. */
  private lap: { done: number; startTick: number } | null = null;
  private last: { tick: number; x: number; z: number; yaw: number } | null = null;

  private readonly race: LapRecorderRace;

  constructor({ raceId, raceName, carModel }: LapRecorderRace) {
    this.race = { raceId, raceName, carModel };
  }

  /** Takes this frame's pose; returns the lap the car just completed (recorded whole), else null. */
  sample(car: CarState, tick: number): GhostLap | null {
    const pose = {
      tick,
      x: quantise(car.position[0], 0.01),
      z: quantise(car.position[2], 0.01),
      yaw: quantise(car.orientation, 1e-4),
    };
    const last = this.last;
    if (last && tick === last.tick) return null;
    this.last = pose;
    if (!this.lap || !last || tick < last.tick) {
      this.startLap(car, null);
      this.push(pose);
      return null;
    }
    const lap = this.lap;
    if (car.lapTicks.length === lap.done) {
      if (car.finishTick < 0 || tick <= car.finishTick) this.push(pose);
      return null;
    }
    // The line was crossed since the last frame: this pose (just past it) ends the lap.
    let completed: GhostLap | null = null;
    const whole = this.samples.length > 0 && this.samples[0] <= 0;
    if (car.lapTicks.length === lap.done + 1 && whole) {
      this.push(pose);
      completed = {
        format: ghostFormat,
        ...this.race,
        lapTicks: car.lapTicks[car.lapTicks.length - 1],
        samples: this.samples,
      };
    }
    // The next lap starts with the pose before the line, so it too is covered from its start.
    this.startLap(car, last);
    this.push(pose);
    return completed;
  }

  private startLap(car: CarState, before: { tick: number; x: number; z: number; yaw: number } | null): void {
    this.lap = { done: car.lapTicks.length, startTick: car.lapStartTick };
    this.samples = [];
    if (before) this.push(before);
  }

  /** Adds a pose at its tick into the lap; before the lap's start only the latest is kept. */
  private push(pose: { tick: number; x: number; z: number; yaw: number }): void {
    const lapTick = pose.tick - (this.lap?.startTick ?? 0);
    if (lapTick <= 0 && this.samples.length > 0 && this.samples[0] <= 0 && this.samples.length === 4)
      this.samples = [];
    this.samples.push(lapTick, pose.x, pose.z, pose.yaw);
  }
}
