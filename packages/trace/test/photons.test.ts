import type { Mesh } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { Ray } from '../src/geometry/ray';
import { PathTracer } from '../src/integrators/path-tracer';
import { buildPhotonMap, irradianceEstimate, PhotonList, PhotonNeighbours } from '../src/photons/photon-map';
import { tracePhotons } from '../src/photons/photon-tracer';
import { RandomStream } from '../src/sampling/random-stream';
import type { Material, Rgb } from '../src/scene/materials';
import { buildTraceScene } from '../src/scene/trace-scene';

// Photon tracing (book §11.2.1, chapters-6-11.md 11.H): the density estimate of photons from a point
// light reproduces the analytic irradiance I cos θ/r², and a mirror's caustic is the light of the
// mirror image of the lamp.

function quadMesh(corners: number[][], name: string): Mesh {
  return {
    positions: Float32Array.from(corners.flat()),
    indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
    name,
  };
}

/** y = 0 from x0 to x1, z from −3 to 3, facing +y. */
const floor = (x0: number, x1: number) =>
  quadMesh(
    [
      [x0, 0, -3],
      [x0, 0, 3],
      [x1, 0, 3],
      [x1, 0, -3],
    ],
    'floor',
  );
/** x = 0, y 0…3, z −3…3, facing +x. */
const mirrorWall = quadMesh(
  [
    [0, 0, -3],
    [0, 3, -3],
    [0, 3, 3],
    [0, 0, 3],
  ],
  'mirror',
);

const intensity: Rgb = [2, 1, 0.5];
const up = [0, 1, 0];

describe('photon map', () => {
  it('the k nearest photons are the k nearest (kd-tree against a scan)', () => {
    const list = new PhotonList();
    const random = new RandomStream(4, 0, 0);
    for (let i = 0; i < 3000; i++)
      list.add([random.float(), random.float(), random.float()], [1, 1, 1], [0, -1, 0]);
    const map = buildPhotonMap(list, 3000);
    const neighbours = new PhotonNeighbours(25);
    for (let q = 0; q < 50; q++) {
      const p = [random.float(), random.float(), random.float()];
      neighbours.search(map, p[0], p[1], p[2], 10);
      const found = Array.from(neighbours.distance2.subarray(0, neighbours.found)).sort((a, b) => a - b);
      const all: number[] = [];
      for (let s = 0; s < map.count; s++)
        all.push(
          (map.positions[s * 3] - p[0]) ** 2 +
            (map.positions[s * 3 + 1] - p[1]) ** 2 +
            (map.positions[s * 3 + 2] - p[2]) ** 2,
        );
      all.sort((a, b) => a - b);
      expect(found).toEqual(all.slice(0, 25));
    }
  });

  it('photons from a point light above a plane give its irradiance I cos θ/r² within 10 %', () => {
    const scene = buildTraceScene({
      objects: [{ mesh: floor(-3, 3), material: 0 }],
      materials: [{ kind: 'diffuse', albedo: [0, 0, 0] }],
      lamps: [{ position: [0, 1, 0], intensity }],
    });
    const map = tracePhotons(scene, { photons: 400_000, store: 'all', seed: 3 });
    // Every photon emitted into the solid angle of the 6 × 6 plane lands on it: 4 asin(a²/(a² + h²))
    // of 4π for a square of half-side a = 3 at height h = 1.
    expect(map.count / 400_000).toBeCloseTo((4 * Math.asin(9 / 10)) / (4 * Math.PI), 2);
    const neighbours = new PhotonNeighbours(1000);
    const E = [0, 0, 0];
    for (const p of [
      [0, 0, 0],
      [0.5, 0, 0.2],
      [-0.8, 0, 0.6],
    ]) {
      irradianceEstimate(map, neighbours, p, up, 0.5, E);
      const r2 = p[0] ** 2 + 1 + p[2] ** 2;
      const cos = 1 / Math.sqrt(r2);
      for (let c = 0; c < 3; c++) expect(Math.abs(E[c] / ((intensity[c] * cos) / r2) - 1)).toBeLessThan(0.1);
    }
  });
});

describe('caustic photons', () => {
  const materials: Material[] = [
    { kind: 'diffuse', albedo: [0.5, 0.5, 0.5] },
    { kind: 'conductor', f0: [1, 1, 1], roughness: 0 },
  ];
  const scene = buildTraceScene({
    objects: [
      { mesh: floor(0, 5), material: 0 },
      { mesh: mirrorWall, material: 1 },
    ],
    materials,
    lamps: [{ position: [1, 1, 0], intensity }],
  });
  // A perfect mirror at x = 0: the caustic on the floor is the light of the lamp's image at (−1, 1, 0).
  const image = [-1, 1, 0];
  const caustic = (p: number[]) => {
    const d = [p[0] - image[0], p[1] - image[1], p[2] - image[2]];
    const r2 = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
    return intensity.map((I) => (I * (image[1] / Math.sqrt(r2))) / r2);
  };
  const map = tracePhotons(scene, { photons: 300_000, store: 'caustics', seed: 8 });

  it('only photons that came by the mirror are kept, and they give the image source’s irradiance within 10 %', () => {
    // Only the photons that the mirror sends onto the floor: the floor seen from the image source
    // through the mirror, a small part of all directions (none of the direct hits).
    expect(map.count).toBeGreaterThan(0.05 * 300_000);
    expect(map.count).toBeLessThan(0.15 * 300_000);
    for (let s = 0; s < map.count; s++) expect(map.directions[s * 3]).toBeGreaterThan(0);
    const neighbours = new PhotonNeighbours(800);
    const E = [0, 0, 0];
    for (const p of [
      [1, 0, 0],
      [2, 0, 1],
      [0.6, 0, -0.7],
    ]) {
      irradianceEstimate(map, neighbours, p, up, 0.5, E);
      const expected = caustic(p);
      for (let c = 0; c < 3; c++) expect(Math.abs(E[c] / expected[c] - 1)).toBeLessThan(0.1);
    }
  });

  it('the path tracer with the caustic map adds ρ/π · E_caustic at a diffuse hit, which light sampling alone misses', () => {
    const gather = { map, k: 800, maxRadius: 0.5 };
    const withMap = new PathTracer(scene, { maxDepth: 1, caustics: gather });
    const without = new PathTracer(scene, { maxDepth: 1 });
    const ray = new Ray([1, 2, 0], [0, -1, 0]);
    const a = withMap.radiance(ray, new RandomStream(1, 0, 0), [0, 0, 0]);
    const b = without.radiance(ray, new RandomStream(1, 0, 0), [0, 0, 0]);
    const expected = caustic([1, 0, 0]);
    for (let c = 0; c < 3; c++) {
      // The lamp alone, by light sampling: ρ/π · I cos θ/r² with r = 1 — the same with and without the map.
      expect(b[c]).toBeCloseTo((0.5 / Math.PI) * intensity[c], 9);
      expect(Math.abs((a[c] - b[c]) / ((0.5 / Math.PI) * expected[c]) - 1)).toBeLessThan(0.1);
    }
  });

  it('with an area light, the caustic comes from the map alone: the path tracer drops its own diffuse–mirror–light paths', () => {
    // A 0.2 m square light at (1, 1, 0) facing the mirror (−x), black behind; its image is a square
    // at (−1, 1, 0) facing +x. The floor at p = (0.5, 0, 0) gets both: the light directly (by light
    // sampling) and its image (the caustic, from the map).
    const side = 0.1;
    const light = quadMesh(
      [
        [1, 1 - side, -side],
        [1, 1 - side, side],
        [1, 1 + side, side],
        [1, 1 + side, -side],
      ],
      'light',
    );
    const radiance: Rgb = [4, 2, 1];
    const lit = buildTraceScene({
      objects: [
        { mesh: floor(0, 5), material: 0 },
        { mesh: mirrorWall, material: 1 },
        { mesh: light, material: 2 },
      ],
      materials: [...materials, { kind: 'diffuse', albedo: [0, 0, 0], emission: radiance }],
    });
    expect(lit.faceNormals[4 * 3]).toBe(-1);
    const photonMap = tracePhotons(lit, { photons: 200_000, seed: 2 });
    // Depth 2: p, the mirror, then the light (the path the map replaces) or the floor again (whose
    // light, diffuse–mirror–diffuse, is not a caustic at p and is left out of the analytic value).
    const tracer = new PathTracer(lit, { maxDepth: 2, caustics: { map: photonMap, k: 200, maxRadius: 0.5 } });
    const p = [0.5, 0, 0];
    // A small square light seen from p at horizontal distance dx, height 1: E ≈ L·A·cos·cos/r².
    const irradiance = (dx: number) => {
      const r2 = dx * dx + 1;
      return radiance.map((L) => (L * (2 * side) ** 2 * (dx / Math.sqrt(r2)) * (1 / Math.sqrt(r2))) / r2);
    };
    const direct = irradiance(0.5);
    const caustic = irradiance(1.5);
    const E = direct.map((d, c) => d + caustic[c]);
    const ray = new Ray([p[0], 1, p[2]], [0, -1, 0]);
    const random = new RandomStream();
    const sum = [0, 0, 0];
    const samples = 20_000;
    for (let s = 0; s < samples; s++) {
      random.reset(6, 0, s);
      const L = tracer.radiance(ray, random, [0, 0, 0]);
      for (let c = 0; c < 3; c++) sum[c] += L[c] / samples;
    }
    // The caustic is a third of the total: counted twice (map and paths) the sum would be 30 % more.
    for (let c = 0; c < 3; c++) expect(Math.abs(sum[c] / ((0.5 / Math.PI) * E[c]) - 1)).toBeLessThan(0.1);
  });
});
