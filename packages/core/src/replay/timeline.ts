import type { Race } from '../race/model';
import type { CarInput } from '../sim/inputs';
import { World } from '../sim/world';
import type { WorldSnapshot } from '../sim/world-state';
import { ReplayError } from './bytes';
import type { ReplayMismatch } from './player';
import { raceContentId } from './race-id';
import type { Replay } from './replay';

/**
 * A replay as a timeline one can move on in both directions: the world of the replay's race
 * re-simulated with the recorded inputs (bots drive again by themselves), with a snapshot of the
 * world kept every `snapshotInterval` ticks as the re-simulation first passes them. Seeking restores
 * the nearest snapshot at or before the target and steps from there, so a seek costs at most
 * `snapshotInterval` ticks once the timeline has been played through (the replay viewer's seek bar).
 * Each recorded hash the re-simulation passes is compared: the first that differs is kept, since a
 * replay re-simulated by another JavaScript engine (a browser's Math.sin is not Node's to the last
 * bit) drifts from the recording, and the viewer says so rather than showing it as the race.
 */

export interface ReplayTimelineOptions {
  /** Ticks between kept snapshots (default 300: five seconds; a snapshot is O(cars)). */
  snapshotInterval?: number;
  /** The race's content id when the caller has it (raceContentId costs a pass over the race). */
  raceId?: string;
}

/** For one driven car: the first tick of each of its input runs, ascending, and the runs' inputs. */
interface CarRuns {
  id: number;
  starts: number[];
  inputs: CarInput[];
}

export class ReplayTimeline {
  readonly world: World;
  readonly snapshotInterval: number;
  private readonly driven: CarRuns[];
  /** snapshots[k]: the world at tick k · snapshotInterval, once the re-simulation has reached it. */
  private readonly snapshots: WorldSnapshot[] = [];
  private readonly hashes: Map<number, string>;
  private firstMismatch: ReplayMismatch | null = null;

  constructor(
    race: Race,
    readonly replay: Replay,
    { snapshotInterval = 300, raceId = raceContentId(race) }: ReplayTimelineOptions = {},
  ) {
    if (raceId !== replay.raceId) {
      throw new ReplayError(
        `replay: recorded on race ${replay.raceName} (${replay.raceId}), given race ${race.id} (${raceId})`,
      );
    }
    if (!Number.isInteger(snapshotInterval) || snapshotInterval < 1) {
      throw new ReplayError(`replay: snapshotInterval must be an integer ≥ 1, got ${snapshotInterval}`);
    }
    this.snapshotInterval = snapshotInterval;
    this.hashes = new Map(replay.checkpoints.map((c) => [c.tick, c.hash]));
    this.world = new World({
      race,
      seed: replay.seed,
      laps: replay.laps,
      carModel: replay.carModel,
      countdownTicks: replay.countdownTicks,
      dnfTimeoutTicks: replay.dnfTimeoutTicks,
      contacts: replay.contacts,
    });
    for (const car of replay.cars) {
      this.world.addCar({ id: car.id, name: car.name, spec: car.spec, bot: car.bot ?? undefined });
    }
    this.driven = [];
    replay.cars.forEach((car, k) => {
      if (car.bot) return;
      const starts: number[] = [];
      const inputs: CarInput[] = [];
      let tick = 0;
      for (const run of replay.inputs[k]) {
        starts.push(tick);
        inputs.push(run.input);
        tick += run.ticks;
      }
      this.driven.push({ id: car.id, starts, inputs });
    });
    this.snapshots.push(this.world.snapshot());
    this.compare();
  }

  get tick(): number {
    return this.world.tick;
  }

  /** The last tick of the replay. */
  get ticks(): number {
    return this.replay.ticks;
  }

  get done(): boolean {
    return this.world.tick >= this.replay.ticks;
  }

  /** The recorded hash at a tick, or null where the replay holds none. */
  recordedHash(tick: number): string | null {
    return this.hashes.get(tick) ?? null;
  }

  /** The first recorded hash the re-simulation has reached and found different, or null (none so far). */
  get mismatch(): ReplayMismatch | null {
    return this.firstMismatch && { ...this.firstMismatch };
  }

  /** One tick forward with the recorded inputs; false (nothing done) at the end of the replay. */
  step(): boolean {
    if (this.done) return false;
    const tick = this.world.tick;
    for (const car of this.driven) this.world.setInput(car.id, car.inputs[runAt(car.starts, tick)]);
    this.world.step();
    // The race events are the live session's business; a replay's world must not pile them up.
    this.world.drainEvents();
    const next = this.world.tick;
    if (next % this.snapshotInterval === 0 && this.snapshots.length === next / this.snapshotInterval)
      this.snapshots.push(this.world.snapshot());
    this.compare();
    return true;
  }

  /** Compares the world with the recorded hash of this tick, if any, keeping the earliest mismatch. */
  private compare(): void {
    const tick = this.world.tick;
    const expected = this.hashes.get(tick);
    if (expected === undefined || (this.firstMismatch && this.firstMismatch.tick <= tick)) return;
    const actual = this.world.hash();
    if (actual !== expected) this.firstMismatch = { tick, expected, actual };
  }

  /** Brings the world to `tick` (clamped to [0, ticks]): from the nearest kept snapshot at or before it. */
  seek(tick: number): void {
    if (!Number.isFinite(tick)) throw new ReplayError(`replay: seek(${tick}): not a tick`);
    const target = Math.min(this.replay.ticks, Math.max(0, Math.round(tick)));
    const current = this.world.tick;
    const nearest = Math.min(Math.floor(target / this.snapshotInterval), this.snapshots.length - 1);
    // Stepping on from here is the quicker way when the target is ahead and no kept snapshot is nearer.
    if (target < current || nearest * this.snapshotInterval > current) {
      this.world.restore(this.snapshots[nearest]);
    }
    while (this.world.tick < target) this.step();
  }
}

/** The index of the run covering `tick`: the last start at or before it (binary search). */
function runAt(starts: readonly number[], tick: number): number {
  let low = 0;
  let high = starts.length - 1;
  while (low < high) {
    const mid = (low + high + 1) >> 1;
    if (starts[mid] <= tick) low = mid;
    else high = mid - 1;
  }
  return low;
}
