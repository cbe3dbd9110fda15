import { describe, expect, it } from 'vitest';
import { circleOfConfusion, sampleContributes } from '../../../src/render/post/circle-of-confusion';

describe('circle of confusion (book §10.1.2, client 10.0)', () => {
  it('is 0 at the focus distance and grows on both sides, capped', () => {
    const c = (z: number) => circleOfConfusion(z, 20, 12, 8);
    expect(c(20)).toBe(0);
    let previous = 0;
    for (const z of [21, 25, 40, 50]) {
      expect(c(z)).toBeGreaterThan(previous);
      previous = c(z);
    }
    previous = 0;
    for (const z of [19, 17, 15, 14]) {
      expect(c(z)).toBeGreaterThan(previous);
      previous = c(z);
    }
    // Thin lens: in front it grows faster than behind.
    expect(c(15)).toBeGreaterThan(c(25));
    expect(c(1)).toBe(8);
    expect(c(1e6)).toBeLessThanOrEqual(8);
    expect(circleOfConfusion(40, 20, 12, 100)).toBeCloseTo(6, 12);
    expect(() => circleOfConfusion(0, 20, 12, 8)).toThrow(/distance 0/);
  });

  it('a sharp object in front does not bleed, a blurred one in front does; the background stops at a sharp pixel', () => {
    // A sharp car at 20 m (circle 0) next to a blurred background at 200 m (circle 6).
    expect(sampleContributes(3, 0, 20, 6, 200)).toBe(false); // the car does not spread onto the background
    expect(sampleContributes(3, 6, 200, 0, 20)).toBe(false); // the background does not wash over the car
    expect(sampleContributes(3, 6, 200, 6, 200)).toBe(true); // the background blurs itself
    expect(sampleContributes(3, 6, 5, 0, 20)).toBe(true); // a blurred foreground spreads over what is behind
    expect(sampleContributes(0, 0, 20, 0, 20)).toBe(true);
  });
});
