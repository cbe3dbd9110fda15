import { describe, expect, it } from 'vitest';
import { atan, atan2 } from '../../src/math/arctangent';
import { cos, sin, tan } from '../../src/math/trig';
import { physicsEngine } from '../../src/sim/physics/engine/physics-engine';
import '../../src/sim/world';

/** Distance in units in the last place between two doubles of the same sign (0 when identical). */
function ulps(a: number, b: number): number {
  if (Object.is(a, b)) return 0;
  const view = new DataView(new ArrayBuffer(16));
  view.setFloat64(0, a);
  view.setFloat64(8, b);
  const d = view.getBigInt64(0) - view.getBigInt64(8);
  return Number(d < 0n ? -d : d);
}

/** A fixed sweep of arguments (a linear congruential stream: the same on every run). */
function sweep(count: number, scale: (u: number, v: number) => number): number[] {
  let state = 12345;
  const next = () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
  return Array.from({ length: count }, () => scale(next(), next()));
}

const worst = (f: (x: number) => number, g: (x: number) => number, xs: number[]) =>
  Math.max(...xs.map((x) => ulps(f(x), g(x))));

// The engine's Math functions are within 1 ulp of the true value (fdlibm in Node 20), so the bounds
// below say ours are within 1–3 ulp of it too.
describe('the core’s engine-exact trigonometry (math/)', () => {
  const angles = sweep(50_000, (u) => (u - 0.5) * 2000);
  const near = sweep(20_000, (u) => (u - 0.5) * 3.1);
  const ratios = sweep(50_000, (u, v) => (u - 0.5) * 10 ** ((v - 0.5) * 16));

  it('sin and cos are within 1 ulp of Math.sin and Math.cos over ±1000 rad', () => {
    expect(worst(sin, Math.sin, angles)).toBeLessThanOrEqual(1);
    expect(worst(cos, Math.cos, angles)).toBeLessThanOrEqual(1);
    expect(worst(sin, Math.sin, near)).toBeLessThanOrEqual(1);
    expect(worst(tan, Math.tan, near)).toBeLessThanOrEqual(3);
  });

  it('atan and atan2 are within 3 ulp of Math.atan and Math.atan2, over sixteen decades', () => {
    expect(worst(atan, Math.atan, ratios)).toBeLessThanOrEqual(3);
    const points = ratios.map((y, k) => [y, angles[k]] as const);
    expect(Math.max(...points.map(([y, x]) => ulps(atan2(y, x), Math.atan2(y, x))))).toBeLessThanOrEqual(3);
  });

  it('keeps the identities: odd sine, even cosine, sin² + cos² = 1, atan2 of (sin, cos) is the angle', () => {
    for (const x of angles.slice(0, 5000)) {
      expect(sin(-x)).toBe(-sin(x));
      expect(cos(-x)).toBe(cos(x));
      expect(Math.abs(sin(x) ** 2 + cos(x) ** 2 - 1)).toBeLessThanOrEqual(4 * Number.EPSILON);
    }
    for (const x of near) expect(Math.abs(atan2(sin(x), cos(x)) - x)).toBeLessThanOrEqual(4 * Number.EPSILON);
  });

  it("follows Math's special cases: zeros, infinities, NaN", () => {
    const specials = [0, -0, 1, -1, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, Number.NaN];
    for (const y of specials) {
      for (const x of specials)
        expect(Object.is(atan2(y, x), Math.atan2(y, x)), `atan2(${y}, ${x})`).toBe(true);
      expect(Object.is(atan(y), Math.atan(y)), `atan(${y})`).toBe(true);
      if (Number.isFinite(y)) expect(Object.is(sin(y), Math.sin(y)), `sin(${y})`).toBe(true);
      else expect(sin(y)).toBeNaN();
    }
  });

  it("is what planck.js's rotations use, while Math keeps its own functions", () => {
    // Angles where Node's Math.sin and ours differ in the last bit: some must exist for this to tell.
    const differ = angles.filter((a) => Math.sin(a) !== sin(a) || Math.cos(a) !== cos(a));
    expect(differ.length).toBeGreaterThan(100);
    const planck = physicsEngine();
    for (const a of differ) {
      const rotation = new planck.Rot(a);
      expect([rotation.s, rotation.c]).toEqual([sin(a), cos(a)]);
    }
    const body = new planck.World().createBody({ type: 'dynamic', angle: differ[0] });
    expect(body.getTransform().q.s).toBe(sin(differ[0]));
  });
});
