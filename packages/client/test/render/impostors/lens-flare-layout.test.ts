import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  bookFlares,
  placeFlares,
  sunNdc,
  sunNearScreen,
} from '../../../src/render/impostors/lens-flare-layout';

const projection = mat4.perspective(mat4.create(), Math.PI / 3, 16 / 9, 0.5, 500);

describe('the lens flares of client 9.1', () => {
  it('projects the sun as a point at infinity, and not at all behind the eye', () => {
    expect(sunNdc([0, 0, -1], projection)).toEqual([0, 0]);
    const up = sunNdc([0, Math.sin(0.2), -Math.cos(0.2)], projection)!;
    expect(up[0]).toBeCloseTo(0, 12);
    expect(up[1]).toBeCloseTo(Math.tan(0.2) / Math.tan(Math.PI / 6), 6);
    expect(sunNdc([0, 0, 1], projection)).toBeNull();
    expect(sunNdc([1, 0, 0], projection)).toBeNull();
  });

  it('puts every flare on the line from the sun through the centre, all at the centre when the sun is', () => {
    const [w, h] = [320, 180];
    for (const { centre } of placeFlares([0, 0], w, h)) expect(centre).toEqual([w / 2, h / 2]);
    const sun: [number, number] = [0.6, 0.4];
    const placed = placeFlares(sun, w, h);
    expect(placed).toHaveLength(bookFlares.length);
    for (const { flare, centre, halfSize } of placed) {
      const ndc = [(centre[0] / w) * 2 - 1, (centre[1] / h) * 2 - 1];
      // On the line: the cross product of (ndc) and (sun) is zero, and the position is `along` · sun.
      expect(ndc[0] * sun[1] - ndc[1] * sun[0]).toBeCloseTo(0, 12);
      expect(ndc[0]).toBeCloseTo(flare.along * sun[0], 12);
      expect(halfSize).toBeCloseTo((flare.size * w) / 2, 12);
    }
    // The first flare sits on the sun itself.
    expect(placed[0].centre).toEqual([((sun[0] + 1) / 2) * w, ((sun[1] + 1) / 2) * h]);
  });

  it('skips the flares when the sun is well off the screen', () => {
    expect(sunNearScreen([0.99, -0.99])).toBe(true);
    expect(sunNearScreen([1.05, 0])).toBe(true);
    expect(sunNearScreen([1.3, 0])).toBe(false);
    expect(sunNearScreen([0, -2])).toBe(false);
  });
});
