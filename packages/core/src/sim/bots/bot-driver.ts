import { nextFloat } from '../../random/prng';
import type { CarInput } from '../inputs';
import type { TrackIndex } from '../physics/surface';
import type { BotState, CarState } from '../world-state';
import type { RacingLine } from './racing-line';

/**
 * A bot driver: pure pursuit of a point ahead on the racing line (the steering that would bring the
 * car onto an arc through it), a speed target from the line's profile scaled by skill, a sideways
 * shift to pass or avoid a car ahead, and a recovery routine (reverse out, then ask for a reset)
 * when it is stuck. Everything it remembers lives in its BotState, so snapshots cover it.
 */

export interface BotContext {
  track: TrackIndex;
  line: RacingLine;
  cars: readonly CarState[];
  dt: number;
}

/** A bot's initial mind. */
export function newBotState(skill: number, random: BotState['random']): BotState {
  return {
    skill: Math.min(1, Math.max(0, skill)),
    random,
    avoidOffset: 0,
    steerNoise: 0,
    stuckTicks: 0,
    reverseTicks: 0,
    recoveries: 0,
    recoveryGate: 0,
  };
}

/** Fraction of the line's target speed a bot of this skill drives at. */
export function skillSpeedFactor(skill: number): number {
  return 0.72 + 0.28 * skill;
}

const STUCK_SPEED = 1.5;
const STUCK_TICKS = 40;
const REVERSE_TICKS = 50;
const RECOVERIES_BEFORE_RESET = 2;
/** Centre-to-centre distance a bot keeps from a car beside it, metres. */
const ALONGSIDE_GAP = 3.2;

interface LinePoint {
  x: number;
  z: number;
  index: number;
  speed: number;
}

/** The racing-line point `ahead` metres along the track from a car's location. */
function pointAhead(ctx: BotContext, car: CarState, ahead: number, out: LinePoint): LinePoint {
  const { track, line } = ctx;
  const n = line.count;
  let i = car.trackSegment;
  let travelled = -track.ahead(track.distanceAt(i), car.trackDistance);
  // Walk forward segment by segment until the target distance falls inside one.
  for (let guard = 0; guard < n; guard++) {
    const j = (i + 1) % n;
    const segment = track.ahead(track.distanceAt(i), track.distanceAt(j)) || track.length;
    if (travelled + segment >= ahead) {
      const f = Math.min(1, Math.max(0, (ahead - travelled) / segment));
      out.x = line.x[i] + (line.x[j] - line.x[i]) * f;
      out.z = line.z[i] + (line.z[j] - line.z[i]) * f;
      out.speed = line.speed[i] + (line.speed[j] - line.speed[i]) * f;
      out.index = f < 0.5 ? i : j;
      return out;
    }
    travelled += segment;
    i = j;
  }
  out.x = line.x[i];
  out.z = line.z[i];
  out.speed = line.speed[i];
  out.index = i;
  return out;
}

/**
 * The sideways shift (metres, > 0 left) that passes the nearest car ahead in our path, and the
 * speed to hold if there is no room; 0 and Infinity when the way is clear.
 */
function avoidance(
  ctx: BotContext,
  car: CarState,
  sin: number,
  cos: number,
): { shift: number; speedCap: number } {
  let nearest = Number.POSITIVE_INFINITY;
  let shift = 0;
  let speedCap = Number.POSITIVE_INFINITY;
  const u = car.forwardSpeed;
  for (const other of ctx.cars) {
    if (other === car) continue;
    const dx = other.position[0] - car.position[0];
    const dz = other.position[2] - car.position[2];
    const ahead = dx * sin + dz * cos;
    const side = dx * cos - dz * sin;
    // A car alongside (overlapping lengthwise, closer than a car's width of daylight): move away
    // from it rather than follow the line into its side, which is how two bots lean on each other.
    if (Math.abs(ahead) < car.spec.length && Math.abs(side) < ALONGSIDE_GAP && Math.abs(ahead) < nearest) {
      nearest = Math.abs(ahead);
      const pass = side > 0 ? -ALONGSIDE_GAP : ALONGSIDE_GAP;
      shift = other.lateralOffset + pass - ctx.line.offset[other.trackSegment];
      continue;
    }
    if (ahead <= 0 || ahead > 25) continue;
    if (Math.abs(side) > 3.2) continue;
    const theirs = other.linearVelocity[0] * sin + other.linearVelocity[2] * cos;
    const closing = u - theirs;
    if (closing < 0.5 && ahead > 7) continue;
    if (ahead >= nearest) continue;
    nearest = ahead;
    // Pass on the side where the track has more room beside the other car.
    const halfWidth = ctx.line.limit[other.trackSegment] + 1.2;
    const roomLeft = halfWidth - other.lateralOffset;
    const roomRight = halfWidth + other.lateralOffset;
    const pass = roomLeft >= roomRight ? 3.4 : -3.4;
    shift = other.lateralOffset + pass - ctx.line.offset[other.trackSegment];
    const room = Math.max(roomLeft, roomRight);
    if (room < 3.2 || (ahead < 6 + closing * 0.6 && Math.abs(side) < 2.2)) speedCap = Math.max(0, theirs - 1);
  }
  return { shift, speedCap };
}

/** The bot's input for this tick; updates its mind. */
export function botInput(ctx: BotContext, car: CarState, bot: BotState): CarInput {
  const sin = Math.sin(car.orientation);
  const cos = Math.cos(car.orientation);
  const u = car.forwardSpeed;
  const skill = bot.skill;
  const finished = car.finishTick >= 0 || car.dnf;

  // Recovery: reversing out of a wall, steering the other way.
  if (bot.reverseTicks > 0) {
    bot.reverseTicks--;
    const target = pointAhead(ctx, car, 8, { x: 0, z: 0, index: 0, speed: 0 });
    const side = (target.x - car.position[0]) * cos - (target.z - car.position[2]) * sin;
    return { throttle: 0, brake: 1, steer: side > 0 ? 1 : -1, handbrake: false, reset: false };
  }

  // Imperfect drivers carry a slowly wandering steering error (their own random stream).
  const kick = (nextFloat(bot.random) - 0.5) * 0.5 * (1 - skill);
  bot.steerNoise = bot.steerNoise * 0.97 + kick * 0.3;

  const { shift, speedCap } = avoidance(ctx, car, sin, cos);
  const shiftRate = (shift !== 0 ? 5 : 2) * ctx.dt;
  bot.avoidOffset += Math.max(-shiftRate, Math.min(shiftRate, shift - bot.avoidOffset));

  // Pure pursuit of the racing line, shifted by the avoidance offset.
  const lookAhead = 5 + 0.32 * Math.abs(u);
  const target = pointAhead(ctx, car, lookAhead, { x: 0, z: 0, index: 0, speed: 0 });
  const line = ctx.line;
  const lateral =
    Math.max(
      -line.limit[target.index] - 1.2,
      Math.min(line.limit[target.index] + 1.2, line.offset[target.index] + bot.avoidOffset),
    ) - line.offset[target.index];
  const tx = target.x + line.normalX[target.index] * lateral - car.position[0];
  const tz = target.z + line.normalZ[target.index] * lateral - car.position[2];
  const forward = tx * sin + tz * cos;
  const left = tx * cos - tz * sin;
  const distance = Math.hypot(tx, tz) || 1;
  const wheelbase = car.spec.centreToFrontAxle + car.spec.centreToRearAxle;
  const lock = car.spec.maxSteerAngle / (1 + Math.abs(u) / car.spec.steerFalloffSpeed);
  let wheelAngle: number;
  if (forward <= 0) wheelAngle = left >= 0 ? lock : -lock;
  else wheelAngle = Math.atan((2 * left * wheelbase) / (distance * distance));
  // Counter-steer a slide: yaw faster than the path needs means the tail is coming round.
  const pathYawRate = (u * Math.tan(wheelAngle)) / wheelbase;
  wheelAngle -= 0.08 * (car.angularVelocity - pathYawRate);
  let steer = -wheelAngle / lock + bot.steerNoise;
  steer = Math.max(-1, Math.min(1, steer));

  // Speed: the profile here and a little ahead, scaled by skill, capped behind a slower car.
  const here = pointAhead(ctx, car, 0, { x: 0, z: 0, index: 0, speed: 0 });
  const soon = pointAhead(ctx, car, Math.abs(u) * 0.35 + 2, { x: 0, z: 0, index: 0, speed: 0 });
  let targetSpeed = Math.min(here.speed, soon.speed) * skillSpeedFactor(skill);
  if (finished) targetSpeed *= 0.6;
  targetSpeed = Math.min(targetSpeed, speedCap);
  // Off the road the line's speed is not safe: slow down to rejoin.
  if (car.surface === 'ground') targetSpeed = Math.min(targetSpeed, 18);
  const error = targetSpeed - u;
  let throttle = 0;
  let brake = 0;
  if (error > 0) throttle = Math.min(1, 0.25 + error * 0.4);
  else if (error < -0.8) brake = Math.min(1, -error * 0.25);
  // Traction control: ease off while the car slides sideways.
  const slide = Math.abs(car.linearVelocity[0] * cos - car.linearVelocity[2] * sin);
  if (slide > 2.5) throttle *= 0.5;

  // Stuck: nearly still although it wants to go. Reverse out; after repeated tries, reset.
  let reset = false;
  // Waiting behind a stopped car counts too (its speed cap is what holds it): two cars that wait
  // for each other would otherwise never move again.
  if (!finished && Math.abs(u) < STUCK_SPEED && (targetSpeed > 3 || speedCap < 3)) bot.stuckTicks++;
  else bot.stuckTicks = Math.max(0, bot.stuckTicks - 2);
  if (bot.recoveryGate !== car.gatesPassed) {
    bot.recoveries = 0;
    bot.recoveryGate = car.gatesPassed;
  }
  if (bot.stuckTicks > STUCK_TICKS || (car.wrongWay && car.wrongWayTicks >= 45 && !finished)) {
    bot.stuckTicks = 0;
    bot.recoveries++;
    if (bot.recoveries > RECOVERIES_BEFORE_RESET || car.wrongWay) {
      reset = true;
      bot.recoveries = 0;
    } else {
      bot.reverseTicks = REVERSE_TICKS;
    }
  }
  return { throttle, brake, steer, handbrake: false, reset };
}
