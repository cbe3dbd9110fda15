import type { Mesh } from '@nvmc/scene';
import {
  buildTraceScene,
  cutIntoPatches,
  type FormFactors,
  type Patches,
  radianceAt,
  radiosityMap,
} from '@nvmc/trace';
import { describe, expect, it } from 'vitest';
import { ambientIrradiance, bakedMesh, vertexMeans } from '../../src/radiosity/baked-light';

/** A flat quadrilateral in y = 0 facing up, cut into a small triangle (area 1) and a big one (area 4). */
function floor(): Mesh {
  return {
    name: 'floor',
    // The corner at x = 4 makes one triangle (area 4) four times the other's (area 1).
    positions: new Float32Array([0, 0, 0, 0, 0, 2, 1, 0, 2, 4, 0, 0]),
    normals: new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]),
    uvs: new Float32Array([0, 0, 0, 1, 0.25, 1, 1, 0]),
    indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
  };
}

describe('the bake: per-vertex averaging', () => {
  it("gives a vertex shared by two patches their area-weighted mean, and a patch's own corner its value", () => {
    // Patches 0 (area 1) and 1 (area 3) share vertices 1 and 2; vertex 0 is patch 0's alone, 3 patch 1's.
    const corners = Int32Array.from([0, 1, 2, 1, 3, 2]);
    const area = Float64Array.from([1, 3]);
    const values = Float64Array.from([10, 20, 30, 2, 4, 6]);
    const means = vertexMeans(corners, 4, area, values);
    // (1·10 + 3·2)/4 = 4, (1·20 + 3·4)/4 = 8, (1·30 + 3·6)/4 = 12 (the plain mean would be 6, 12, 18).
    expect(Array.from(means.subarray(3, 6))).toEqual([4, 8, 12]);
    expect(Array.from(means.subarray(6, 9))).toEqual([4, 8, 12]);
    expect(Array.from(means.subarray(0, 3))).toEqual([10, 20, 30]);
    expect(Array.from(means.subarray(9, 12))).toEqual([2, 4, 6]);
  });

  it('weights by area on a real cut: the diagonal of a rectangle of a big and a small triangle', () => {
    const scene = buildTraceScene({
      objects: [{ mesh: floor(), material: 0 }],
      materials: [{ kind: 'diffuse', albedo: [0.5, 0.5, 0.5] }],
    });
    const patches = cutIntoPatches(scene, { maxPatchArea: 100 });
    expect(patches.count).toBe(2);
    expect(patches.area[1] / patches.area[0]).toBeCloseTo(4, 6);
    const values = Float64Array.from([1, 1, 1, 5, 5, 5]);
    const map = radiosityMap(patches, values);
    const means = vertexMeans(map.patchCorners, map.positions.length / 3, patches.area, values);
    // The shared edge's ends (0, 0, 0) and (1, 0, 2): (1·1 + 4·5)/5 = 4.2 (the plain mean is 3).
    for (let v = 0; v < map.positions.length / 3; v++) {
      const [x, , z] = map.positions.subarray(v * 3, v * 3 + 3);
      const shared = (x === 0 && z === 0) || (x === 1 && z === 2);
      expect(means[v * 3]).toBeCloseTo(shared ? 4.2 : x === 4 ? 5 : 1, 6);
    }
  });

  it('refuses values that do not fit the patches', () => {
    expect(() =>
      vertexMeans(Int32Array.from([0, 1, 2]), 3, Float64Array.from([1, 2]), new Float64Array(3)),
    ).toThrow(/1 patches with 2 areas/);
    expect(() =>
      vertexMeans(Int32Array.from([0, 1, 5]), 3, Float64Array.from([1]), new Float64Array(3)),
    ).toThrow(/patch 0 has corner 5, outside the 3 vertices/);
  });
});

describe('the bake: meshes cut on the patch grid', () => {
  it("places every grid vertex where the patches' corners are and colours it as the solution's Gouraud interpolation", () => {
    const mesh = floor();
    const scene = buildTraceScene({
      objects: [{ mesh, material: 0 }],
      materials: [{ kind: 'diffuse', albedo: [0.5, 0.5, 0.5] }],
    });
    const patches = cutIntoPatches(scene, { maxPatchArea: 0.3 });
    const radiosity = new Float64Array(patches.count * 3);
    for (let p = 0; p < patches.count; p++) radiosity.set([p, 2 * p, patches.centroid[p * 3]], p * 3);
    const map = radiosityMap(patches, radiosity);
    const baked = bakedMesh(mesh, 0, map, map.radiance);
    // One triangle per patch, facing up as the original.
    expect(baked.indices.length / 3).toBe(patches.count);
    const n0 = map.divisions[0];
    const n1 = map.divisions[1];
    expect(baked.positions.length / 3).toBe(((n0 + 1) * (n0 + 2) + (n1 + 1) * (n1 + 2)) / 2);
    const p = baked.positions;
    for (let k = 0; k < baked.indices.length; k += 3) {
      const [a, b, c] = [baked.indices[k], baked.indices[k + 1], baked.indices[k + 2]];
      const e1 = [p[b * 3] - p[a * 3], p[b * 3 + 2] - p[a * 3 + 2]];
      const e2 = [p[c * 3] - p[a * 3], p[c * 3 + 2] - p[a * 3 + 2]];
      // y of (e1 × e2) with y = 0: e1.z·e2.x − e1.x·e2.z > 0 faces up.
      expect(e1[1] * e2[0] - e1[0] * e2[1]).toBeGreaterThan(0);
    }
    // Each vertex's colour is the solution's interpolated radiance at that point of its triangle.
    const out: [number, number, number] = [0, 0, 0];
    let v = 0;
    for (let t = 0; t < 2; t++) {
      const n = map.divisions[t];
      for (let i = 0; i <= n; i++)
        for (let j = 0; j <= n - i; j++, v++) {
          radianceAt(map, t, i / n, j / n, out);
          for (let c = 0; c < 3; c++) expect(baked.colors[v * 3 + c]).toBeCloseTo(out[c], 5);
        }
    }
    // The UVs are interpolated with the positions: this floor's u is x/4 and v is z/2.
    const uv = baked.uvs as Float32Array;
    for (let k = 0; k < baked.positions.length / 3; k++) {
      expect(uv[k * 2]).toBeCloseTo(p[k * 3] / 4, 5);
      expect(uv[k * 2 + 1]).toBeCloseTo(p[k * 3 + 2] / 2, 5);
    }
  });
});

describe('the bake: the ambient light it replaces', () => {
  it('is the sky seen (ρ·H_sky divided by ρ) plus the light gathered from the other patches, Σ F B', () => {
    const patches = {
      count: 2,
      reflectance: Float64Array.from([0.5, 0.25, 0, 0.5, 0.5, 0.5]),
    } as unknown as Patches;
    const rows = [
      { patches: Int32Array.from([1]), values: Float64Array.from([0.2]) },
      { patches: Int32Array.from([0]), values: Float64Array.from([0.4]) },
    ];
    const formFactors = { row: (i: number) => rows[i] } as unknown as FormFactors;
    const B = Float64Array.from([1, 2, 3, 10, 20, 30]);
    const sky = Float64Array.from([0.5, 0.5, 0.5, 1, 1, 1]);
    const E = ambientIrradiance(patches, formFactors, B, sky);
    // Patch 0: 0.5/0.5 + 0.2·10, 0.5/0.25 + 0.2·20, (ρ = 0: no sky known) 0 + 0.2·30.
    expect(E[0]).toBeCloseTo(3, 12);
    expect(E[1]).toBeCloseTo(6, 12);
    expect(E[2]).toBeCloseTo(6, 12);
    // Patch 1: 1/0.5 + 0.4·(1, 2, 3).
    expect(Array.from(E.subarray(3))).toEqual([2.4, 2.8, 2 + 0.4 * 3]);
  });
});
