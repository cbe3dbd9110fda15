import { atan2 } from '../math/arctangent';
import { cos, sin } from '../math/trig';
import type { Vec3 } from '../race/model';
import { type CarInput, neutralInput } from '../sim/inputs';
import type { World } from '../sim/world';
import { type CarState, copyCar, type WorldSnapshot } from '../sim/world-state';

/**
 * Client-side prediction and reconciliation of the player's own car (issue 4, "Client netcode"; the
 * scheme of Quake 3 and Source, as Gabriel Gambetta describes it). The client does not wait a round
 * trip to see its car react: it steps the same `World` code with its own inputs at once, stamping
 * each input with the tick it is applied at. When a snapshot of tick S arrives, the server's car at
 * S replaces the predicted one (the "acknowledged state") and the inputs from S on are simulated
 * again. With no loss and the same inputs at the same ticks the re-simulation gives exactly what was
 * predicted (error 0); otherwise the difference between the old and the new prediction is shown
 * away smoothly over about 100 ms when small, and snapped when large.
 *
 * The prediction world holds the own car only: walls and kerbs are predicted, other cars are not
 * (their contacts arrive with the next snapshot, as a correction).
 */

/** The part of a car the server sends: its pose and velocities (metres, radians, per second). */
export interface AuthoritativePose {
  position: Vec3;
  yaw: number;
  velocity: Vec3;
  yawRate: number;
}

export interface PredictorOptions {
  /** A world of the race with the own car in it (and no other), countdown 0: the car may always drive. */
  world: World;
  carId: number;
  /** Ticks of history kept to reconcile against (default 240: 4 s of round trip). */
  historyTicks?: number;
  /** Time constant of the visual correction, seconds (default 0.1). */
  smoothingSeconds?: number;
  /** A correction larger than this is snapped instead of smoothed, metres (default 4). */
  snapMetres?: number;
}

export interface ReconcileResult {
  /** Distance between the predicted and the server's position at the snapshot's tick, m. */
  errorMetres: number;
  /** Ticks simulated again from the snapshot to the predicted tick. */
  resimulatedTicks: number;
  /** True when the correction was too large to smooth (or there was nothing to compare with). */
  snapped: boolean;
}

function poseOf(car: CarState): AuthoritativePose {
  return {
    position: [car.position[0], car.position[1], car.position[2]],
    yaw: car.orientation,
    velocity: [car.linearVelocity[0], car.linearVelocity[1], car.linearVelocity[2]],
    yawRate: car.angularVelocity,
  };
}

/** Puts a pose into a car (the rest of its state stays: wheel spin, race progress…). */
function applyPose(car: CarState, pose: AuthoritativePose): void {
  car.position = [pose.position[0], pose.position[1], pose.position[2]];
  car.orientation = pose.yaw;
  car.linearVelocity = [pose.velocity[0], pose.velocity[1], pose.velocity[2]];
  car.angularVelocity = pose.yawRate;
  car.speed = Math.hypot(pose.velocity[0], pose.velocity[1], pose.velocity[2]);
  car.forwardSpeed = pose.velocity[0] * sin(pose.yaw) + pose.velocity[2] * cos(pose.yaw) + 0;
}

function wrapAngle(angle: number): number {
  return atan2(sin(angle), cos(angle));
}

export class Predictor {
  readonly carId: number;
  private readonly world: World;
  private readonly historyTicks: number;
  private readonly smoothingSeconds: number;
  private readonly snapMetres: number;
  /** Predicted car state after each tick (key: the tick the state is at). */
  private readonly states = new Map<number, CarState>();
  /** The input applied at each tick (key: the tick it was applied at, state t → t + 1). */
  private readonly inputs = new Map<number, CarInput>();
  private header: Omit<WorldSnapshot, 'cars' | 'tick'>;
  private predictedTick = 0;
  private started = false;
  /** Shown minus predicted pose: the correction still being smoothed away. */
  private offset: Vec3 = [0, 0, 0];
  private yawOffset = 0;

  constructor({
    world,
    carId,
    historyTicks = 240,
    smoothingSeconds = 0.1,
    snapMetres = 4,
  }: PredictorOptions) {
    const car = world.car(carId);
    if (!car) throw new Error(`net: predictor: the world has no car ${carId}`);
    if (world.cars().length !== 1)
      throw new Error(
        `net: predictor: the prediction world must hold the own car only, it has ${world.cars().length}`,
      );
    if (world.countdownTicks !== 0)
      throw new Error(
        `net: predictor: the prediction world needs countdownTicks 0, got ${world.countdownTicks}`,
      );
    this.world = world;
    this.carId = carId;
    this.historyTicks = historyTicks;
    this.smoothingSeconds = smoothingSeconds;
    this.snapMetres = snapMetres;
    const { cars: _cars, tick: _tick, ...header } = world.snapshot();
    this.header = header;
  }

  /** True once `reset` has put the car somewhere. */
  get isStarted(): boolean {
    return this.started;
  }

  /** The tick the predicted car is at (server tick numbering). */
  get tick(): number {
    return this.predictedTick;
  }

  /** The predicted car (uncorrected), at `tick`. */
  get car(): CarState {
    return this.ownCar();
  }

  /** The pose to draw: the prediction plus the part of the last correction not yet smoothed away. */
  shownPose(): AuthoritativePose {
    const pose = poseOf(this.ownCar());
    pose.position = [
      pose.position[0] + this.offset[0],
      pose.position[1] + this.offset[1],
      pose.position[2] + this.offset[2],
    ];
    pose.yaw += this.yawOffset;
    return pose;
  }

  /** The visual correction left, metres. */
  get correctionMetres(): number {
    return Math.hypot(this.offset[0], this.offset[1], this.offset[2]);
  }

  /** Starts (or restarts) prediction from the server's car at `tick`, forgetting all history. */
  reset(tick: number, pose: AuthoritativePose): void {
    const car = copyCar(this.ownCar());
    applyPose(car, pose);
    car.input = { ...neutralInput };
    this.restoreAt(tick, car);
    this.states.clear();
    this.inputs.clear();
    this.states.set(tick, copyCar(car));
    this.predictedTick = tick;
    this.offset = [0, 0, 0];
    this.yawOffset = 0;
    this.started = true;
  }

  /**
   * Applies the player's input at the predicted tick and steps once; returns the tick the input was
   * applied at (what the input message is stamped with).
   */
  step(input: CarInput): number {
    if (!this.started) throw new Error('net: predictor: step before reset (no server state yet)');
    const tick = this.predictedTick;
    this.inputs.set(tick, { ...input });
    this.world.setInput(this.carId, input);
    this.world.step();
    this.world.drainEvents();
    this.predictedTick = tick + 1;
    this.states.set(this.predictedTick, copyCar(this.ownCar()));
    this.forget(this.predictedTick - this.historyTicks);
    return tick;
  }

  /** The input applied at a tick, if it is still in the history. */
  inputAt(tick: number): CarInput | undefined {
    return this.inputs.get(tick);
  }

  /**
   * Takes the server's car at `serverTick` as the truth: restores it, simulates the inputs since again
   * and keeps the jump between the old and new prediction as a visual offset (small) or drops it (large).
   * A snapshot from past the prediction (the client fell behind) or from before the history restarts.
   */
  reconcile(serverTick: number, pose: AuthoritativePose): ReconcileResult {
    const predictedAtServerTick = this.states.get(serverTick);
    if (!this.started || !predictedAtServerTick || serverTick > this.predictedTick) {
      const previous = this.started ? poseOf(this.ownCar()) : null;
      this.reset(serverTick, pose);
      const moved = previous ? Math.hypot(...subtract(previous.position, pose.position)) : 0;
      return { errorMetres: moved, resimulatedTicks: 0, snapped: true };
    }
    const errorMetres = Math.hypot(...subtract(predictedAtServerTick.position, pose.position));
    const before = poseOf(this.ownCar());
    const target = this.predictedTick;
    const car = copyCar(predictedAtServerTick);
    applyPose(car, pose);
    this.restoreAt(serverTick, car);
    this.states.set(serverTick, copyCar(car));
    let input = this.inputs.get(serverTick - 1) ?? car.input;
    for (let tick = serverTick; tick < target; tick++) {
      input = this.inputs.get(tick) ?? input;
      this.world.setInput(this.carId, input);
      this.world.step();
      this.world.drainEvents();
      this.states.set(tick + 1, copyCar(this.ownCar()));
    }
    this.predictedTick = target;
    // Older history can never be reconciled against again (snapshots arrive in order).
    this.forget(serverTick);
    const after = poseOf(this.ownCar());
    const jump = subtract(before.position, after.position);
    const shownOffset: Vec3 = [this.offset[0] + jump[0], this.offset[1] + jump[1], this.offset[2] + jump[2]];
    const snapped = Math.hypot(...shownOffset) > this.snapMetres;
    if (snapped) {
      this.offset = [0, 0, 0];
      this.yawOffset = 0;
    } else {
      this.offset = shownOffset;
      this.yawOffset = wrapAngle(this.yawOffset + before.yaw - after.yaw);
    }
    return { errorMetres, resimulatedTicks: target - serverTick, snapped };
  }

  /** Lets dt seconds of the visual correction decay (exponentially, time constant `smoothingSeconds`). */
  decay(dtSeconds: number): void {
    if (!(dtSeconds > 0)) return;
    const keep = Math.exp(-dtSeconds / this.smoothingSeconds);
    this.offset = [this.offset[0] * keep, this.offset[1] * keep, this.offset[2] * keep];
    this.yawOffset *= keep;
    if (this.correctionMetres < 1e-4 && Math.abs(this.yawOffset) < 1e-5) {
      this.offset = [0, 0, 0];
      this.yawOffset = 0;
    }
  }

  private ownCar(): CarState {
    const car = this.world.car(this.carId);
    if (!car) throw new Error(`net: predictor: car ${this.carId} left the prediction world`);
    return car;
  }

  private restoreAt(tick: number, car: CarState): void {
    this.world.restore({ ...this.header, tick, cars: [car] });
    this.world.setInput(this.carId, car.input);
  }

  private forget(beforeTick: number): void {
    for (const tick of this.states.keys()) if (tick < beforeTick) this.states.delete(tick);
    // Inputs are kept one tick longer: the input in force at the oldest state.
    for (const tick of this.inputs.keys()) if (tick < beforeTick - 1) this.inputs.delete(tick);
  }
}

function subtract(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/**
 * The server tick at which other cars are shown: the estimated server tick now minus the
 * interpolation delay (the Source engine's 100 ms), so two snapshots usually surround it.
 */
export function interpolationTick(estimatedServerTick: number, delayMs = 100, tickRate = 60): number {
  return estimatedServerTick - (delayMs / 1000) * tickRate;
}

/**
 * How far ahead of the server's tick now the own car is predicted, ticks (fractional): the time an
 * input needs to reach the server (half the round trip) and a safety margin for jitter, so inputs
 * arrive before their tick.
 */
export function predictionLeadTicks(rttMs: number, jitterMs: number, tickRate = 60, marginTicks = 2): number {
  return ((rttMs / 2 + 2 * jitterMs) / 1000) * tickRate + marginTicks;
}

/** The whole tick the own car is predicted to: the server's tick now plus the lead, rounded up. */
export function predictionTargetTick(
  estimatedServerTick: number,
  rttMs: number,
  jitterMs: number,
  tickRate = 60,
  marginTicks = 2,
): number {
  return Math.ceil(estimatedServerTick + predictionLeadTicks(rttMs, jitterMs, tickRate, marginTicks));
}
