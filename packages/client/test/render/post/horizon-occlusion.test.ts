import { describe, expect, it } from 'vitest';
import {
  ambientFactor,
  bilateralWeight,
  directionOcclusion,
  horizonOcclusion,
  type PositionAt,
} from '../../../src/render/post/horizon-occlusion';

// A height field seen straight from above: pixel (x, y) shows the point (x·s, y·s, h(x, y)), the eye
// looking down −z (heights towards the eye are +z), the ground's normal (0, 0, 1).
const pixelSize = 0.1;
function heightField(height: (x: number, y: number) => number): PositionAt {
  return (x, y) => [x * pixelSize, y * pixelSize, height(x, y)];
}
const up = [0, 0, 1] as const;

describe('horizon-based ambient occlusion (book chapter 10, screen-space AO)', () => {
  it('open ground occludes nothing: A = 0 and the ambient factor is 1, level or tilted', () => {
    const sampling = { directions: 8, steps: 6, radius: 2, radiusPixels: 15, rotation: 0.3 };
    expect(
      horizonOcclusion(
        heightField(() => 0),
        [0, 0],
        up,
        sampling,
      ),
    ).toBe(0);
    // A tilted plane z = 0.3 x, with its own normal: its samples lie in its tangent plane.
    const n = [-0.3, 0, 1].map((c) => c / Math.hypot(0.3, 1)) as [number, number, number];
    const tilted = horizonOcclusion(
      heightField((x) => 0.3 * x * pixelSize),
      [0, 0],
      n,
      sampling,
    );
    expect(tilted).toBeCloseTo(0, 12);
    expect(ambientFactor(tilted, 1)).toBeCloseTo(1, 12);
  });

  it('the horizon towards a step rises to the step’s top edge: sin h = H / √(d² + H²)', () => {
    // A 0.5 m step 1 m away (10 pixels); the samples at 1.25, 3.75, … pixels first land on it at 11.
    const step = heightField((x) => (x >= 10 ? 0.5 : 0));
    const sampling = { directions: 1, steps: 8, radius: 100, radiusPixels: 20, falloff: false };
    const rise = directionOcclusion(step, [0, 0], [0, 0, 0], up, [1, 0], sampling);
    expect(rise).toBeCloseTo(0.5 / Math.hypot(1.1, 0.5), 12);
    // Away from the step the horizon stays on the ground.
    expect(directionOcclusion(step, [0, 0], [0, 0, 0], up, [-1, 0], sampling)).toBe(0);
  });

  it('at the foot of a tall wall half of the directions are closed: A = 0.5 with W = 1', () => {
    const wall = heightField((x) => (x >= 1 ? 50 : 0));
    const sampling = {
      directions: 16,
      steps: 8,
      radius: 1000,
      radiusPixels: 20,
      rotation: 0.5,
      falloff: false,
    };
    const a = horizonOcclusion(wall, [0, 0], up, sampling);
    expect(a).toBeGreaterThan(0.49);
    expect(a).toBeLessThanOrEqual(0.5);
    expect(ambientFactor(a, 1)).toBeCloseTo(1 - a, 12);
    // HBAO's fall-off: the same wall occludes less once it is near the radius, nothing beyond it.
    const near = horizonOcclusion(wall, [0, 0], up, { ...sampling, radius: 100, falloff: true });
    expect(near).toBeLessThan(a);
    // The horizon jumps to the wall's top 50 m away: W = 1 − 50²/100² = 0.75 of the half.
    expect(near).toBeCloseTo(0.75 * a, 2);
    const far = heightField((x) => (x >= 30 ? 50 : 0));
    expect(horizonOcclusion(far, [0, 0], up, { ...sampling, radius: 2, radiusPixels: 40 })).toBe(0);
  });

  it('the bilateral weight is a Gaussian on one surface and vanishes across a depth edge', () => {
    expect(bilateralWeight(0, 2, 10, 10, 20)).toBe(1);
    expect(bilateralWeight(2, 2, 10, 10, 20)).toBeCloseTo(Math.exp(-0.5), 12);
    expect(bilateralWeight(1, 2, 10, 12, 20)).toBeLessThan(1e-6);
  });

  it('rejects sampling it cannot do, naming it', () => {
    const flat = heightField(() => 0);
    expect(() =>
      horizonOcclusion(flat, [0, 0], up, { directions: 0, steps: 4, radius: 1, radiusPixels: 4 }),
    ).toThrow(/0 directions/);
    expect(() =>
      horizonOcclusion(flat, [0, 0], up, { directions: 4, steps: 4, radius: 0, radiusPixels: 4 }),
    ).toThrow(/radius 0 m/);
    expect(() =>
      horizonOcclusion(() => null, [3, 4], up, { directions: 4, steps: 4, radius: 1, radiusPixels: 4 }),
    ).toThrow(/pixel 3, 4 has no surface/);
  });
});
