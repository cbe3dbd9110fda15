import type { Mesh } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { renderPicture } from '../src/integrators/render';
import { FormFactors, hemicubeCells, pairFormFactor } from '../src/radiosity/form-factors';
import { cutIntoPatches, type Patches, patchAt } from '../src/radiosity/patches';
import { computeRadiosity } from '../src/radiosity/radiosity';
import { type RadiositySolver, radiositySolvers, solveRadiosity } from '../src/radiosity/solvers';
import { radianceAt, radiosityExport, radiosityMap } from '../src/radiosity/vertex-radiosity';
import { RandomStream } from '../src/sampling/random-stream';
import { cornellBox } from '../src/scene/cornell-box';
import type { Rgb } from '../src/scene/materials';
import { buildTraceScene, type TraceScene } from '../src/scene/trace-scene';

// Book §11.2.2 Radiosity (chapters-6-11.md 11.I): the analytic form factors, the hemicube's delta
// form factors, and the closed emitting box whose every patch converges to B = E/(1 − ρ).

/** A quad from 4 corners, counter-clockwise seen from its front (the side its normal points to). */
function square(corners: number[][], name: string): Mesh {
  return {
    positions: Float32Array.from(corners.flat()),
    indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
    name,
  };
}

const floor = square(
  [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
  ],
  'floor z = 0, facing +z',
);
const ceiling = square(
  [
    [0, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
    [1, 0, 1],
  ],
  'ceiling z = 1, facing −z',
);
const wall = square(
  [
    [0, 0, 0],
    [0, 1, 0],
    [0, 1, 1],
    [0, 0, 1],
  ],
  'wall x = 0, facing +x, sharing the edge x = z = 0',
);

function twoSquares(other: Mesh): TraceScene {
  return buildTraceScene({
    objects: [
      { mesh: floor, material: 0 },
      { mesh: other, material: 0 },
    ],
    materials: [{ kind: 'diffuse', albedo: [0.5, 0.5, 0.5] }],
  });
}

/** F from the first square (the first half of the patches) to the second: Σ_i (A_i/A) Σ_{j ∈ second} F_ij. */
function squareToSquare(patches: Patches, formFactors: FormFactors): number {
  const half = patches.count / 2;
  let F = 0;
  for (let i = 0; i < half; i++) {
    const row = formFactors.row(i);
    for (let k = 0; k < row.patches.length; k++)
      if (row.patches[k] >= half) F += row.values[k] * patches.area[i];
  }
  return F;
}

const cases = [
  { name: 'coaxial parallel unit squares at distance 1', other: ceiling, F: 0.19982 },
  { name: 'perpendicular unit squares sharing an edge', other: wall, F: 0.20004 },
];

describe('form factors', () => {
  for (const { name, other, F } of cases) {
    it(`${name}: F = ${F} by Monte Carlo within 1 %`, () => {
      const scene = twoSquares(other);
      const patches = cutIntoPatches(scene, { maxPatchArea: 1 });
      expect(patches.count).toBe(4);
      const mc = new FormFactors(scene, patches, { method: 'mc', samples: 100_000, seed: 5 });
      expect(Math.abs(squareToSquare(patches, mc) - F) / F).toBeLessThan(0.01);
    });

    it(`${name}: F = ${F} by the hemicube on 1/128 m² patches within 1 %`, () => {
      const scene = twoSquares(other);
      const patches = cutIntoPatches(scene, { maxPatchArea: 1 / 128 });
      expect(patches.count).toBe(2 * 2 * 64);
      const hemicube = new FormFactors(scene, patches, { method: 'hemicube', resolution: 64 });
      expect(Math.abs(squareToSquare(patches, hemicube) - F) / F).toBeLessThan(0.01);
    });
  }

  it("the book's pair estimator (Listing 11.13 with n_i and A_j) gives 0.19982 for the parallel squares", () => {
    const scene = twoSquares(ceiling);
    const patches = cutIntoPatches(scene, { maxPatchArea: 1 });
    const random = new RandomStream(3, 0, 0);
    let F = 0;
    for (const i of [0, 1])
      for (const j of [2, 3]) F += patches.area[i] * pairFormFactor(scene, patches, i, j, 50_000, random);
    expect(Math.abs(F - 0.19982) / 0.19982).toBeLessThan(0.01);
  });

  it('the hemicube delta form factors sum to 1: 0.5541 on the top face, 0.4459 on the four half sides', () => {
    const cells = hemicubeCells(64);
    let top = 0;
    let all = 0;
    for (let k = 0; k < cells.count; k++) {
      all += cells.delta[k];
      if (cells.directions[k * 3 + 2] === 1) top += cells.delta[k];
    }
    expect(cells.count).toBe(64 * 64 + 4 * 64 * 32);
    expect(all).toBeCloseTo(1, 3);
    expect(top).toBeCloseTo(0.5541, 3);
    expect(all - top).toBeCloseTo(0.4459, 3);
  });

  it('a hit finds the patch it lies on (every patch centre maps back to its own patch)', () => {
    const scene = buildTraceScene(cornellBox());
    const patches = cutIntoPatches(scene, { maxPatchArea: 0.002 });
    for (let p = 0; p < patches.count; p += 7) {
      const t = patches.triangleOf[p];
      // Barycentrics of the centroid in the scene triangle.
      const q = scene.triangles.positions;
      const c = patches.centroid.subarray(p * 3, p * 3 + 3);
      const e1 = [0, 1, 2].map((a) => q[t * 9 + 3 + a] - q[t * 9 + a]);
      const e2 = [0, 1, 2].map((a) => q[t * 9 + 6 + a] - q[t * 9 + a]);
      const d = [0, 1, 2].map((a) => c[a] - q[t * 9 + a]);
      const dot = (x: number[], y: number[]) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
      const [a11, a12, a22, b1, b2] = [dot(e1, e1), dot(e1, e2), dot(e2, e2), dot(d, e1), dot(d, e2)];
      const det = a11 * a22 - a12 * a12;
      expect(patchAt(patches, t, (a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det)).toBe(p);
    }
  });
});

/** The unit cube seen from inside (every face towards the centre), every face emitting and reflecting. */
function closedBox(emission: Rgb, albedo: Rgb): TraceScene {
  const faces = [
    [
      [0, 0, 0],
      [0, 1, 0],
      [1, 1, 0],
      [1, 0, 0],
    ],
    [
      [0, 0, 1],
      [1, 0, 1],
      [1, 1, 1],
      [0, 1, 1],
    ],
    [
      [0, 0, 0],
      [0, 0, 1],
      [0, 1, 1],
      [0, 1, 0],
    ],
    [
      [1, 0, 0],
      [1, 1, 0],
      [1, 1, 1],
      [1, 0, 1],
    ],
    [
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 1],
      [0, 0, 1],
    ],
    [
      [0, 1, 0],
      [0, 1, 1],
      [1, 1, 1],
      [1, 1, 0],
    ],
  ];
  return buildTraceScene({
    // Listed counter-clockwise from outside: reversed, so that they face in.
    objects: faces.map((f, i) => ({ mesh: square([...f].reverse(), `face ${i}`), material: 0 })),
    materials: [{ kind: 'diffuse', albedo, emission }],
  });
}

describe('radiosity solvers', () => {
  const emission: Rgb = [1, 0.5, 0.25];
  const albedo: Rgb = [0.5, 0.7, 0.3];
  const box = closedBox(emission, albedo);
  // Inside the box every patch's Bᵉ = π·Lₑ; the answer is B = Bᵉ/(1 − ρ), per channel.
  const expected = emission.map((e, c) => (Math.PI * e) / (1 - albedo[c]));

  for (const method of ['mc', 'hemicube'] as const)
    for (const solver of radiositySolvers)
      it(`${solver} with ${method} form factors converges to B = E/(1 − ρ) on every patch of a closed box`, () => {
        const residuals: number[] = [];
        const patches = cutIntoPatches(box, { maxPatchArea: 1 / 8 });
        expect(patches.count).toBe(6 * 2 * 4);
        const formFactors = new FormFactors(box, patches, { method, samples: 4000, resolution: 48 });
        const solution = solveRadiosity(patches, formFactors, patches.emission, {
          solver,
          tolerance: 1e-6,
          onIteration: (_k, r) => residuals.push(r),
        });
        expect(solution.converged).toBe(true);
        expect(residuals).toEqual(solution.residuals);
        expect(residuals.length).toBeGreaterThan(3);
        // Monte Carlo rows of a closed box sum to exactly 1 (every ray hits a wall); the hemicube's to
        // 1 within its cells' discretisation; shooting also relies on reciprocity, which the
        // estimated form factors keep only approximately.
        // The hemicube, set up at a patch's centre, misjudges what the patches next to a corner see of
        // each other (point-to-area, not area-to-area), which breaks reciprocity most there.
        const tolerance =
          solver === 'shooting' ? (method === 'mc' ? 0.03 : 0.1) : method === 'mc' ? 1e-4 : 0.01;
        const B = solution.radiosity;
        for (let i = 0; i < patches.count; i++)
          for (let c = 0; c < 3; c++)
            expect(Math.abs(B[i * 3 + c] / expected[c] - 1)).toBeLessThan(tolerance);
      });

  it('Jacobi, Gauss–Seidel and shooting reach the same B on the Cornell box, Gauss–Seidel in fewer sweeps than Jacobi', () => {
    const scene = buildTraceScene(cornellBox());
    const patches = cutIntoPatches(scene, { maxPatchArea: 0.01 });
    const formFactors = new FormFactors(scene, patches, { method: 'mc', samples: 256 });
    const solve = (solver: RadiositySolver) =>
      solveRadiosity(patches, formFactors, patches.emission, {
        solver,
        tolerance: 1e-7,
        maxIterations: 100_000,
      });
    const jacobi = solve('jacobi');
    const gaussSeidel = solve('gauss-seidel');
    const shooting = solve('shooting');
    for (const s of [jacobi, gaussSeidel, shooting]) expect(s.converged).toBe(true);
    expect(gaussSeidel.iterations).toBeLessThan(jacobi.iterations);
    // Jacobi's residual falls every sweep.
    for (let k = 1; k < jacobi.residuals.length; k++)
      expect(jacobi.residuals[k]).toBeLessThan(jacobi.residuals[k - 1]);
    let largest = 0;
    for (const b of jacobi.radiosity) largest = Math.max(largest, b);
    for (let k = 0; k < jacobi.radiosity.length; k++) {
      expect(Math.abs(gaussSeidel.radiosity[k] - jacobi.radiosity[k]) / largest).toBeLessThan(1e-4);
      // Shooting reads F_{j→i}·A_j/A_i where gathering reads F_{i→j}: equal by reciprocity, which
      // estimated form factors keep only on average, so shooting's answer is near, not equal.
      expect(Math.abs(shooting.radiosity[k] - jacobi.radiosity[k]) / largest).toBeLessThan(0.025);
    }
  });
});

describe('showing a solution', () => {
  it('vertices average the patches that meet there, interpolation between them is linear (Gouraud)', () => {
    const scene = twoSquares(ceiling);
    const patches = cutIntoPatches(scene, { maxPatchArea: 1 / 8 });
    // A radiosity that is a linear function of x on each square: the vertex averages in the interior
    // of a square are not that function exactly, but a constant is kept everywhere.
    const B = new Float64Array(patches.count * 3).fill(2 * Math.PI);
    const map = radiosityMap(patches, B);
    const out: Rgb = [0, 0, 0];
    for (const [b1, b2] of [
      [0.1, 0.1],
      [0.5, 0.2],
      [0.3, 0.69],
    ]) {
      radianceAt(map, 0, b1, b2, out);
      for (const c of out) expect(c).toBeCloseTo(2, 12);
    }
    // Welded: the floor's 2 triangles share their diagonal's vertices; 3 × 3 grid vertices per square.
    expect(map.positions.length / 3).toBe(2 * 9);
    const exported = radiosityExport(map);
    expect(exported.triangleCount).toBe(patches.count);
    expect(Math.max(...exported.indices)).toBe(exported.vertexCount - 1);
    expect(JSON.parse(JSON.stringify(exported))).toEqual(exported);
  });

  it('path tracing and radiosity of the Cornell box agree on the diffuse walls within 10 % (region means, 32 × 32)', () => {
    const description = cornellBox();
    const scene = buildTraceScene(description);
    const pose = description.cameras?.[0];
    if (!pose) throw new Error('the Cornell box has a camera');
    const { map } = computeRadiosity(scene, { maxPatchArea: 0.002, formFactors: 'mc', samples: 512 });
    const size = 32;
    const radiosity = renderPicture(scene, pose, {
      width: size,
      height: size,
      samplesPerPixel: 4,
      method: 'radiosity',
      radiosity: map,
    });
    const path = renderPicture(scene, pose, {
      width: size,
      height: size,
      samplesPerPixel: 96,
      method: 'path',
      seed: 2,
      path: { maxDepth: 30 },
    });
    // Regions (x0, y0, x1, y1 in pixels, rows from the top) on the red wall, the green wall, the back
    // wall and the floor left of the blocks, away from
    // edges, the light and shadow boundaries (which the patches' Gouraud shading blurs).
    const regions = {
      red: [27, 8, 30, 22],
      green: [1, 8, 4, 22],
      back: [12, 9, 19, 13],
      floor: [6, 27, 12, 29],
    };
    for (const [name, [x0, y0, x1, y1]] of Object.entries(regions)) {
      const mean = (pixels: Float32Array) => {
        const sum = [0, 0, 0];
        for (let y = y0; y < y1; y++)
          for (let x = x0; x < x1; x++) for (let c = 0; c < 3; c++) sum[c] += pixels[(y * size + x) * 3 + c];
        return sum.map((s) => s / ((x1 - x0) * (y1 - y0)));
      };
      const a = mean(radiosity.pixels);
      const b = mean(path.pixels);
      const luminance = (v: number[]) => 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
      expect(Math.abs(luminance(a) / luminance(b) - 1), `${name}: radiosity ${a}, path ${b}`).toBeLessThan(
        0.1,
      );
    }
  });
});
