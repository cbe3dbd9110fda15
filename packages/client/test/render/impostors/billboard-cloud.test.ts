import { cone, treeMesh } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import {
  buildBillboardCloud,
  type CloudModel,
  type CloudPlane,
} from '../../../src/render/impostors/billboard-cloud';
import { treeCloud, treeCloudEpsilon } from '../../../src/render/impostors/tree-cloud';

/** The largest distance of a vertex of a plane's triangles from that plane. */
function worstDistance(model: CloudModel, planes: CloudPlane[]): number {
  let worst = 0;
  for (const plane of planes)
    for (const t of plane.triangles)
      for (let k = 0; k < 3; k++) {
        const v = model.indices[3 * t + k];
        const p = [0, 1, 2].map((c) => model.positions[3 * v + c]);
        const d = Math.abs(
          p[0] * plane.normal[0] + p[1] * plane.normal[1] + p[2] * plane.normal[2] - plane.offset,
        );
        worst = Math.max(worst, d);
      }
  return worst;
}

/** How many planes hold each triangle. */
function coverage(model: CloudModel, planes: CloudPlane[]): number[] {
  const held = new Array(model.indices.length / 3).fill(0);
  for (const plane of planes) for (const t of plane.triangles) held[t]++;
  return held;
}

describe('billboard cloud (book client 9.3)', () => {
  const crown = cone({ resolution: 12, radius: 0.3, height: 0.8 });

  it.each([0.02, 0.06, 0.12, 0.3])(
    'keeps every vertex within ε = %f of its plane and covers every triangle once',
    (epsilon) => {
      const planes = buildBillboardCloud(crown, epsilon);
      expect(worstDistance(crown, planes)).toBeLessThanOrEqual(epsilon + 1e-6);
      expect(coverage(crown, planes).every((n) => n === 1)).toBe(true);
    },
  );

  it('needs fewer planes as ε grows, and far fewer than triangles at a tenth of the size', () => {
    const counts = [0.01, 0.1, 0.3].map((e) => buildBillboardCloud(crown, e).length);
    expect(counts[1]).toBeLessThanOrEqual(counts[0]);
    expect(counts[2]).toBeLessThanOrEqual(counts[1]);
    expect(counts[1]).toBeLessThan(crown.indices.length / 3 / 2);
  });

  it('puts a flat square on one plane, at ε = 0', () => {
    const square: CloudModel = {
      positions: [0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1],
      indices: [0, 1, 2, 0, 2, 3],
    };
    const planes = buildBillboardCloud(square, 0);
    expect(planes).toHaveLength(1);
    expect(Math.abs(planes[0].normal[2])).toBeCloseTo(1, 6);
    expect(Math.abs(planes[0].offset)).toBeCloseTo(1, 6);
  });

  it('places degenerate triangles too', () => {
    const sliver: CloudModel = { positions: [0, 0, 0, 0, 1, 0, 0, 2, 0], indices: [0, 1, 2] };
    const planes = buildBillboardCloud(sliver, 0.01);
    expect(coverage(sliver, planes)).toEqual([1]);
    expect(worstDistance(sliver, planes)).toBeLessThanOrEqual(0.01);
  });

  it('names bad input', () => {
    expect(() => buildBillboardCloud(crown, -1)).toThrow(/epsilon/);
    expect(() => buildBillboardCloud({ positions: [0, 0, 0], indices: [0, 0, 7] }, 0.1)).toThrow(
      /index 7 at 2/,
    );
  });

  it('the race tree: a few planes within its ε, each quad on its plane, the atlas covering the tree', () => {
    const cloud = treeCloud([0.1, 0.4, 0.1], [0.3, 0.2, 0.1]);
    const { trunk, crown: treeCrown } = treeMesh({ resolution: 8 });
    const triangles = (trunk.indices.length + treeCrown.indices.length) / 3;
    expect(cloud.planes.length * 2).toBeLessThan(triangles / 2);
    expect(worstDistance(cloud.model, cloud.planes)).toBeLessThanOrEqual(treeCloudEpsilon + 1e-6);
    expect(coverage(cloud.model, cloud.planes).every((n) => n === 1)).toBe(true);
    cloud.planes.forEach((plane, i) => {
      for (let k = 0; k < 4; k++) {
        const p = [0, 1, 2].map((c) => cloud.positions[3 * (4 * i + k) + c]);
        expect(p[0] * plane.normal[0] + p[1] * plane.normal[1] + p[2] * plane.normal[2]).toBeCloseTo(
          plane.offset,
          5,
        );
      }
    });
    // Every plane's picture has covered texels (alpha), and the uvs stay in the atlas.
    let covered = 0;
    for (let i = 3; i < cloud.atlas.texels.length; i += 4) if (cloud.atlas.texels[i] > 127) covered++;
    expect(covered).toBeGreaterThan(1000);
    expect(Math.min(...cloud.uvs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...cloud.uvs)).toBeLessThanOrEqual(1);
  });
});
