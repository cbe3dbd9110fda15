import type { Mesh } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { computeRadiosity } from '../src/radiosity/radiosity';
import type { Rgb } from '../src/scene/materials';
import { buildTraceScene } from '../src/scene/trace-scene';

// Book §11.2.2 Radiosity: light reflected by one diffuse surface lights its neighbours in the colour it
// reflects — colour bleeding, the effect radiosity is known for. Two walls meet at a right angle along
// the y axis (the corner x = z = 0): a red one in the plane x = 0, facing +x, and a white one in z = 0,
// facing +z, both 4 m long and 2 m high, and a sun that lights both alike. Directly lit, the white wall
// is white (red = blue); what the red wall sends it is red, and it gets more of that the nearer the
// corner it is (the form factor to the red wall falls from about ½ at the corner towards 0).

/** A quad from 4 corners, counter-clockwise seen from its front. */
function quad(corners: number[][], name: string): Mesh {
  return {
    positions: Float32Array.from(corners.flat()),
    indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
    name,
  };
}

const redWall = quad(
  [
    [0, 0, 0],
    [0, 2, 0],
    [0, 2, 4],
    [0, 0, 4],
  ],
  'red wall x = 0, facing +x',
);
const whiteWall = quad(
  [
    [0, 0, 0],
    [4, 0, 0],
    [4, 2, 0],
    [0, 2, 0],
  ],
  'white wall z = 0, facing +z',
);

/** The white wall's radiosity red/blue ratio in bands of distance from the corner (its patches' x). */
function whiteWallRatios(otherAlbedo: Rgb, bands: number[]): number[] {
  const s = Math.SQRT1_2;
  const scene = buildTraceScene({
    objects: [
      { mesh: redWall, material: 0 },
      { mesh: whiteWall, material: 1 },
    ],
    materials: [
      { kind: 'diffuse', albedo: otherAlbedo },
      { kind: 'diffuse', albedo: [0.8, 0.8, 0.8] },
    ],
    // From (1, 1, 1)/√3's side the sun falls on both walls at the same angle: 1/√3 of its irradiance.
    sun: {
      direction: [s * Math.sqrt(2 / 3), Math.sqrt(1 / 3), s * Math.sqrt(2 / 3)],
      irradiance: [3, 3, 3],
      angularRadius: 0.005,
    },
  });
  const { patches, solution } = computeRadiosity(scene, {
    maxPatchArea: 0.04,
    samples: 512,
    directSamples: 4,
    tolerance: 1e-6,
  });
  const B = solution.radiosity;
  const sums = bands.slice(1).map(() => [0, 0]);
  for (let p = 0; p < patches.count; p++) {
    if (patches.normal[p * 3 + 2] < 0.5) continue; // the red wall's patches face +x
    const x = patches.centroid[p * 3];
    const band = bands.findIndex((edge, k) => k + 1 < bands.length && x >= edge && x < bands[k + 1]);
    if (band < 0) continue;
    sums[band][0] += B[p * 3] * patches.area[p];
    sums[band][1] += B[p * 3 + 2] * patches.area[p];
  }
  return sums.map(([red, blue]) => red / blue);
}

describe('colour bleeding (radiosity, book §11.2.2)', () => {
  const bands = [0, 0.25, 0.5, 1, 2, 4];

  it('the white wall picks up red near the red wall, less and less away from the corner', () => {
    const ratios = whiteWallRatios([0.8, 0.1, 0.1], bands);
    const shown = ratios.map((r) => r.toFixed(3)).join(', ');
    // Measured: 1.41, 1.35, 1.22, 1.12, 1.05 for 0–¼, ¼–½, ½–1, 1–2 and 2–4 m from the corner. Nearest
    // it the red wall fills nearly half of what the white wall sees (F → ½ at the corner: red/blue
    // = (1 + 0.8F)/(1 + 0.1F) → 1.38, more with the bounces back and forth).
    expect(ratios[0], `red/blue by distance from the corner: ${shown}`).toBeGreaterThan(1.3);
    for (let k = 1; k < ratios.length; k++)
      expect(ratios[k], `red/blue by distance from the corner: ${shown}`).toBeLessThan(ratios[k - 1]);
    // 2–4 m away, the red wall is a thin sliver of the sky the white wall sees: almost white.
    expect(ratios.at(-1), shown).toBeLessThan(1.08);
    expect(ratios.at(-1), shown).toBeGreaterThan(1);
  });

  it('with the other wall white too, the white wall stays white everywhere (no tint from nowhere)', () => {
    for (const ratio of whiteWallRatios([0.8, 0.8, 0.8], bands)) expect(ratio).toBeCloseTo(1, 10);
  });
});
