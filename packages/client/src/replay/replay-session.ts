import {
  type CarInput,
  type CarState,
  type Race,
  type RaceStatus,
  type Replay,
  ReplayTimeline,
} from '@nvmc/core';
import {
  maxCatchUpSeconds,
  RaceEventHub,
  type RaceEventListener,
  type Session,
  ticksPerSecond,
} from '../session/session';

/** The speeds the replay viewer offers (issue 18 item 5: ×¼ to ×4). */
export const replaySpeeds = [0.25, 0.5, 1, 2, 4] as const;

/**
 * A recorded race shown as a session: the app draws it, the cameras follow the car picked (the
 * first driven car to start with), and the clock runs at the chosen speed over the replay's
 * timeline (core/replay/timeline.ts), which re-simulates the race from the recorded inputs. The
 * player's input drives nothing; seeking moves to any tick of the recording.
 */
export class ReplaySession implements Session {
  readonly kind = 'replay' as const;
  readonly canSeek = true;
  readonly race: Race;
  readonly timeline: ReplayTimeline;
  private readonly events = new RaceEventHub();
  private followed: number;
  private pendingTicks = 0;
  private isPaused = false;
  private playbackSpeed = 1;

  constructor(
    race: Race,
    readonly replay: Replay,
  ) {
    this.race = race;
    this.timeline = new ReplayTimeline(race, replay);
    this.followed = (replay.cars.find((car) => !car.bot) ?? replay.cars[0])?.id ?? -1;
    if (this.followed < 0) throw new Error('replay: the replay has no cars to watch');
  }

  get seed(): number {
    return this.replay.seed;
  }

  get laps(): number {
    return this.replay.laps;
  }

  get tick(): number {
    return this.timeline.tick;
  }

  get time(): number {
    return this.timeline.tick / ticksPerSecond;
  }

  /** The last tick of the recording. */
  get ticks(): number {
    return this.timeline.ticks;
  }

  get speed(): number {
    return this.playbackSpeed;
  }

  set speed(speed: number) {
    if (!(replaySpeeds as readonly number[]).includes(speed))
      throw new Error(`replay: speed ${speed} is not one of ${replaySpeeds.join(', ')}`);
    this.playbackSpeed = speed;
  }

  get paused(): boolean {
    return this.isPaused;
  }

  setPaused(paused: boolean): void {
    this.isPaused = paused;
    this.pendingTicks = 0;
  }

  /** The car the cameras follow (the car picker). */
  get playerCarId(): number {
    return this.followed;
  }

  follow(carId: number): void {
    if (!this.timeline.world.car(carId)) throw new Error(`replay: there is no car ${carId} to follow`);
    this.followed = carId;
  }

  get playerCar(): CarState {
    const car = this.timeline.world.car(this.followed);
    if (!car) throw new Error(`replay: car ${this.followed} is missing from the replay's world`);
    return car;
  }

  cars(): readonly CarState[] {
    return this.timeline.world.cars();
  }

  isBot(carId: number): boolean {
    return (this.timeline.world.car(carId)?.bot ?? null) !== null;
  }

  /** A replay file carries inputs, not colours: every car wears the paint of its id. */
  carColour(): string | null {
    return null;
  }

  raceStatus(): RaceStatus {
    return this.timeline.world.raceStatus();
  }

  /** The player's keys drive nothing in a replay. */
  setInput(_input: CarInput): void {}

  advance(dtSeconds: number): number {
    if (this.isPaused || !(dtSeconds > 0)) return 0;
    this.pendingTicks += Math.min(dtSeconds, maxCatchUpSeconds) * ticksPerSecond * this.playbackSpeed;
    let ticks = 0;
    // A hair of tolerance, as the local session: frame times summed must give whole ticks.
    while (this.pendingTicks >= 1 - 1e-9) {
      this.pendingTicks -= 1;
      if (!this.timeline.step()) {
        // The end of the recording: hold the last tick, paused, so Play starts it again.
        this.setPaused(true);
        break;
      }
      ticks++;
    }
    return ticks;
  }

  seek(time: number): void {
    if (!Number.isFinite(time) || time < 0)
      throw new Error(`replay: seek(${time}): time must be a number ≥ 0`);
    this.seekTick(Math.round(time * ticksPerSecond));
  }

  /** Moves to a tick of the recording (clamped to it). */
  seekTick(tick: number): void {
    this.timeline.seek(tick);
    this.pendingTicks = 0;
  }

  stats(): null {
    return null;
  }

  onEvent(listener: RaceEventListener): () => void {
    return this.events.add(listener);
  }

  dispose(): void {
    this.events.clear();
  }
}
