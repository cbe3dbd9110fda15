/**
 * What the race sounds like, as numbers: the engine's pitch and load from the car's speed and throttle,
 * the tyres' squeal from their slip, an impact's loudness from a contact's jolt, the countdown's beeps.
 * Pure functions of the car's state, so they are tested without an audio device; audio/race-audio.ts
 * feeds them to the Web Audio graph each frame.
 */

/** The engine at rest, Hz (the oscillator's fundamental: two firings a turn of a four-cylinder at idle). */
export const idleHz = 45;
/** The engine at the top of a gear, Hz. */
export const redlineHz = 190;
/** Gears the pitch climbs through up to the car's top speed; each shift drops it back. */
export const gearCount = 5;
/** Fraction of the idle-to-redline span where a gear starts (after the shift the engine has slowed). */
const gearStartFraction = 0.35;

export interface EngineTone {
  /** The engine's fundamental, Hz. */
  frequencyHz: number;
  /** Loudness in [0, 1]: louder under throttle and at high revs. */
  gain: number;
  /** The low-pass filter's cutoff, Hz: a loaded engine sounds brighter. */
  cutoffHz: number;
  /** The gear the pitch is in, 1-based (0 at rest). */
  gear: number;
}

/**
 * The engine's tone at `speed` (m/s, any direction) with `throttle` in [0, 1], for a car whose engine
 * gives out at `topSpeed` (CarSpec.engineCutoffSpeed). The speed range is split in `gearCount` equal
 * gears; within each the pitch rises from `gearStartFraction` of the span to the redline, so the pitch
 * at any speed above rest is above idle, and rises with speed inside a gear.
 */
export function engineTone(speed: number, throttle: number, topSpeed: number): EngineTone {
  const load = Math.min(1, Math.max(0, Number.isFinite(throttle) ? throttle : 0));
  const relative = topSpeed > 0 && Number.isFinite(speed) ? Math.min(1, Math.abs(speed) / topSpeed) : 0;
  if (relative === 0)
    return { frequencyHz: idleHz, gain: 0.25 + 0.25 * load, cutoffHz: 600 + 1400 * load, gear: 0 };
  const gearSpan = 1 / gearCount;
  const gear = Math.min(gearCount, Math.floor(relative / gearSpan) + 1);
  const inGear = (relative - (gear - 1) * gearSpan) / gearSpan;
  // First gear starts from idle itself (the clutch lets the car pull away); the others after a shift.
  const from = gear === 1 ? 0 : gearStartFraction;
  const revs = from + (1 - from) * inGear;
  return {
    frequencyHz: idleHz + (redlineHz - idleHz) * revs,
    gain: 0.3 + 0.35 * load + 0.2 * revs,
    cutoffHz: 600 + 1400 * load + 1200 * revs,
    gear,
  };
}

/**
 * The tyres' squeal in [0, 1] from their slip: the speed across the car's heading (`speed` is |v|,
 * `forwardSpeed` its component along the heading), silent below a drift of 2 m/s and full at 10 m/s.
 */
export function squealLevel(speed: number, forwardSpeed: number): number {
  const sideways = Math.sqrt(Math.max(0, speed * speed - forwardSpeed * forwardSpeed));
  return Math.min(1, Math.max(0, (sideways - 2) / 8));
}

/**
 * An impact's loudness in [0, 1] from the car's acceleration over the last tick, m/s²: the engine and
 * brakes give at most about 12 m/s² (braking force / mass), so anything past 25 m/s² is a contact.
 * Full at 150 m/s² (a head-on stop from 9 km/h within one tick).
 */
export function impactLevel(accelerationMagnitude: number): number {
  if (!Number.isFinite(accelerationMagnitude)) return 0;
  return Math.min(1, Math.max(0, (accelerationMagnitude - 25) / 125));
}

/** The countdown's beep for a call of the race HUD ("3", "2", "1" low, "GO" an octave up), Hz; null for none. */
export function countdownBeepHz(call: string | null): number | null {
  if (call === null) return null;
  return call === 'GO' ? 880 : 440;
}
