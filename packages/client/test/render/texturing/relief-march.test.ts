import { describe, expect, it } from 'vitest';
import { reliefMarch, reliefUv } from '../../../src/render/texturing/relief-march';

// A step height field: the surface (h = 1) for u < 0.5, a pit `depth` deep (h = 0) from u = 0.5 on.
const stepInU = (u: number) => (u < 0.5 ? 1 : 0);
const depth = 0.1;

/** The unit direction to the eye at `degrees` from the normal, leaning towards +u (or +v). */
function toEye(degrees: number, axis: 'u' | 'v' = 'u'): [number, number, number] {
  const a = (degrees * Math.PI) / 180;
  return axis === 'u' ? [Math.sin(a), 0, Math.cos(a)] : [0, Math.sin(a), Math.cos(a)];
}

describe('relief mapping: the parallax occlusion ray march (chapter 9, Figure 9.12)', () => {
  it("hits the step's wall where the ray meets it: from the pit, looking back towards the step", () => {
    // The eye leans towards +u, so the ray goes down towards −u: from u = 0.6 it drops
    // tan(60°)·0.1 = 0.173 per unit of depth fraction and reaches the wall (u = 0.5) at 0.577 of the way
    // down, above the pit's floor: the relief shows the wall at u = 0.5.
    const [u, v] = reliefUv((x) => stepInU(x), [0.6, 0.3], toEye(60), depth, [1, 1], 'pom');
    expect(u).toBeCloseTo(0.5, 3);
    expect(v).toBe(0.3);
  });

  it("hits the pit's floor at the analytic offset when the ray goes away from the step", () => {
    // Leaning towards −u, the ray goes towards +u: it meets the floor, depth·tan(60°) further on.
    const eye = toEye(-60);
    const [u] = reliefUv((x) => stepInU(x), [0.6, 0.3], eye, depth, [1, 1], 'pom');
    expect(u).toBeCloseTo(0.6 + depth * Math.tan(Math.PI / 3), 3);
  });

  it('moves in texture units: a tile of 4 m along v moves a quarter as far', () => {
    const stepInV = (_u: number, v: number) => (v < 0.5 ? 1 : 0);
    // Towards −v from v = 0.6; in metres the wall is 0.1 × 4 = 0.4 m away, out of reach of a ray that
    // drops 0.1 m, so it lands on the floor 0.1·tan(45°) = 0.1 m (0.025 of the tile) further.
    const [u, v] = reliefUv(stepInV, [0.2, 0.6], toEye(45, 'v'), depth, [2, 4], 'pom');
    expect(u).toBe(0.2);
    expect(v).toBeCloseTo(0.6 - 0.1 / 4, 3);
  });

  it('binary refinement: the crossing is found far more precisely than one linear step', () => {
    const noRefinement = { ...reliefMarch, refinements: 0 };
    const coarse = reliefUv((x) => stepInU(x), [0.6, 0], toEye(60), depth, [1, 1], 'pom', noRefinement);
    const fine = reliefUv((x) => stepInU(x), [0.6, 0], toEye(60), depth, [1, 1], 'pom');
    expect(Math.abs(fine[0] - 0.5)).toBeLessThan(Math.abs(coarse[0] - 0.5) / 10);
  });

  it('changes nothing along the normal, and on the surface itself', () => {
    for (const mode of ['parallax', 'pom'] as const) {
      expect(reliefUv((x) => stepInU(x), [0.6, 0.3], [0, 0, 1], depth, [1, 1], mode)).toEqual([0.6, 0.3]);
      const [u] = reliefUv((x) => stepInU(x), [0.2, 0.3], toEye(70), depth, [1, 1], mode);
      expect(u).toBeCloseTo(0.2, 9);
    }
  });

  it('parallax mapping shifts by the depth read where the ray enters, bounded at grazing angles', () => {
    // Offset limiting: in the pit the shift is toEye.x·depth, whatever the angle (no division by cos θ).
    const [u] = reliefUv((x) => stepInU(x), [0.6, 0.3], toEye(85), depth, [1, 1], 'parallax');
    expect(u).toBeCloseTo(0.6 - Math.sin((85 * Math.PI) / 180) * depth, 9);
  });
});
