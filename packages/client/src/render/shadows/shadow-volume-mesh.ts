/**
 * The geometry a caster's shadow volume is extruded from (8.5 Shadow Volumes), built once per mesh.
 *
 * The book finds the silhouette edges — edges between a face turned to the light and one turned away —
 * and extrudes them away from the light. We do the finding on the GPU instead, from geometry that does
 * not change: every triangle gets three vertices of its own, each carrying the triangle's normal, and
 * every edge shared by two triangles gets a quad of zero area between the two triangles' copies of it.
 * The vertex shader (`shadow-volume.vert.glsl`) moves the vertices of each face turned to the light
 * away from it; a quad whose two faces both move (or both stay) keeps zero area, a quad between a face
 * that moves and one that stays — a silhouette edge — stretches into a side of the volume. The faces
 * turned away stay where they are and close the volume at the caster (its near cap), the moved faces
 * close it at the far end (its far cap), so the volume is closed, as z-fail needs.
 *
 * Why on the GPU: the cars move and turn every frame, and the silhouette depends on the light's
 * direction in each car's own frame; finding it on the CPU would mean walking every car's edges and
 * uploading new sides each frame, where this mesh is uploaded once and drawn instanced like the car.
 * The faces that move are the lit ones, not the dark ones: the volume then starts at the caster's
 * dark side, and its own lit faces are never inside it (no self-shadowing by the cap).
 *
 * A closed volume needs a closed mesh (the stencil count is the number of times the volume winds round
 * a pixel's point; an open surface has no inside): an open mesh is given a back (`shadowVolumeMesh`).
 */
export interface ShadowVolumeMesh {
  /** x, y, z per vertex: three per triangle (the quads reuse them). */
  positions: Float32Array;
  /** The normal of the triangle each vertex belongs to (unit length). */
  faceNormals: Float32Array;
  /** The mesh's triangles (its caps), then two triangles per shared edge (the sides). */
  indices: Uint32Array;
  /** Indices of the caps (the first `capIndexCount`); the rest are the sides' quads. */
  capIndexCount: number;
  /** Edges of the mesh without as many faces running along them one way as the other (open edges). */
  openEdges: number;
  /** True when the mesh was not closed and was given a back (each triangle again, wound the other way). */
  doubled: boolean;
}

/** A vertex position as a key: vertices the mesh splits (for their normals or UVs) are one point here. */
function pointKey(positions: ArrayLike<number>, v: number): string {
  return `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`;
}

/** The mesh's vertices welded by position: each vertex's index in the list of distinct points. */
export function weldedVertices(positions: ArrayLike<number>): Uint32Array {
  const ids = new Map<string, number>();
  const welded = new Uint32Array(positions.length / 3);
  for (let v = 0; v < welded.length; v++) {
    const key = pointKey(positions, v);
    let id = ids.get(key);
    if (id === undefined) {
      id = ids.size;
      ids.set(key, id);
    }
    welded[v] = id;
  }
  return welded;
}

/** One directed edge of a triangle: from its corner `corner` to the next. */
interface HalfEdge {
  triangle: number;
  corner: number;
  /** True when it runs from the smaller welded point to the larger. */
  forward: boolean;
}

/**
 * The edges of a triangle mesh with the triangles on each, found once (welded by position): the
 * adjacency both the silhouette search and the volume's quads are built from.
 */
export function edgeAdjacency(
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
): Map<string, HalfEdge[]> {
  if (indices.length % 3 !== 0)
    throw new Error(`shadow volumes: ${indices.length} indices are not whole triangles`);
  const welded = weldedVertices(positions);
  const edges = new Map<string, HalfEdge[]>();
  for (let t = 0; t < indices.length / 3; t++)
    for (let corner = 0; corner < 3; corner++) {
      const a = welded[indices[3 * t + corner]];
      const b = welded[indices[3 * t + ((corner + 1) % 3)]];
      if (a === b) continue;
      const key = a < b ? `${a}:${b}` : `${b}:${a}`;
      const list = edges.get(key) ?? [];
      list.push({ triangle: t, corner, forward: a < b });
      edges.set(key, list);
    }
  return edges;
}

/** A triangle's unit normal (its corners counter-clockwise seen from the front), or zeros when degenerate. */
export function triangleNormal(
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
  t: number,
): [number, number, number] {
  const p = (c: number) => {
    const v = indices[3 * t + c];
    return [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
  };
  const [a, b, c] = [p(0), p(1), p(2)];
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  const n: [number, number, number] = [
    u[1] * w[2] - u[2] * w[1],
    u[2] * w[0] - u[0] * w[2],
    u[0] * w[1] - u[1] * w[0],
  ];
  const l = Math.hypot(n[0], n[1], n[2]);
  return l > 0 ? [n[0] / l, n[1] / l, n[2] / l] : [0, 0, 0];
}

/** True when the face looks at the light (the test the vertex shader makes per vertex). */
function facesLight(n: ArrayLike<number>, towardsLight: ArrayLike<number>): boolean {
  return n[0] * towardsLight[0] + n[1] * towardsLight[1] + n[2] * towardsLight[2] > 0;
}

/**
 * The silhouette edges of a mesh seen from a directional light (the CPU reference of what the vertex
 * shader's extrusion makes sides of): edges between a face turned towards `towardsLight` and one turned
 * away. Each as the pair of its end points' positions, in the lit face's winding.
 */
export function silhouetteEdges(
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
  towardsLight: readonly [number, number, number],
): [number, number, number][][] {
  const normals = Array.from({ length: indices.length / 3 }, (_, t) => triangleNormal(positions, indices, t));
  const point = (v: number): [number, number, number] => [
    positions[3 * v],
    positions[3 * v + 1],
    positions[3 * v + 2],
  ];
  const result: [number, number, number][][] = [];
  for (const faces of edgeAdjacency(positions, indices).values()) {
    if (faces.length !== 2) continue;
    const [f, g] = faces;
    const litF = facesLight(normals[f.triangle], towardsLight);
    if (litF === facesLight(normals[g.triangle], towardsLight)) continue;
    const lit = litF ? f : g;
    const a = indices[3 * lit.triangle + lit.corner];
    const b = indices[3 * lit.triangle + ((lit.corner + 1) % 3)];
    result.push([point(a), point(b)]);
  }
  return result;
}

/**
 * The volume geometry of a mesh (see the file's comment). A mesh that is not closed (the car's body is
 * open where its glass and lamps are, a sheet has no inside) is made closed by giving it a back: each
 * triangle again, wound the other way — a shell of no thickness, whose volume is the shadow of the sheet.
 */
export function shadowVolumeMesh(positions: ArrayLike<number>, indices: ArrayLike<number>): ShadowVolumeMesh {
  const adjacency = edgeAdjacency(positions, indices);
  let openEdges = 0;
  for (const faces of adjacency.values())
    if (2 * faces.filter((f) => f.forward).length !== faces.length) openEdges++;
  const closed = openEdges === 0;
  const triangles = Array.from(indices);
  if (!closed)
    for (let t = 0; t < indices.length; t += 3) triangles.push(indices[t], indices[t + 2], indices[t + 1]);
  const count = triangles.length / 3;
  const out = new Float32Array(count * 9);
  const normals = new Float32Array(count * 9);
  for (let t = 0; t < count; t++) {
    const n = triangleNormal(positions, triangles, t);
    for (let c = 0; c < 3; c++) {
      const v = triangles[3 * t + c];
      out.set([positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]], (3 * t + c) * 3);
      normals.set(n, (3 * t + c) * 3);
    }
  }
  const sides: number[] = [];
  // Every edge now has as many faces running along it each way: each one way is paired with one the
  // other way (in the order found: the mesh's own pairs first, a sheet's edge with its own back).
  for (const faces of edgeAdjacency(positions, triangles).values()) {
    const forward = faces.filter((f) => f.forward);
    const backward = faces.filter((f) => !f.forward);
    forward.forEach((f, i) => {
      const g = backward[i];
      // f runs a → b, g runs b → a; the quad runs b_f → a_f → a_g → b_g (each of its edges opposite to
      // the face it meets), wound as the faces are, so the stretched volume stays consistently oriented.
      const aF = 3 * f.triangle + f.corner;
      const bF = 3 * f.triangle + ((f.corner + 1) % 3);
      const bG = 3 * g.triangle + g.corner;
      const aG = 3 * g.triangle + ((g.corner + 1) % 3);
      sides.push(bF, aF, aG, bF, aG, bG);
    });
  }
  const all = new Uint32Array(count * 3 + sides.length);
  for (let i = 0; i < count * 3; i++) all[i] = i;
  all.set(sides, count * 3);
  return {
    positions: out,
    faceNormals: normals,
    indices: all,
    capIndexCount: count * 3,
    openEdges,
    doubled: !closed,
  };
}

/**
 * The CPU reference of `shadow-volume.vert.glsl` on a volume mesh in its own frame: each vertex of a face
 * turned towards the light moved `distance` away from it. The positions of the extruded volume.
 */
export function extrudeVolume(
  mesh: ShadowVolumeMesh,
  towardsLight: readonly [number, number, number],
  distance: number,
): Float32Array {
  const moved = Float32Array.from(mesh.positions);
  for (let v = 0; v < moved.length / 3; v++) {
    if (!facesLight(mesh.faceNormals.subarray(3 * v, 3 * v + 3), towardsLight)) continue;
    for (let k = 0; k < 3; k++) moved[3 * v + k] -= towardsLight[k] * distance;
  }
  return moved;
}

/** The signed volume a closed triangle surface encloses (divergence theorem): 0 for an open one's area. */
export function signedVolume(positions: ArrayLike<number>, indices: ArrayLike<number>): number {
  let sum = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((v) => [
      positions[3 * v],
      positions[3 * v + 1],
      positions[3 * v + 2],
    ]);
    sum +=
      a[0] * (b[1] * c[2] - b[2] * c[1]) -
      a[1] * (b[0] * c[2] - b[2] * c[0]) +
      a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return sum / 6;
}
