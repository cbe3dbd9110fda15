import { atan2 } from '../math/arctangent';
import { cos, sin } from '../math/trig';
import type { GridSlot, Race, SurfaceMaterial, Vec3 } from '../race/model';
import { seedRandom } from '../random/prng';
import { botInput, newBotState } from './bots/bot-driver';
import type { RacingLine } from './bots/racing-line';
import { arcadeCarModel } from './car-models/arcade';
import type { CarModel, CarModelName, WheelSurface } from './car-models/car-model';
import { classicCarModel } from './car-models/classic';
import { carFrame } from './car-models/classic-physics';
import { type CarSpec, resolveCarSpec } from './car-spec';
import { type CarInput, neutralInput, sanitiseInput } from './inputs';
import { ContactSolver } from './physics/contacts';
import type { StaticFixtures } from './physics/static-fixtures';
import { emptyLocation, type SurfaceKind, type TrackIndex } from './physics/surface';
import { raceDerived } from './race-derived';
import type { Gate } from './rules/checkpoints';
import { type RaceEvent, RaceRules, startProgress } from './rules/race-rules';
import { type RaceStatus, standingsOf } from './rules/standings';
import { type CarState, copyCar, hashWorldState, type WorldSnapshot } from './world-state';

/**
 * The race world: cars, physics, rules and bots advancing in fixed ticks of 1/60 s. The tick and a
 * seeded xoshiro128** stream per bot are its only sources of variation (no clock, no Math.random),
 * so the same race, seed and inputs give the same state, bit for bit, in every process; the state
 * is a plain value that `snapshot()` copies, `restore()` puts back and `hash()` digests.
 *
 * One step: bots choose their inputs from the state as it stands; each car's model turns its
 * input into new velocities; the contact step moves every car and resolves collisions (planck);
 * then the rules see where each car went (checkpoints, laps, finish, wrong way, DNF).
 */

export const TICK_RATE = 60;
export const TICK_SECONDS = 1 / 60;

export type { CarInput } from './inputs';
export { neutralInput } from './inputs';
export type { RaceEvent } from './rules/race-rules';
export type { RaceStatus, Standing } from './rules/standings';
export type { CarState, WorldSnapshot } from './world-state';

export interface WorldOptions {
  race: Race;
  seed: number;
  /** Laps to finish (default 3). */
  laps?: number;
  /** Car model of every car (default 'arcade'). */
  carModel?: CarModelName;
  /** Ticks before the cars may drive (default 180: three seconds). */
  countdownTicks?: number;
  /** Ticks the others have to finish once the winner has (default 1800: thirty seconds). */
  dnfTimeoutTicks?: number;
  /** Collisions with walls and cars (default true; false leaves the book's model alone on an open plane). */
  contacts?: boolean;
}

export interface AddCarOptions {
  id: number;
  spec?: Partial<CarSpec>;
  name?: string;
  /** Present for a car the world drives itself. */
  bot?: { skill: number };
}

const carModels: Record<CarModelName, CarModel> = { arcade: arcadeCarModel, classic: classicCarModel };

/** Metres between generated grid rows and between the two cars of a row (the race's defaults). */
const GRID_ROW_SPACING = 8;
const GRID_COLUMN_SPACING = 4;

export class World {
  readonly race: Race;
  readonly seed: number;
  readonly laps: number;
  readonly carModel: CarModelName;
  readonly countdownTicks: number;
  readonly dnfTimeoutTicks: number;
  readonly contacts: boolean;
  /** Derived from the race once, shared by the Worlds of one race: see raceDerived. */
  readonly track: TrackIndex;
  readonly gates: readonly Gate[];
  readonly racingLine: RacingLine;
  readonly statics: StaticFixtures;

  private readonly model: CarModel;
  private readonly rules: RaceRules;
  /** Made on the first step, so a world can be built and drawn before planck.js loads in the browser. */
  private solver: ContactSolver | null = null;
  private readonly startSegment: number;
  private currentTick = 0;
  private firstFinishTick = -1;
  private finishedCount = 0;
  private carList: CarState[] = [];
  private readonly byId = new Map<number, CarState>();
  private events: RaceEvent[] = [];

  constructor({
    race,
    seed,
    laps = 3,
    carModel = 'arcade',
    countdownTicks = 180,
    dnfTimeoutTicks = 1800,
    contacts = true,
  }: WorldOptions) {
    for (const [name, value] of [
      ['laps', laps],
      ['countdownTicks', countdownTicks],
      ['dnfTimeoutTicks', dnfTimeoutTicks],
    ] as const) {
      if (!Number.isInteger(value) || value < (name === 'laps' ? 1 : 0)) {
        throw new Error(`sim: world: ${name} must be an integer ≥ ${name === 'laps' ? 1 : 0}, got ${value}`);
      }
    }
    if (!Number.isInteger(seed)) throw new Error(`sim: world: seed must be an integer, got ${seed}`);
    if (!carModels[carModel]) throw new Error(`sim: world: unknown car model "${carModel}"`);
    this.race = race;
    this.seed = seed >>> 0;
    this.laps = laps;
    this.carModel = carModel;
    this.countdownTicks = countdownTicks;
    this.dnfTimeoutTicks = dnfTimeoutTicks;
    this.contacts = contacts;
    this.model = carModels[carModel];
    const derived = raceDerived(race);
    this.track = derived.track;
    this.gates = derived.gates;
    this.racingLine = derived.racingLine;
    this.statics = derived.statics;
    this.rules = new RaceRules(this.gates, this.track, { laps, countdownTicks, dnfTimeoutTicks });
    this.startSegment = this.track.locate(
      race.startPosition[0],
      race.startPosition[2],
      0,
      emptyLocation(),
    ).segment;
  }

  /** The tick the state shows: 0 before the first step. */
  get tick(): number {
    return this.currentTick;
  }

  /** Puts a car on the next free grid slot and returns its state. */
  addCar({ id, spec, name, bot }: AddCarOptions): CarState {
    if (!Number.isInteger(id) || id < 0) throw new Error(`sim: addCar: id must be an integer ≥ 0, got ${id}`);
    if (this.byId.has(id)) throw new Error(`sim: addCar: car ${id} is already in the world`);
    if (bot && !(bot.skill >= 0 && bot.skill <= 1)) {
      throw new Error(`sim: addCar: car ${id}: bot skill must be in [0, 1], got ${bot.skill}`);
    }
    const used = new Set(this.carList.map((c) => c.gridSlot));
    let gridSlot = 0;
    while (used.has(gridSlot)) gridSlot++;
    const slot = this.gridSlot(gridSlot);
    const car: CarState = {
      id,
      name: name ?? (bot ? `Bot ${id}` : `Car ${id}`),
      bot: bot ? newBotState(bot.skill, seedRandom(this.seed, 0x10000 + id)) : null,
      spec: resolveCarSpec(this.model.defaultSpec, spec, id),
      gridSlot,
      position: [slot.position[0], 0, slot.position[2]],
      orientation: slot.heading,
      linearVelocity: [0, 0, 0],
      angularVelocity: 0,
      linearAcceleration: [0, 0, 0],
      frame: new Array(16).fill(0),
      steerAngle: 0,
      wheelSpin: 0,
      speed: 0,
      forwardSpeed: 0,
      surface: 'track',
      input: { ...neutralInput },
      resetHeld: false,
      inputProblems: 0,
      trackSegment: this.startSegment,
      trackDistance: 0,
      lateralOffset: 0,
      lap: 0,
      checkpoint: 0,
      gatesPassed: 0,
      distanceToNext: 0,
      lapStartTick: 0,
      lapTicks: [],
      bestLapTicks: 0,
      finishTick: -1,
      finishRank: 0,
      dnf: false,
      wrongWay: false,
      wrongWayTicks: 0,
      missedCheckpoint: false,
      touchingWall: false,
      touchingCar: false,
      wallContactTicks: 0,
      carContactTicks: 0,
      impactImpulse: 0,
      resets: 0,
    };
    this.updateDerived(car, car.linearVelocity[0], car.linearVelocity[2]);
    startProgress(car, this.gates, this.track, Math.max(this.countdownTicks, this.currentTick));
    this.carList.push(car);
    this.carList.sort((a, b) => a.id - b.id);
    this.byId.set(id, car);
    return car;
  }

  removeCar(id: number): void {
    if (!this.byId.delete(id)) return;
    this.carList = this.carList.filter((c) => c.id !== id);
  }

  /** The input a car drives with from the next step on (sanitised: clamped, non-finite → 0, counted). */
  setInput(id: number, input: CarInput): void {
    const car = this.byId.get(id);
    if (!car) throw new Error(`sim: setInput: no car ${id}`);
    const { input: safe, problems } = sanitiseInput(input);
    car.input = safe;
    car.inputProblems += problems;
  }

  cars(): readonly CarState[] {
    return this.carList;
  }

  car(id: number): CarState | undefined {
    return this.byId.get(id);
  }

  /** Advances the world by one tick. */
  step(): void {
    const dt = TICK_SECONDS;
    const racing = this.currentTick >= this.countdownTicks;
    const next = this.currentTick + 1;
    if (this.currentTick === this.countdownTicks) this.events.push({ kind: 'start', tick: next });
    const cars = this.carList;
    if (racing) {
      const ctx = { track: this.track, line: this.racingLine, cars, dt };
      // All bots decide from the same state before anything moves, so their order does not matter.
      const decisions = this.decisions;
      if (decisions.length !== cars.length) decisions.length = cars.length;
      for (let k = 0; k < cars.length; k++) {
        const c = cars[k];
        decisions[k] = c.bot ? sanitiseInput(botInput(ctx, c, c.bot)).input : null;
      }
      for (let k = 0; k < cars.length; k++) {
        const d = decisions[k];
        if (d) cars[k].input = d;
        decisions[k] = null;
      }
    }
    if (this.start.length < cars.length * 4) {
      this.start = new Float64Array(cars.length * 8);
      this.teleported = new Uint8Array(cars.length * 2);
    }
    const start = this.start;
    const teleported = this.teleported;
    teleported.fill(0, 0, cars.length);
    const front = this.front;
    const rear = this.rear;
    cars.forEach((car, k) => {
      if (racing && car.input.reset && !car.resetHeld) {
        this.resetCar(car, next);
        teleported[k] = 1;
      }
      car.resetHeld = car.input.reset;
      start[4 * k] = car.position[0];
      start[4 * k + 1] = car.position[2];
      start[4 * k + 2] = car.linearVelocity[0];
      start[4 * k + 3] = car.linearVelocity[2];
      if (!racing) {
        // Held on the grid during the countdown.
        car.linearVelocity[0] = car.linearVelocity[1] = car.linearVelocity[2] = 0;
        car.angularVelocity = 0;
        return;
      }
      this.wheelSurface(car, car.spec.centreToFrontAxle, front);
      this.wheelSurface(car, -car.spec.centreToRearAxle, rear);
      this.model.drive(car, car.input, front, rear, dt);
    });
    if (this.contacts) {
      this.solver ??= new ContactSolver(this.statics);
      const report = this.solver.step(cars, dt);
      cars.forEach((car, k) => {
        car.touchingWall = report.touchedStatic[k];
        car.touchingCar = report.touchedCar[k];
        car.impactImpulse = report.impulse[k];
        if (car.touchingWall) car.wallContactTicks++;
        if (car.touchingCar) car.carContactTicks++;
      });
    } else {
      for (const car of cars) {
        car.position[0] += dt * car.linearVelocity[0];
        car.position[2] += dt * car.linearVelocity[2];
        car.orientation += dt * car.angularVelocity;
      }
    }
    this.currentTick = next;
    cars.forEach((car, k) => {
      this.keepInsideBBox(car);
      this.updateDerived(car, start[4 * k + 2], start[4 * k + 3]);
      const x0 = teleported[k] ? car.position[0] : start[4 * k];
      const z0 = teleported[k] ? car.position[2] : start[4 * k + 1];
      if (racing && this.rules.update(car, x0, z0, next, this.events)) {
        this.finishedCount++;
        car.finishRank = this.finishedCount;
        if (this.firstFinishTick < 0) this.firstFinishTick = next;
        this.events.push({
          kind: 'finish',
          tick: next,
          carId: car.id,
          rank: car.finishRank,
          totalTicks: next - Math.max(this.countdownTicks, 0),
        });
      }
    });
    if (this.firstFinishTick >= 0 && next - this.firstFinishTick >= this.dnfTimeoutTicks) {
      for (const car of cars) {
        if (car.finishTick < 0 && !car.dnf) {
          car.dnf = true;
          this.events.push({ kind: 'dnf', tick: next, carId: car.id });
        }
      }
    }
  }

  /** Phase, standings and lap times (ticks). */
  raceStatus(): RaceStatus {
    return {
      ...this.racePhase(),
      tick: this.currentTick,
      laps: this.laps,
      raceStartTick: this.countdownTicks,
      standings: standingsOf(this.carList, this.countdownTicks),
    };
  }

  /** The phase of the race and the countdown left: the part of `raceStatus()` without the standings. */
  racePhase(): Pick<RaceStatus, 'phase' | 'countdownTicksLeft'> {
    const cars = this.carList;
    const done = cars.length > 0 && cars.every((c) => c.finishTick >= 0 || c.dnf);
    const phase = this.currentTick < this.countdownTicks ? 'countdown' : done ? 'finished' : 'racing';
    return { phase, countdownTicksLeft: Math.max(0, this.countdownTicks - this.currentTick) };
  }

  private header(): Omit<WorldSnapshot, 'cars'> {
    return {
      format: 'nvmc-world/1',
      raceId: this.race.id,
      seed: this.seed,
      carModel: this.carModel,
      laps: this.laps,
      countdownTicks: this.countdownTicks,
      dnfTimeoutTicks: this.dnfTimeoutTicks,
      tick: this.currentTick,
      firstFinishTick: this.firstFinishTick,
      finishedCount: this.finishedCount,
    };
  }

  /** The whole state as a plain JSON-serialisable value (a deep copy, O(cars)). */
  snapshot(): WorldSnapshot {
    return { ...this.header(), cars: this.carList.map(copyCar) };
  }

  /** Puts the world back in a snapshot's state (of this race, model and rules). */
  restore(snapshot: WorldSnapshot): void {
    const mine = this.header();
    if (snapshot.format !== mine.format)
      throw new Error(`sim: restore: unknown snapshot format "${snapshot.format}"`);
    for (const key of ['raceId', 'seed', 'carModel', 'laps', 'countdownTicks', 'dnfTimeoutTicks'] as const) {
      if (snapshot[key] !== mine[key]) {
        throw new Error(
          `sim: restore: snapshot has ${key} ${JSON.stringify(snapshot[key])}, this world ${JSON.stringify(mine[key])}`,
        );
      }
    }
    this.currentTick = snapshot.tick;
    this.firstFinishTick = snapshot.firstFinishTick;
    this.finishedCount = snapshot.finishedCount;
    this.carList = snapshot.cars.map(copyCar).sort((a, b) => a.id - b.id);
    this.byId.clear();
    for (const car of this.carList) this.byId.set(car.id, car);
    this.events = [];
  }

  /** A stable hex hash of the full state. */
  hash(): string {
    return hashWorldState(this.header(), this.carList);
  }

  /** The race events since the last call (checkpoints, laps, finishes, wrong way, resets). */
  drainEvents(): RaceEvent[] {
    const events = this.events;
    this.events = [];
    return events;
  }

  /** Grid slot k: the race's own, then more rows behind them along the track. */
  gridSlot(k: number): GridSlot {
    if (k < this.race.startGrid.length) return this.race.startGrid[k];
    const rowSpacing = this.race.startGridLayout?.rowSpacing ?? GRID_ROW_SPACING;
    const columnSpacing = this.race.startGridLayout?.columnSpacing ?? GRID_COLUMN_SPACING;
    const start = this.track.locate(
      this.race.startPosition[0],
      this.race.startPosition[2],
      0,
      emptyLocation(),
    );
    const back = Math.floor(k / 2) * rowSpacing;
    const side = ((k % 2 === 0 ? 1 : -1) * columnSpacing) / 2;
    return this.pointOnTrack(start.distance - back, side);
  }

  /** A point `side` metres left of the centreline at lap distance `distance`, facing along the track. */
  private pointOnTrack(distance: number, side: number): GridSlot {
    const { centerline, distances, length } = this.race.track;
    const n = centerline.length;
    const d = ((distance % length) + length) % length;
    let i = 0;
    while (i + 1 < n && distances[i + 1] <= d) i++;
    const j = (i + 1) % n;
    const segment = (j === 0 ? length : distances[j]) - distances[i];
    const f = segment > 0 ? (d - distances[i]) / segment : 0;
    const a = centerline[i];
    const b = centerline[j];
    const fx = this.track.directionX(i);
    const fz = this.track.directionZ(i);
    const position: Vec3 = [a[0] + (b[0] - a[0]) * f + fz * side, 0, a[2] + (b[2] - a[2]) * f - fx * side];
    return { position, heading: atan2(fx, fz) };
  }

  private resetCar(car: CarState, tick: number): void {
    let slot: GridSlot;
    if (car.gatesPassed === 0) slot = this.gridSlot(car.gridSlot);
    else
      slot = this.pointOnTrack(
        this.track.distanceAt(this.gates[(car.gatesPassed - 1) % this.gates.length].index),
        0,
      );
    car.position[0] = slot.position[0];
    car.position[2] = slot.position[2];
    car.orientation = slot.heading;
    car.linearVelocity[0] = car.linearVelocity[1] = car.linearVelocity[2] = 0;
    car.angularVelocity = 0;
    car.steerAngle = 0;
    car.wrongWay = false;
    car.wrongWayTicks = 0;
    car.resets++;
    if (car.bot) {
      car.bot.stuckTicks = 0;
      car.bot.reverseTicks = 0;
      car.bot.avoidOffset = 0;
    }
    this.events.push({ kind: 'reset', tick, carId: car.id });
  }

  private material(kind: SurfaceKind): SurfaceMaterial {
    return this.race.materials[kind === 'ground' ? this.race.groundSurface : this.race.track.surface];
  }

  /** Grip and drag under the axle `along` metres ahead of the car's centre. */
  private wheelSurface(car: CarState, along: number, out: WheelSurface): void {
    const x = car.position[0] + sin(car.orientation) * along;
    const z = car.position[2] + cos(car.orientation) * along;
    const m = this.material(this.track.surfaceAt(x, z, car.trackSegment));
    out.grip = m.grip;
    out.rollingDrag = m.rollingDrag;
  }

  private keepInsideBBox(car: CarState): void {
    const [x0, , z0, x1, , z1] = this.race.bbox;
    const p = car.position;
    const v = car.linearVelocity;
    if (p[0] < x0) {
      p[0] = x0;
      v[0] = Math.max(0, v[0]);
    }
    if (p[0] > x1) {
      p[0] = x1;
      v[0] = Math.min(0, v[0]);
    }
    if (p[2] < z0) {
      p[2] = z0;
      v[2] = Math.max(0, v[2]);
    }
    if (p[2] > z1) {
      p[2] = z1;
      v[2] = Math.min(0, v[2]);
    }
  }

  private readonly location = emptyLocation();
  // Scratch of step(), kept between ticks so a step allocates as little as possible.
  private readonly decisions: (CarInput | null)[] = [];
  private start = new Float64Array(64);
  private teleported = new Uint8Array(16);
  private readonly front: WheelSurface = { grip: 1, rollingDrag: 1 };
  private readonly rear: WheelSurface = { grip: 1, rollingDrag: 1 };

  /** Everything that follows from position and velocity: frame, speeds, acceleration, track location. */
  private updateDerived(car: CarState, vx0: number, vz0: number): void {
    const v = car.linearVelocity;
    // + 0 turns −0 into 0, so a state that went through JSON hashes the same.
    car.position[0] += 0;
    car.position[1] += 0;
    car.position[2] += 0;
    v[0] += 0;
    v[1] += 0;
    v[2] += 0;
    car.angularVelocity += 0;
    car.orientation += 0;
    car.linearAcceleration[0] = (v[0] - vx0) / TICK_SECONDS + 0;
    car.linearAcceleration[1] = 0;
    car.linearAcceleration[2] = (v[2] - vz0) / TICK_SECONDS + 0;
    carFrame(car.position, car.orientation, car.frame);
    for (let i = 0; i < 16; i++) car.frame[i] += 0;
    car.speed = Math.hypot(v[0], v[1], v[2]);
    car.forwardSpeed = v[0] * sin(car.orientation) + v[2] * cos(car.orientation) + 0;
    const at = this.track.locate(car.position[0], car.position[2], car.trackSegment, this.location);
    car.trackSegment = at.segment;
    car.trackDistance = at.distance;
    car.lateralOffset = at.lateral + 0;
    car.surface = this.track.surfaceAt(car.position[0], car.position[2], at.segment);
    car.steerAngle += 0;
  }
}
