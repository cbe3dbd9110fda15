import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultArcadeSpec } from '../../src/sim/car-spec';
import { ContactSolver, type RigidCar } from '../../src/sim/physics/contacts';
import { StaticFixtures } from '../../src/sim/physics/static-fixtures';
import { dragStripRace } from './helpers/races';

/**
 * The contact step's broad phase may leave a car out of planck only when it cannot touch anything
 * this tick. So: after any step, two cars overlap only if planck solved them together, and a car is
 * across the wall's face only if planck saw it touch the wall (continuous collision against walls).
 */

const dt = 1 / 60;
const race = dragStripRace({ wallX: 0 });
const statics = new StaticFixtures(race);

function car(x: number, z: number, heading: number, vx: number, vz: number, omega: number): RigidCar {
  return {
    position: [x, 0, z],
    orientation: heading,
    linearVelocity: [vx, 0, vz],
    angularVelocity: omega,
    spec: { ...defaultArcadeSpec },
  };
}

/** Overlap depth of two car boxes by separating axes (≤ 0: apart). */
function overlap(a: RigidCar, b: RigidCar): number {
  const axes = [a, b].flatMap((c) => [
    [Math.sin(c.orientation), Math.cos(c.orientation)],
    [Math.cos(c.orientation), -Math.sin(c.orientation)],
  ]);
  const extent = (c: RigidCar, ux: number, uz: number) =>
    (c.spec.length / 2) * Math.abs(Math.sin(c.orientation) * ux + Math.cos(c.orientation) * uz) +
    (c.spec.width / 2) * Math.abs(Math.cos(c.orientation) * ux - Math.sin(c.orientation) * uz);
  let depth = Number.POSITIVE_INFINITY;
  for (const [ux, uz] of axes) {
    const d = (b.position[0] - a.position[0]) * ux + (b.position[2] - a.position[2]) * uz;
    depth = Math.min(depth, extent(a, ux, uz) + extent(b, ux, uz) - Math.abs(d));
  }
  return depth;
}

const speed = fc.double({ min: -60, max: 60, noNaN: true });
const spin = fc.double({ min: -6, max: 6, noNaN: true });
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** A spin of 6 to 15 rad/s either way: a corner 2.4 m out sweeps 0.24 to 0.6 m in a tick. */
const fastSpin = fc.oneof(
  fc.double({ min: 6, max: 15, noNaN: true }),
  fc.double({ min: -15, max: -6, noNaN: true }),
);
const slip = fc.double({ min: -20, max: 20, noNaN: true });

/** Where `c` would be after a tick of free motion (no contacts): what the broad phase must foresee. */
function movedFreely(c: RigidCar): RigidCar {
  return {
    ...c,
    position: [c.position[0] + c.linearVelocity[0] * dt, 0, c.position[2] + c.linearVelocity[2] * dt],
    orientation: c.orientation + c.angularVelocity * dt,
  };
}

/**
 * The distance along `bearing` at which car b (heading hb) first touches car a: overlap only falls
 * as b moves out along a ray from a's centre (each separating-axis term is non-increasing), so
 * bisection finds the contact distance to well under a millimetre.
 */
function touchingDistance(a: RigidCar, bearing: number, hb: number): number {
  let inside = 0;
  let outside = 10; // more than the two half diagonals together: always apart
  while (outside - inside > 1e-7) {
    const t = (inside + outside) / 2;
    const b = car(a.position[0] + t * Math.sin(bearing), a.position[2] + t * Math.cos(bearing), hb, 0, 0, 0);
    if (overlap(a, b) > 0) inside = t;
    else outside = t;
  }
  return outside;
}

/**
 * Car b placed `gap` beyond touching car a along `bearing`, closing on it by `approach` metres this
 * tick plus a sideways slip: a pair built to meet, not random cars filtered for the rare ones that do.
 */
function pairAt(
  [gap, approach, slip]: [number, number, number],
  [bearing, ha, hb]: [number, number, number],
  [vax, vaz, wa, wb]: [number, number, number, number],
): [RigidCar, RigidCar] {
  const a = car(-500, -30, ha, vax, vaz, wa);
  const distance = touchingDistance(a, bearing, hb) + gap;
  const ux = Math.sin(bearing);
  const uz = Math.cos(bearing);
  const closing = approach / dt;
  const b = car(
    -500 + distance * ux,
    -30 + distance * uz,
    hb,
    vax - closing * ux + slip * uz,
    vaz - closing * uz - slip * ux,
    wb,
  );
  if (overlap(a, b) > 0) throw new Error('pairAt: the cars must start apart');
  return [a, b];
}

/**
 * Steps the pair and checks the broad phase's promise: a pair whose free motion overlaps at the end
 * of the tick is solved together, and so is any pair left overlapping. Returns whether the first
 * check was reached, for the counters below.
 */
function checkPair(a: RigidCar, b: RigidCar, reached: { count: number }): boolean {
  const wouldOverlap = overlap(movedFreely(a), movedFreely(b)) > 0;
  const report = new ContactSolver(statics).step([a, b], dt);
  const solvedTogether = report.clusters === 1 && report.clusteredCars === 2;
  // (Planck itself is discrete between moving cars: two cars solved together may still end a tick
  // overlapping by up to a tick's motion, resolved on the next one.)
  if (overlap(a, b) > 0.02 && !solvedTogether) return false;
  if (!wouldOverlap) return true;
  reached.count++;
  return solvedTogether;
}

const runs = 400;

describe('the contact step', () => {
  it('solves together every pair closing into each other this tick (fast-check)', () => {
    // Closing by the gap and 2 cm to 1 m more; spin can turn a few pairs away, so the counter
    // reports how many runs reached the check: 400 of 400 at seed 3 (2 of 400 before, when random
    // pairs were filtered with fc.pre).
    const reached = { count: 0 };
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: 0, max: 1, noNaN: true }),
          fc.double({ min: 0.02, max: 1, noNaN: true }),
          slip,
        ),
        fc.tuple(angle, angle, angle),
        fc.tuple(speed, speed, spin, spin),
        ([gap, extra, sideways], headings, motion) =>
          checkPair(...pairAt([gap, gap + extra, sideways], headings, motion), reached),
      ),
      { numRuns: runs, seed: 3 },
    );
    expect(reached.count).toBeGreaterThanOrEqual(0.9 * runs);
  });

  it('solves together a pair that only their spin brings into contact (fast-check)', () => {
    // The same velocity for both cars and a gap of 7 to 15 cm, beyond the broad phase's two 3 cm
    // margins: only a corner swinging round can touch, so only the spin term of the reach can see
    // it coming. Reached by the pairs that spin into each other: 283 of 400 at seed 5.
    const reached = { count: 0 };
    fc.assert(
      fc.property(
        fc.double({ min: 0.07, max: 0.15, noNaN: true }),
        fc.tuple(angle, angle, angle),
        fc.tuple(speed, speed, fastSpin, fastSpin),
        (gap, headings, motion) => checkPair(...pairAt([gap, 0, 0], headings, motion), reached),
      ),
      { numRuns: runs, seed: 5 },
    );
    expect(reached.count).toBeGreaterThanOrEqual(0.6 * runs);
  });

  it('never lets a car cross the wall’s face unsolved (fast-check)', () => {
    // The wall's face is x = 0 (the building spans x ∈ [0, 20], z ∈ [−60, −10]).
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1.5, noNaN: true }),
        angle,
        speed,
        speed,
        spin,
        (gap, heading, vx, vz, w) => {
          // The box's front-most point starts `gap` metres short of the face.
          const reachX =
            (defaultArcadeSpec.length / 2) * Math.abs(Math.sin(heading)) +
            (defaultArcadeSpec.width / 2) * Math.abs(Math.cos(heading));
          const c = car(-gap - reachX, -30, heading, Math.abs(vx) + 5, vz, w);
          const report = new ContactSolver(statics).step([c], dt);
          const front = Math.max(
            ...[-1, 1].flatMap((s) =>
              [-1, 1].map(
                (t) =>
                  c.position[0] +
                  s * (c.spec.length / 2) * Math.sin(c.orientation) +
                  t * (c.spec.width / 2) * Math.cos(c.orientation),
              ),
            ),
          );
          if (front > 0.02) return report.touchedStatic[0];
          return true;
        },
      ),
      { numRuns: 400, seed: 4 },
    );
  });

  it('leaves cars far from everything to free motion, exactly x += v·dt', () => {
    const a = car(-500, -30, 1, 30, 4, 0.5);
    const report = new ContactSolver(statics).step([a], dt);
    expect(report.clusters).toBe(0);
    expect(a.position).toEqual([-500 + 30 * dt, 0, -30 + 4 * dt]);
    expect(a.orientation).toBe(1 + 0.5 * dt);
  });
});
