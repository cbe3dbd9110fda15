import {
  type CarInput,
  type CarModelName,
  type CarState,
  neutralInput,
  physicsReady,
  type Race,
  type RaceStatus,
  type Replay,
  ReplayRecorder,
  raceContentId,
  World,
  type WorldSnapshot,
} from '@nvmc/core';
import {
  maxCatchUpSeconds,
  RaceEventHub,
  type RaceEventListener,
  type Session,
  ticksPerSecond,
} from './session';

export { ticksPerSecond } from './session';

export interface LocalSessionOptions {
  race: Race;
  /** Seed of the world's random streams (bots' minds). */
  seed?: number;
  /** Car model of every car: the game's `arcade` (default) or the book's `classic`. */
  carModel?: CarModelName;
  /** Bots racing with the player (default 3). */
  bots?: number;
  /** Laps to finish (default 3). */
  laps?: number;
  /** Countdown before the start, ticks (default 180: three seconds). */
  countdownTicks?: number;
  /** The player's name in the standings (default "You"). */
  playerName?: string;
  /** The colour the player picked for their car (`#rrggbb`); null or absent: the paint of its id. */
  playerColour?: string | null;
  /** The strongest bot's skill in [0, 1] (default 0.9); the others spread down from it (`?botSkill=`). */
  botSkill?: number;
}

/** Most bots a local race takes: the grid and a small CPU. */
export const maxLocalBots = 15;

/** The player's car id; bots follow from 1. */
export const localPlayerId = 0;

/** Each race's content id, computed once per race (a replay names the race it was recorded on). */
const raceIds = new WeakMap<Race, string>();
function raceIdOf(race: Race): string {
  let id = raceIds.get(race);
  if (id === undefined) {
    id = raceContentId(race);
    raceIds.set(race, id);
  }
  return id;
}

/** Bot skills spread from `top` down by 0.35, so the field strings out instead of driving in a queue. */
function botSkill(index: number, count: number, top: number): number {
  const skill = count <= 1 ? top - 0.1 : top - (0.35 * index) / (count - 1);
  return Math.min(1, Math.max(0, skill));
}

/**
 * Racing alone in the browser, the book's "offline" mode: the core World with the player's car and
 * bots, advanced in fixed ticks. Time is a tick count, never the wall clock, so the state at time t
 * is the same on every run with the same inputs.
 */
export class LocalSession implements Session {
  readonly kind = 'local' as const;
  readonly canSeek = true;
  readonly race: Race;
  readonly seed: number;
  readonly laps: number;
  readonly carModel: CarModelName;
  readonly botCount: number;
  readonly playerCarId = localPlayerId;
  private readonly world: World;
  /** The world before the first tick, to seek backwards without rebuilding the race's indices. */
  private readonly initial: WorldSnapshot;
  private readonly events = new RaceEventHub();
  /** The race from its grid as a replay (the results screen's Watch replay); restarted when the clock goes back. */
  private recorder: ReplayRecorder;
  private input: CarInput = { ...neutralInput };
  private pendingSeconds = 0;
  private isPaused = false;
  private playerColour: string | null;

  constructor({
    race,
    seed = 1,
    carModel = 'arcade',
    bots = 3,
    laps = 3,
    countdownTicks = 180,
    playerName = 'You',
    playerColour = null,
    botSkill: topSkill = 0.9,
  }: LocalSessionOptions) {
    if (playerColour !== null && !/^#[0-9a-f]{6}$/i.test(playerColour))
      throw new Error(`session: playerColour must be a colour of the form #rrggbb, got "${playerColour}"`);
    this.playerColour = playerColour;
    if (!(topSkill >= 0 && topSkill <= 1))
      throw new Error(`session: botSkill must be a number in [0, 1], got ${topSkill}`);
    if (!Number.isInteger(bots) || bots < 0 || bots > maxLocalBots)
      throw new Error(`session: bots must be an integer in [0, ${maxLocalBots}], got ${bots}`);
    this.race = race;
    this.seed = seed;
    this.laps = laps;
    this.carModel = carModel;
    this.botCount = bots;
    this.world = new World({ race, seed, laps, carModel, countdownTicks });
    this.world.addCar({ id: localPlayerId, name: playerName });
    for (let k = 0; k < bots; k++)
      this.world.addCar({ id: k + 1, bot: { skill: botSkill(k, bots, topSkill) } });
    this.initial = this.world.snapshot();
    this.recorder = this.newRecorder();
  }

  private newRecorder(): ReplayRecorder {
    return new ReplayRecorder(this.world, { raceId: raceIdOf(this.race) });
  }

  /** The race so far as a replay (core/replay): the player's inputs, the bots, a hash every second. */
  replay(): Replay {
    return this.recorder.finish();
  }

  get tick(): number {
    return this.world.tick;
  }

  get time(): number {
    return this.world.tick / ticksPerSecond;
  }

  get paused(): boolean {
    return this.isPaused;
  }

  setPaused(paused: boolean): void {
    this.isPaused = paused;
    this.pendingSeconds = 0;
  }

  cars(): readonly CarState[] {
    return this.world.cars();
  }

  get playerCar(): CarState {
    const car = this.world.car(localPlayerId);
    if (!car) throw new Error('session: the player car is missing from the local world');
    return car;
  }

  isBot(carId: number): boolean {
    return (this.world.car(carId)?.bot ?? null) !== null;
  }

  carColour(carId: number): string | null {
    return carId === localPlayerId ? this.playerColour : null;
  }

  /** Repaints the player's car (the start screen's colour picked over the attract race). */
  setPlayerColour(colour: string | null): void {
    if (colour !== null && !/^#[0-9a-f]{6}$/i.test(colour))
      throw new Error(`session: playerColour must be a colour of the form #rrggbb, got "${colour}"`);
    this.playerColour = colour;
  }

  raceStatus(): RaceStatus {
    return this.world.raceStatus();
  }

  setInput(input: CarInput): void {
    this.input = { ...input };
    this.world.setInput(localPlayerId, this.input);
  }

  /** Puts every car back on the grid at tick 0 (the input held stays held). */
  reset(): void {
    this.world.restore(this.initial);
    this.recorder = this.newRecorder();
    this.world.setInput(localPlayerId, this.input);
    this.pendingSeconds = 0;
  }

  /** Advances exactly one tick. */
  step(): void {
    this.world.step();
    this.recorder.record();
    const events = this.world.drainEvents();
    if (events.length) this.events.emit(events);
  }

  advance(dtSeconds: number): number {
    // Until planck.js has arrived (a chunk after the first frame, @nvmc/core's physics engine) the
    // race holds at its start, as a paused one does; the countdown has not begun by then.
    if (this.isPaused || !(dtSeconds > 0) || !physicsReady()) return 0;
    this.pendingSeconds += Math.min(dtSeconds, maxCatchUpSeconds);
    const tickSeconds = 1 / ticksPerSecond;
    let ticks = 0;
    // A hair of tolerance: 1/60 s summed from frame times must give one tick, not zero.
    while (this.pendingSeconds >= tickSeconds - 1e-9) {
      this.step();
      this.pendingSeconds -= tickSeconds;
      ticks++;
    }
    if (this.pendingSeconds < 0) this.pendingSeconds = 0;
    return ticks;
  }

  seek(time: number): void {
    if (!Number.isFinite(time) || time < 0)
      throw new Error(`session: seek(${time}): time must be a number ≥ 0`);
    const target = Math.round(time * ticksPerSecond);
    if (target < this.world.tick) {
      // Backwards: the reproducible state at that time is the one reached with no input.
      const held = this.input;
      this.world.restore(this.initial);
      this.recorder = this.newRecorder();
      this.world.setInput(localPlayerId, neutralInput);
      while (this.world.tick < target) this.step();
      this.input = held;
      this.world.setInput(localPlayerId, held);
    } else {
      while (this.world.tick < target) this.step();
    }
    this.pendingSeconds = 0;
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
