import { readFileSync } from 'node:fs';
import { parseRace } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import type { Accelerator } from '../src/accel/accelerator';
import { BruteForce } from '../src/accel/brute-force';
import { Bvh } from '../src/accel/bvh';
import { triangleSet } from '../src/accel/triangle-set';
import { UniformGrid } from '../src/accel/uniform-grid';
import { Hit, Ray } from '../src/geometry/ray';
import { intersectTriangle } from '../src/geometry/triangle';
import { RandomStream } from '../src/sampling/random-stream';
import { raceParts } from '../src/scene/race-geometry';

// The issue asks for 100,000 rays; on the shared 2-core VM brute force over 11k triangles takes about a
// minute for that, so the default run casts 10,000 and TRACE_EQUIVALENCE_RAYS=100000 runs the full count.
const rayCount = Number(process.env.TRACE_EQUIVALENCE_RAYS ?? 10_000);

const raceFile = new URL('../../../races/city.json', import.meta.url);
const race = parseRace(readFileSync(raceFile), { fileName: 'races/city.json' }).race;
const set = triangleSet(raceParts(race).map((p) => p.mesh));

/** Seeded rays: half from anywhere in (and a little outside) the race box, half from eye height. */
function randomRays(count: number, seed: number): Ray[] {
  const random = new RandomStream(seed, 0, 0);
  const [x0, y0, z0, x1, y1, z1] = race.bbox;
  const rays: Ray[] = [];
  for (let n = 0; n < count; n++) {
    const ox = random.range(x0 - 20, x1 + 20);
    const oy = n % 2 === 0 ? random.range(y0 - 1, y1 + 10) : 1.5;
    const oz = random.range(z0 - 20, z1 + 20);
    // Uniform on the sphere; every 16th ray axis-aligned, the DDA's and the slabs' awkward case.
    let dx: number;
    let dy: number;
    let dz: number;
    if (n % 16 === 3) {
      const axis = n % 3;
      const sign = n % 32 < 16 ? 1 : -1;
      [dx, dy, dz] = [axis === 0 ? sign : 0, axis === 1 ? sign : 0, axis === 2 ? sign : 0];
    } else {
      const z = 1 - 2 * random.float();
      const phi = 2 * Math.PI * random.float();
      const r = Math.sqrt(1 - z * z);
      [dx, dy, dz] = [r * Math.cos(phi), z, r * Math.sin(phi)];
    }
    rays.push(new Ray([ox, oy, oz], [dx, dy, dz]));
  }
  return rays;
}

/** The t at which the ray meets the given triangle alone (NaN when it does not). */
function tOf(ray: Ray, triangle: number): number {
  const hit = new Hit();
  return intersectTriangle(ray, set.positions, triangle * 9, triangle, hit) ? hit.t : Number.NaN;
}

/** Brute force's answer for every ray, computed once. */
function referenceHits(rays: Ray[]): Hit[] {
  const reference = new BruteForce(set);
  return rays.map((ray) => {
    const hit = new Hit();
    reference.intersect(ray, hit);
    return hit;
  });
}

function compare(name: string, structure: Accelerator, reference: Hit[], rays: Ray[]) {
  let hits = 0;
  const mismatches: string[] = [];
  const a = new Hit();
  for (let n = 0; n < rays.length; n++) {
    const ray = rays[n];
    const foundA = structure.intersect(ray, a.reset());
    const b = reference[n];
    const foundB = b.found;
    if (foundB) hits++;
    const same =
      foundA === foundB &&
      (!foundA ||
        (a.triangle === b.triangle && a.t === b.t) ||
        // Two triangles met at the same distance (a shared edge or a coplanar overlap) are the same hit.
        (Math.abs(a.t - b.t) <= 1e-9 * (1 + b.t) &&
          Math.abs(tOf(ray, a.triangle) - b.t) <= 1e-9 * (1 + b.t)));
    if (!same && mismatches.length < 5)
      mismatches.push(
        `${name} ray ${n}: ${foundA ? `${a.triangle}@${a.t}` : 'miss'} vs ${foundB ? `${b.triangle}@${b.t}` : 'miss'}`,
      );
    // Shadow queries agree with the nearest hit: something in (0, ∞) exactly when a hit exists.
    if (n % 8 === 0 && structure.occluded(ray, Infinity) !== foundB && mismatches.length < 5)
      mismatches.push(`${name} ray ${n}: occluded() says ${!foundB}`);
  }
  return { hits, mismatches };
}

describe('acceleration structures on the city race', () => {
  const bvh = new Bvh(set);
  const grid = new UniformGrid(set);
  const rays = randomRays(rayCount, 17);
  const reference = referenceHits(rays);

  it(`the BVH and the uniform grid return brute force's first hit for ${rayCount} seeded rays`, () => {
    expect(set.count).toBeGreaterThan(10_000);
    const fromBvh = compare('bvh', bvh, reference, rays);
    const fromGrid = compare('grid', grid, reference, rays);
    expect(fromBvh.mismatches).toEqual([]);
    expect(fromGrid.mismatches).toEqual([]);
    // The rays must actually meet the scene for the comparison to mean anything.
    expect(fromBvh.hits).toBeGreaterThan(rayCount * 0.3);
  });

  it('every BVH node box contains its children, and the leaves hold every triangle once', () => {
    const { nodeBounds: box, nodeData: data, nodeCount } = bvh;
    let leafTriangles = 0;
    const outside: string[] = [];
    for (let node = 0; node < nodeCount; node++) {
      if (data[node * 3 + 1] > 0) {
        leafTriangles += data[node * 3 + 1];
        continue;
      }
      for (const child of [node + 1, data[node * 3]]) {
        for (let a = 0; a < 3; a++) {
          if (box[child * 6 + a] < box[node * 6 + a] || box[child * 6 + 3 + a] > box[node * 6 + 3 + a])
            outside.push(`node ${child} sticks out of ${node} on axis ${a}`);
        }
      }
    }
    expect(outside).toEqual([]);
    expect(leafTriangles).toBe(set.count);
    expect(bvh.stats.nodes).toBe(2 * Number(bvh.stats.leaves) - 1);
  });

  it('reports the build: node counts for the BVH, cells and references for the grid', () => {
    expect(bvh.stats).toMatchObject({ kind: 'bvh', triangles: set.count });
    expect(Number(bvh.stats.maxLeafTriangles)).toBeLessThanOrEqual(16);
    expect(grid.stats.references).toBeGreaterThanOrEqual(set.count);
    expect(Number(grid.stats.filledCells)).toBeGreaterThan(0);
  });

  it('an explicit grid resolution of 1 cell is still correct (one list, the whole scene)', () => {
    const coarse = new UniformGrid(set, { resolution: [1, 1, 1] });
    expect(compare('grid1', coarse, reference.slice(0, 500), rays.slice(0, 500)).mismatches).toEqual([]);
  });
});
