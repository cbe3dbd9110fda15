import { particleHash } from './particle-hash';
import { floatsPerParticle, maxEffectParticles, particleKind } from './particle-kinds';

/** What the emitters read of one car each frame (the simulation's `CarState`, in part). */
export interface EmitterCar {
  id: number;
  position: readonly number[];
  /** Yaw θ: forward is [sin θ, 0, cos θ]. */
  orientation: number;
  linearVelocity: readonly number[];
  /** |v| and its part along the heading, m/s: what is left is the tyres' sideways slip. */
  speed: number;
  forwardSpeed: number;
  touchingWall: boolean;
  /** Largest contact impulse of the last step, N·s. */
  impactImpulse: number;
  /** Tick the car finished, −1 while racing. */
  finishTick: number;
}

/** How many particles each emitter made in one call (the tests count them). */
export interface EmitterCounts {
  smoke: number;
  spark: number;
  confetti: number;
}

/** Sideways slip (m/s) above which the tyres smoke, and puffs a second per m/s of slip above it. */
export const smokeSlipThreshold = 1.5;
export const smokePerSlip = 40;
export const maxSmokePerSecond = 160;
/** Sparks a second while a car scrapes a wall, more with a harder knock; the scrape needs some speed. */
export const sparksPerSecond = 240;
export const sparksPerImpulse = 0.5;
export const maxSparksPerSecond = 900;
export const sparkMinSpeed = 2;
/** The finish's burst of confetti over the car, spread over `confettiSeconds`. */
export const confettiBurst = 900;
export const confettiSeconds = 1.5;

/** A car's sideways slip: the part of its speed across its heading. */
export function slipSpeed(car: Pick<EmitterCar, 'speed' | 'forwardSpeed'>): number {
  return Math.sqrt(Math.max(0, car.speed * car.speed - car.forwardSpeed * car.forwardSpeed));
}

/** Smoke puffs a second from a car with this slip. */
export function smokeRate(slip: number): number {
  return slip <= smokeSlipThreshold
    ? 0
    : Math.min(maxSmokePerSecond, smokePerSlip * (slip - smokeSlipThreshold));
}

/** Sparks a second from a car touching a wall (none below the scrape speed). */
export function sparkRate(car: Pick<EmitterCar, 'touchingWall' | 'speed' | 'impactImpulse'>): number {
  if (!car.touchingWall || car.speed < sparkMinSpeed) return 0;
  return Math.min(maxSparksPerSecond, sparksPerSecond + sparksPerImpulse * car.impactImpulse);
}

/**
 * The emitters of the race's effects (chapter 10, particle systems: an emitter creates particles with an initial state; the
 * lifespan is per kind): tyre smoke where a car slides, sparks where it scrapes a wall, confetti over
 * the player's car when it finishes. Particles go into a ring of `maxEffectParticles` slots (the oldest
 * is overwritten when it is full); each is written once, as it is born, and the GPU moves it from then
 * on. Emission follows the simulation's clock (a rate × the seconds since the last call, the fractions
 * carried over) and its random numbers come from a counter through `particleHash`, so the same race
 * gives the same particles.
 */
export class EffectEmitters {
  /** Slot → the time it dies (the live count; a slot of the past is free). */
  private readonly deathTimes = new Float64Array(maxEffectParticles).fill(Number.NEGATIVE_INFINITY);
  private head = 0;
  /** The latest of the death times: past it, no effect particle is alive (the GPU need not step them). */
  private latestDeath = Number.NEGATIVE_INFINITY;
  private readonly carries = new Map<string, number>();
  /** Cars seen finished, and when their confetti started. */
  private readonly finishes = new Map<number, number>();
  private readonly confettiThrown = new Map<number, number>();
  private counter = 0;
  private readonly seed: number;
  /** The particles born since the last `takeBorn`, 12 floats each, with their slots. */
  private born: { slot: number; data: Float32Array }[] = [];

  constructor(seed: number) {
    this.seed = seed >>> 0;
  }

  /** Empties the ring (after a jump of the clock: what was in the air no longer is). */
  reset(): void {
    this.deathTimes.fill(Number.NEGATIVE_INFINITY);
    this.head = 0;
    this.latestDeath = Number.NEGATIVE_INFINITY;
    this.carries.clear();
    this.finishes.clear();
    this.confettiThrown.clear();
    this.born = [];
  }

  /** True while some particle of the ring is alive at `time`. */
  anyAlive(time: number): boolean {
    return this.latestDeath > time;
  }

  /** Particles of the ring alive at `time`. */
  alive(time: number): number {
    if (!this.anyAlive(time)) return 0;
    let n = 0;
    for (const death of this.deathTimes) if (death > time) n++;
    return n;
  }

  /** The particles born since the last call (the GPU copies them into their slots). */
  takeBorn(): { slot: number; data: Float32Array }[] {
    const born = this.born;
    this.born = [];
    return born;
  }

  /** Emits what the cars make over the `dt` seconds ending at `time`; the player's car alone gets confetti. */
  emit(cars: readonly EmitterCar[], playerCarId: number, time: number, dt: number): EmitterCounts {
    const counts: EmitterCounts = { smoke: 0, spark: 0, confetti: 0 };
    if (dt <= 0) return counts;
    for (const car of cars) {
      const forward = [Math.sin(car.orientation), Math.cos(car.orientation)];
      const right = [forward[1], -forward[0]];
      const smoke = this.take(`smoke/${car.id}`, smokeRate(slipSpeed(car)) * dt);
      for (let i = 0; i < smoke; i++) {
        // Behind a rear wheel, drifting up with a fifth of the car's speed; the puffs of one frame are
        // spread back along the way the car came over it, so they trail instead of bunching.
        const side = this.random() < 0.5 ? -0.8 : 0.8;
        const back = (dt * (i + this.random())) / smoke;
        this.spawn(time, particleKind.smoke, 1.2 + this.random() * 0.8, 0.35, [
          car.position[0] - forward[0] * 2.3 + right[0] * side - car.linearVelocity[0] * back,
          0.3,
          car.position[2] - forward[1] * 2.3 + right[1] * side - car.linearVelocity[2] * back,
          car.linearVelocity[0] * 0.2 + this.spread(0.6),
          0.4 + this.random() * 0.4,
          car.linearVelocity[2] * 0.2 + this.spread(0.6),
        ]);
      }
      counts.smoke += smoke;
      const sparks = this.take(`spark/${car.id}`, sparkRate(car) * dt);
      for (let i = 0; i < sparks; i++) {
        const side = this.random() < 0.5 ? -0.9 : 0.9;
        const along = this.spread(1.8);
        const back = (dt * (i + this.random())) / sparks;
        this.spawn(time, particleKind.spark, 0.25 + this.random() * 0.35, 0.02, [
          car.position[0] + forward[0] * along + right[0] * side - car.linearVelocity[0] * back,
          0.3,
          car.position[2] + forward[1] * along + right[1] * side - car.linearVelocity[2] * back,
          -car.linearVelocity[0] * 0.25 + this.spread(4),
          1 + this.random() * 3,
          -car.linearVelocity[2] * 0.25 + this.spread(4),
        ]);
      }
      counts.spark += sparks;
      if (car.id === playerCarId && car.finishTick >= 0) {
        if (!this.finishes.has(car.id)) this.finishes.set(car.id, time - dt);
        // The burst's share due by now, less what was thrown: exactly `confettiBurst` in all.
        const share = Math.min(1, (time - this.finishes.get(car.id)!) / confettiSeconds);
        const due = Math.floor(confettiBurst * share + 1e-9);
        const confetti = due - (this.confettiThrown.get(car.id) ?? 0);
        this.confettiThrown.set(car.id, due);
        for (let i = 0; i < confetti; i++)
          this.spawn(time, particleKind.confetti, 4 + this.random() * 2, 0.07, [
            car.position[0] + this.spread(3),
            3.5 + this.random() * 2,
            car.position[2] + this.spread(3),
            this.spread(2.5),
            2 + this.random() * 3,
            this.spread(2.5),
          ]);
        counts.confetti += confetti;
      }
    }
    return counts;
  }

  /** The whole number of particles `amount` (plus the carried fraction) makes; the fraction is carried. */
  private take(key: string, amount: number): number {
    const total = (this.carries.get(key) ?? 0) + amount;
    const whole = Math.floor(total);
    this.carries.set(key, total - whole);
    return whole;
  }

  private spawn(time: number, kind: number, life: number, size: number, s: readonly number[]): void {
    const slot = this.head;
    this.head = (this.head + 1) % maxEffectParticles;
    this.deathTimes[slot] = time + life;
    this.latestDeath = Math.max(this.latestDeath, time + life);
    const data = new Float32Array(floatsPerParticle);
    data.set([s[0], s[1], s[2], kind, s[3], s[4], s[5], this.uint() & 0xffff, 0, life, size, 0]);
    this.born.push({ slot, data });
  }

  private uint(): number {
    return particleHash((this.seed ^ particleHash(this.counter++)) >>> 0);
  }

  /** In [0, 1). */
  private random(): number {
    return (this.uint() & 0xffffff) / 16777216;
  }

  /** In [−half, half). */
  private spread(half: number): number {
    return (this.random() * 2 - 1) * half;
  }
}
