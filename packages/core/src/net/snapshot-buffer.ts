import { atan2 } from '../math/arctangent';
import { cos, sin } from '../math/trig';
import type { Vec3 } from '../race/model';
import type { NetCarState, NetSnapshotState } from './messages';
import { dequantiseAngularVelocity, dequantisePosition, dequantiseVelocity, dequantiseYaw } from './quantise';

/**
 * The remote cars as the client shows them: a short buffer of snapshots, sampled about 100 ms in the
 * past (the Source engine's default interpolation delay) so there are usually two snapshots around
 * the shown time to interpolate between. When snapshots stop, cars are extrapolated along their
 * velocity for at most 250 ms, then held, rather than flying off.
 */

/** A car's pose in metres and radians (dequantised). */
export interface CarPose {
  id: number;
  position: Vec3;
  /** Yaw, book convention (forward = [sin θ, 0, cos θ]). */
  yaw: number;
  velocity: Vec3;
  yawRate: number;
  lap: number;
  checkpoint: number;
  rank: number;
  flags: number;
}

export interface SnapshotBufferOptions {
  /** Snapshots kept. */
  capacity?: number;
  /** Ticks per second of the server's simulation. */
  tickRate?: number;
  /** Longest extrapolation past the newest snapshot, ms. */
  maxExtrapolationMs?: number;
}

/** A quantised car to a pose in metres and radians. */
export function carPose(car: NetCarState): CarPose {
  return {
    id: car.id,
    position: [dequantisePosition(car.x), dequantisePosition(car.y), dequantisePosition(car.z)],
    yaw: dequantiseYaw(car.yaw),
    velocity: [dequantiseVelocity(car.vx), dequantiseVelocity(car.vy), dequantiseVelocity(car.vz)],
    yawRate: dequantiseAngularVelocity(car.yawRate),
    lap: car.lap,
    checkpoint: car.checkpoint,
    rank: car.rank,
    flags: car.flags,
  };
}

function lerp(a: number, b: number, t: number): number {
  return a + (b - a) * t;
}

/** Interpolates an angle the short way round. */
function lerpAngle(a: number, b: number, t: number): number {
  const delta = atan2(sin(b - a), cos(b - a));
  return a + delta * t;
}

export class SnapshotBuffer {
  private readonly capacity: number;
  private readonly tickRate: number;
  private readonly maxExtrapolationTicks: number;
  private readonly entries: { tick: number; poses: Map<number, CarPose> }[] = [];

  constructor({ capacity = 32, tickRate = 60, maxExtrapolationMs = 250 }: SnapshotBufferOptions = {}) {
    this.capacity = capacity;
    this.tickRate = tickRate;
    this.maxExtrapolationTicks = (maxExtrapolationMs / 1000) * tickRate;
  }

  /** Adds a snapshot (older or duplicate ticks than the newest are ignored). */
  push(snapshot: NetSnapshotState): void {
    const newest = this.entries.at(-1);
    if (newest && snapshot.tick <= newest.tick) return;
    this.entries.push({
      tick: snapshot.tick,
      poses: new Map(snapshot.cars.map((car) => [car.id, carPose(car)])),
    });
    if (this.entries.length > this.capacity) this.entries.shift();
  }

  clear(): void {
    this.entries.length = 0;
  }

  get newestTick(): number | undefined {
    return this.entries.at(-1)?.tick;
  }

  get size(): number {
    return this.entries.length;
  }

  /** True when `tick` is past the newest snapshot (the shown cars are being extrapolated). */
  isExtrapolating(tick: number): boolean {
    const newest = this.entries.at(-1);
    return newest !== undefined && tick > newest.tick;
  }

  /**
   * Every car at the fractional server tick `tick` (for rendering: the estimated server tick minus
   * the interpolation delay). Cars only in the newer snapshot appear, cars only in the older vanish.
   */
  sample(tick: number): CarPose[] {
    const entries = this.entries;
    if (entries.length === 0) return [];
    const newest = entries[entries.length - 1];
    if (tick >= newest.tick) {
      const ahead = Math.min(tick - newest.tick, this.maxExtrapolationTicks) / this.tickRate;
      return [...newest.poses.values()].map((pose) => extrapolate(pose, ahead));
    }
    if (tick <= entries[0].tick) return [...entries[0].poses.values()].map(copyPose);
    let index = entries.length - 2;
    while (index > 0 && entries[index].tick > tick) index--;
    const from = entries[index];
    const to = entries[index + 1];
    const t = (tick - from.tick) / (to.tick - from.tick);
    const poses: CarPose[] = [];
    for (const [id, end] of to.poses) {
      const start = from.poses.get(id);
      poses.push(start ? interpolate(start, end, t) : copyPose(end));
    }
    return poses;
  }
}

function copyPose(pose: CarPose): CarPose {
  return { ...pose, position: [...pose.position], velocity: [...pose.velocity] };
}

function interpolate(a: CarPose, b: CarPose, t: number): CarPose {
  return {
    ...b,
    position: [
      lerp(a.position[0], b.position[0], t),
      lerp(a.position[1], b.position[1], t),
      lerp(a.position[2], b.position[2], t),
    ],
    yaw: lerpAngle(a.yaw, b.yaw, t),
    velocity: [
      lerp(a.velocity[0], b.velocity[0], t),
      lerp(a.velocity[1], b.velocity[1], t),
      lerp(a.velocity[2], b.velocity[2], t),
    ],
    yawRate: lerp(a.yawRate, b.yawRate, t),
  };
}

function extrapolate(pose: CarPose, seconds: number): CarPose {
  const [vx, vy, vz] = pose.velocity;
  return {
    ...copyPose(pose),
    position: [
      pose.position[0] + vx * seconds,
      pose.position[1] + vy * seconds,
      pose.position[2] + vz * seconds,
    ],
    yaw: pose.yaw + pose.yawRate * seconds,
  };
}
