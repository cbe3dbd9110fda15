/**
 * Arctangents from +, −, ×, /, `Math.sqrt` alone, the same bits on every JavaScript engine (why: see
 * trig.ts). Algorithm: atan of t ≥ 0 reduced to [0, 1] by atan t = π/2 − atan(1/t), then to
 * [−tan π/8, tan π/8] by atan t = π/4 + atan((t − 1)/(t + 1)), then halved once with
 * atan u = 2·atan(u / (1 + √(1 + u²))) to |v| ≤ 0.1989, where the Taylor series v − v³/3 + v⁵/5 − …
 * to v²⁷ leaves out less than 10⁻¹⁹. π/2 and π/4 are added as a head and a tail. atan2 follows the
 * ECMAScript cases for zeros, infinities and NaN, and otherwise takes atan of the smaller of |y|, |x|
 * over the larger, placed in its quadrant. Accuracy against Math.atan/atan2: within 3 ulp
 * (test/math/trig.test.ts).
 */

const PI_HI = Math.PI;
const PI_LO = 1.2246467991473532e-16;
const HALF_PI_HI = 1.5707963267948966;
const HALF_PI_LO = 6.123233995736766e-17;
const QUARTER_PI_HI = 0.7853981633974483;
const QUARTER_PI_LO = 3.061616997868383e-17;
const TAN_PI_8 = 0.41421356237309503;

/** The series' coefficients (−1)ⁿ/(2n + 1) for n = 1 … 13, each a correctly rounded division. */
const ATAN_COEFFICIENTS = Array.from({ length: 13 }, (_, k) => (k % 2 === 0 ? -1 : 1) / (2 * k + 3));

/** atan v for |v| ≤ 0.2: the Taylor series to v²⁷. */
function atanSeries(v: number): number {
  const z = v * v;
  let p = ATAN_COEFFICIENTS[12];
  for (let k = 11; k >= 0; k--) p = ATAN_COEFFICIENTS[k] + z * p;
  // p = −1/3 + z(1/5 − z(1/7 − …)): atan v = v + v·z·p.
  return v + v * z * p;
}

/** atan t for 0 ≤ t ≤ 1, as a head and a tail (the tail is the part of π/4 the head leaves out). */
function atanUnit(t: number): { head: number; tail: number } {
  if (t <= TAN_PI_8) {
    const v = t / (1 + Math.sqrt(1 + t * t));
    return { head: 2 * atanSeries(v), tail: 0 };
  }
  const u = (t - 1) / (t + 1);
  const v = u / (1 + Math.sqrt(1 + u * u));
  return { head: QUARTER_PI_HI + 2 * atanSeries(v), tail: QUARTER_PI_LO };
}

/** atan(small / large) for 0 ≤ small ≤ large, or π/2 minus it when `flip` (the arguments swapped). */
function atanRatio(small: number, large: number, flip: boolean): number {
  const { head, tail } = atanUnit(small / large);
  if (!flip) return head + tail;
  return HALF_PI_HI - (head - (HALF_PI_LO - tail));
}

/** The arctangent of x, in [−π/2, π/2], the same bits on every engine. */
export function atan(x: number): number {
  if (Number.isNaN(x)) return Number.NaN;
  if (x === 0) return x;
  const a = Math.abs(x);
  const angle =
    a <= 1 ? atanRatio(a, 1, false) : a === Number.POSITIVE_INFINITY ? HALF_PI_HI : atanRatio(1, a, true);
  return x < 0 ? -angle : angle;
}

/** The angle of the point (x, y) from the +x axis, in [−π, π] (Math.atan2's cases), the same bits on every engine. */
export function atan2(y: number, x: number): number {
  if (Number.isNaN(x) || Number.isNaN(y)) return Number.NaN;
  const negativeY = y < 0 || Object.is(y, -0);
  const leftward = x < 0 || Object.is(x, -0);
  let angle: number;
  if (y === 0) {
    angle = leftward ? PI_HI : 0;
  } else if (x === 0) {
    angle = HALF_PI_HI;
  } else {
    const ay = Math.abs(y);
    const ax = Math.abs(x);
    const inf = Number.POSITIVE_INFINITY;
    if (ax === inf && ay === inf) angle = leftward ? 3 * QUARTER_PI_HI : QUARTER_PI_HI;
    else if (ax === inf) angle = leftward ? PI_HI : 0;
    else if (ay === inf) angle = HALF_PI_HI;
    else {
      angle = ay <= ax ? atanRatio(ay, ax, false) : atanRatio(ax, ay, true);
      // π − angle, with π's tail: the quadrants left of the y axis.
      if (leftward) angle = PI_HI - (angle - PI_LO);
    }
  }
  return negativeY ? -angle : angle;
}
