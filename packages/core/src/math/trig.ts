/**
 * Sine, cosine and tangent from +, −, ×, / alone, so that they give the same bits on every JavaScript
 * engine. `Math.sin` and its kin are not specified to the last bit (ECMAScript leaves them
 * "implementation-approximated"): Chromium's V8 now calls glibc-derived code where Node 20's calls fdlibm,
 * and the two differ in the last bit for ~3 % of arguments, which is enough for a race simulated in the
 * browser to drift from the same race verified in Node. The basic operations and `Math.sqrt` are
 * correctly rounded by IEEE 754, hence identical everywhere.
 *
 * Algorithm: Cody–Waite range reduction, x = k·π/2 + r with |r| ≤ π/4 and k = round(x·2/π), π/2 split in
 * three parts (33 + 33 + 53 bits) so that k·P1 and k·P2 are exact for |k| < 2²⁰ (|x| below ~1.6·10⁶;
 * beyond, the result is still the same on every engine, only less accurate); then the Taylor series of
 * sin r and cos r on |r| ≤ π/4, to r¹⁹ and r¹⁸ (the first omitted terms are below 10⁻¹⁹ there), in
 * Horner form; the quadrant k mod 4 picks ±sin r or ±cos r. Accuracy against Math.sin/cos over ±1000:
 * within 2 ulp (test/math/trig.test.ts).
 */

const TWO_OVER_PI = 0.6366197723675814;
/** π/2 = P1 + P2 + P3 (P1, P2: 33 significant bits each; P3: the rest, rounded to 53). */
const P1 = 1.5707963267341256;
const P2 = 6.077100506303966e-11;
const P3 = 2.0222662487959506e-21;

// Taylor coefficients (−1)ⁿ/(2n+1)! and (−1)ⁿ/(2n)!, each a correctly rounded division.
const S3 = -1 / 6;
const S5 = 1 / 120;
const S7 = -1 / 5040;
const S9 = 1 / 362880;
const S11 = -1 / 39916800;
const S13 = 1 / 6227020800;
const S15 = -1 / 1307674368000;
const S17 = 1 / 355687428096000;
const S19 = -1 / 121645100408832000;
const C4 = 1 / 24;
const C6 = -1 / 720;
const C8 = 1 / 40320;
const C10 = -1 / 3628800;
const C12 = 1 / 479001600;
const C14 = -1 / 87178291200;
const C16 = 1 / 20922789888000;
const C18 = -1 / 6402373705728000;

/** sin r for |r| ≤ π/4. */
function sinKernel(r: number): number {
  const z = r * r;
  const p = S3 + z * (S5 + z * (S7 + z * (S9 + z * (S11 + z * (S13 + z * (S15 + z * (S17 + z * S19)))))));
  return r + r * z * p;
}

/** cos r for |r| ≤ π/4. */
function cosKernel(r: number): number {
  const z = r * r;
  const q = C4 + z * (C6 + z * (C8 + z * (C10 + z * (C12 + z * (C14 + z * (C16 + z * C18))))));
  return 1 - (0.5 * z - z * z * q);
}

/** The reduced argument and quadrant of x: x = k·π/2 + r, |r| ≤ π/4 (about), quadrant = k mod 4. */
interface Reduced {
  r: number;
  quadrant: number;
}
const reduced: Reduced = { r: 0, quadrant: 0 };

function reduce(x: number): Reduced {
  // (|x| ≤ π/4 is its own reduction; ±0 stays signed through the kernels only this way.)
  if (Math.abs(x) <= 0.7853981633974483) {
    reduced.r = x;
    reduced.quadrant = 0;
    return reduced;
  }
  const k = Math.round(x * TWO_OVER_PI);
  reduced.r = x - k * P1 - k * P2 - k * P3;
  reduced.quadrant = ((k % 4) + 4) % 4;
  return reduced;
}

/** The sine of x (radians), the same bits on every engine. */
export function sin(x: number): number {
  if (!Number.isFinite(x)) return Number.NaN;
  if (x === 0) return x;
  const { r, quadrant } = reduce(x);
  switch (quadrant) {
    case 0:
      return sinKernel(r);
    case 1:
      return cosKernel(r);
    case 2:
      return -sinKernel(r);
    default:
      return -cosKernel(r);
  }
}

/** The cosine of x (radians), the same bits on every engine. */
export function cos(x: number): number {
  if (!Number.isFinite(x)) return Number.NaN;
  const { r, quadrant } = reduce(x);
  switch (quadrant) {
    case 0:
      return cosKernel(r);
    case 1:
      return -sinKernel(r);
    case 2:
      return -cosKernel(r);
    default:
      return sinKernel(r);
  }
}

/** The tangent of x (radians), the same bits on every engine: the kernels' quotient. */
export function tan(x: number): number {
  if (!Number.isFinite(x)) return Number.NaN;
  if (x === 0) return x;
  const { r, quadrant } = reduce(x);
  const s = sinKernel(r);
  const c = cosKernel(r);
  return quadrant % 2 === 0 ? s / c : -c / s;
}
