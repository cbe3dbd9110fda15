import type { Mesh } from '@nvmc/scene';

/**
 * The scene's triangles as the intersection routines read them: 9 float64s per triangle (v0, v1, v2),
 * in the order the scene lists them, so a triangle's id is its index here. Float64 so that the
 * watertight test and the secondary-ray offsets work in double precision whatever the mesh stored.
 */
export interface TriangleSet {
  positions: Float64Array;
  count: number;
}

/** The triangles of `meshes`, in order (each mesh's triangles after the previous mesh's). */
export function triangleSet(meshes: readonly Mesh[]): TriangleSet {
  let count = 0;
  for (const m of meshes) count += m.indices.length / 3;
  const positions = new Float64Array(count * 9);
  let k = 0;
  for (const m of meshes) {
    const p = m.positions;
    for (let i = 0; i < m.indices.length; i++) {
      const v = m.indices[i] * 3;
      positions[k++] = p[v];
      positions[k++] = p[v + 1];
      positions[k++] = p[v + 2];
    }
  }
  return { positions, count };
}

/** [minx, miny, minz, maxx, maxy, maxz] of every triangle, and of all of them. */
export function triangleBounds(set: TriangleSet): { boxes: Float64Array; total: Float64Array } {
  const boxes = new Float64Array(set.count * 6);
  const total = Float64Array.from([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  const p = set.positions;
  for (let t = 0; t < set.count; t++) {
    for (let a = 0; a < 3; a++) {
      const x0 = p[t * 9 + a];
      const x1 = p[t * 9 + 3 + a];
      const x2 = p[t * 9 + 6 + a];
      const lo = Math.min(x0, x1, x2);
      const hi = Math.max(x0, x1, x2);
      boxes[t * 6 + a] = lo;
      boxes[t * 6 + 3 + a] = hi;
      if (lo < total[a]) total[a] = lo;
      if (hi > total[3 + a]) total[3 + a] = hi;
    }
  }
  return { boxes, total };
}
