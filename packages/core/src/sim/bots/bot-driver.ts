import { atan } from '../../math/arctangent';
import { cos as cosine, sin as sine, tan } from '../../math/trig';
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
/** Centre-to-centre distance across at which two cars side by side touch (or nearly), metres. */
const TOUCHING_SIDE = 2.6;
/** Least centre-to-centre distance across that lets a car pass another (a car's width and a margin), metres. */
const PASS_SEPARATION = 2.4;
/** Sideways speed of a bot's shift off the line while it passes, m/s (and back, when clear). */
const SHIFT_RATE = 5;
const RETURN_RATE = 2;

/** The range of sideways shifts off the line (metres, > 0 left) that stay clear of walls and poles. */
interface PassBand {
  lo: number;
  hi: number;
}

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
 * The shifts off the line that keep a car clear at every point of the line from where it is to
 * `ahead` metres on: the intersection of the free-room bands (free-room.ts) of those points, each
 * less the line's offset there. A path shifted by more would meet a tunnel's mouth or a wall on the
 * kerb before it could move back; checking only the point it steers to is how a pass ran into one.
 */
function passBand(ctx: BotContext, car: CarState, ahead: number): PassBand {
  const { track, line } = ctx;
  const n = line.count;
  let i = car.trackSegment;
  let lo = -line.passRight[i] - line.offset[i];
  let hi = line.passLeft[i] - line.offset[i];
  let travelled = -track.ahead(track.distanceAt(i), car.trackDistance);
  for (let guard = 0; guard < n && travelled < ahead; guard++) {
    const j = (i + 1) % n;
    travelled += track.ahead(track.distanceAt(i), track.distanceAt(j)) || track.length;
    lo = Math.max(lo, -line.passRight[j] - line.offset[j]);
    hi = Math.min(hi, line.passLeft[j] - line.offset[j]);
    i = j;
  }
  // The line lies inside every band, so 0 is always allowed; guard against rounding anyway.
  return { lo: Math.min(0, lo), hi: Math.max(0, hi) };
}

/**
 * The sideways shift (metres, > 0 left) that passes the nearest car ahead in our path, and the
 * speed to hold if there is no room; 0 and Infinity when the way is clear. Shifts stay within
 * `band`; where the pass would need more, the car behind holds back instead.
 */
function avoidance(
  ctx: BotContext,
  car: CarState,
  sin: number,
  cos: number,
  band: PassBand,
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
      const wanted = other.lateralOffset + pass - ctx.line.offset[other.trackSegment];
      shift = Math.max(band.lo, Math.min(band.hi, wanted));
      // Side by side and touching, or with no room to move away (a wall ahead), the car behind
      // yields: it drops back to pass later rather than lean on the other, which pushed one of the
      // two off the road in a bend or into a tunnel's wall.
      const apart = Math.abs(ctx.line.offset[other.trackSegment] + shift - other.lateralOffset);
      if (ahead > 0 && (Math.abs(side) < TOUCHING_SIDE || apart < PASS_SEPARATION)) {
        const theirs = other.linearVelocity[0] * sin + other.linearVelocity[2] * cos;
        speedCap = Math.min(speedCap, Math.max(0, theirs - 1));
      }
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
    const roomLeft = ctx.line.passLeft[other.trackSegment] - other.lateralOffset;
    const roomRight = ctx.line.passRight[other.trackSegment] + other.lateralOffset;
    const pass = roomLeft >= roomRight ? 3.4 : -3.4;
    const wanted = other.lateralOffset + pass - ctx.line.offset[other.trackSegment];
    shift = Math.max(band.lo, Math.min(band.hi, wanted));
    const room = Math.max(roomLeft, roomRight);
    const apart = Math.abs(ctx.line.offset[other.trackSegment] + shift - other.lateralOffset);
    const blocked = room < 3.2 || apart < PASS_SEPARATION;
    if (blocked || (ahead < 6 + closing * 0.6 && Math.abs(side) < 2.2)) speedCap = Math.max(0, theirs - 1);
  }
  return { shift, speedCap };
}

/** The bot's input for this tick; updates its mind. */
export function botInput(ctx: BotContext, car: CarState, bot: BotState): CarInput {
  const sin = sine(car.orientation);
  const cos = cosine(car.orientation);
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

  // The shift may use the free room of every point up to a second of driving ahead (and the
  // point steered to): enough to be back on the line before a wall, at the rate it moves back.
  const lookAhead = 5 + 0.32 * Math.abs(u);
  const band = passBand(ctx, car, Math.max(lookAhead, 8 + Math.abs(u)));
  const { shift, speedCap } = avoidance(ctx, car, sin, cos, band);
  const shiftRate = (shift !== 0 ? SHIFT_RATE : RETURN_RATE) * ctx.dt;
  bot.avoidOffset += Math.max(-shiftRate, Math.min(shiftRate, shift - bot.avoidOffset));
  bot.avoidOffset = Math.max(band.lo, Math.min(band.hi, bot.avoidOffset));

  // Pure pursuit of the racing line, shifted by the avoidance offset.
  const target = pointAhead(ctx, car, lookAhead, { x: 0, z: 0, index: 0, speed: 0 });
  const line = ctx.line;
  const lateral =
    Math.max(
      -line.passRight[target.index],
      Math.min(line.passLeft[target.index], line.offset[target.index] + bot.avoidOffset),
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
  else wheelAngle = atan((2 * left * wheelbase) / (distance * distance));
  // Counter-steer a slide: yaw faster than the path needs means the tail is coming round.
  const pathYawRate = (u * tan(wheelAngle)) / wheelbase;
  wheelAngle -= 0.08 * (car.angularVelocity - pathYawRate);
  let steer = -wheelAngle / lock + bot.steerNoise;
  steer = Math.max(-1, Math.min(1, steer));

  // Speed: the profile here and a little ahead, scaled by skill, capped behind a slower car.
  const here = pointAhead(ctx, car, 0, { x: 0, z: 0, index: 0, speed: 0 });
  const soon = pointAhead(ctx, car, Math.abs(u) * 0.35 + 2, { x: 0, z: 0, index: 0, speed: 0 });
  let targetSpeed = Math.min(here.speed, soon.speed) * skillSpeedFactor(skill);
  if (finished) targetSpeed *= 0.6;
  // The line's speeds are for the line: a path shifted off it to pass is tighter through a bend.
  targetSpeed *= Math.max(0.7, 1 - 0.05 * Math.abs(bot.avoidOffset));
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
    // Stuck off the road (against a fence, in a ditch), reversing rarely helps: reset at once.
    if (bot.recoveries > RECOVERIES_BEFORE_RESET || car.wrongWay || car.surface === 'ground') {
      reset = true;
      bot.recoveries = 0;
    } else {
      bot.reverseTicks = REVERSE_TICKS;
    }
  }
  return { throttle, brake, steer, handbrake: false, reset };
}
