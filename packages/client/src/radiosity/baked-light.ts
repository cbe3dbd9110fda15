import type { Mesh } from '@nvmc/scene';
import type { FormFactors, Patches, RadiosityMap } from '@nvmc/trace';

/**
 * A radiosity solution turned into the game's baked light (issue 17, item 6; book chapter 11, Global
 * Illumination, "Radiosity"). Plain functions on typed arrays: the bake worker runs them, the unit tests
 * check them on small hand-made patch sets.
 */

/**
 * Per welded vertex, the area-weighted mean of a per-patch value (3 channels) over the patches that have
 * it as a corner: Σ A_p·x_p / Σ A_p. The book renders a precomputed solution by giving each vertex the
 * mean of the patches around it and interpolating across the patch (Gouraud, chapter 6); weighting by
 * area keeps a sliver patch from pulling a vertex as hard as a big one. `patchCorners` holds three
 * welded vertex indices per patch (`RadiosityMap.patchCorners`). A vertex no patch touches gets 0.
 */
export function vertexMeans(
  patchCorners: Int32Array,
  vertexCount: number,
  area: Float64Array,
  perPatch: Float64Array,
): Float32Array {
  const patches = patchCorners.length / 3;
  if (area.length !== patches || perPatch.length !== patches * 3)
    throw new Error(
      `radiosity: ${patches} patches with ${area.length} areas and ${perPatch.length / 3} values`,
    );
  const sums = new Float64Array(vertexCount * 3);
  const weights = new Float64Array(vertexCount);
  for (let p = 0; p < patches; p++) {
    const a = area[p];
    for (let s = 0; s < 3; s++) {
      const v = patchCorners[p * 3 + s];
      if (!(v >= 0 && v < vertexCount))
        throw new Error(`radiosity: patch ${p} has corner ${v}, outside the ${vertexCount} vertices`);
      weights[v] += a;
      for (let c = 0; c < 3; c++) sums[v * 3 + c] += a * perPatch[p * 3 + c];
    }
  }
  const out = new Float32Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) {
    const w = weights[v];
    if (w > 0) for (let c = 0; c < 3; c++) out[v * 3 + c] = sums[v * 3 + c] / w;
  }
  return out;
}

/**
 * The light each patch gets from everything but the sun and the lamps, as irradiance E (3 per patch):
 * the sky it sees (`skyDirect`, ρ·H_sky from `directRadiosity` with the sky alone, divided back by ρ)
 * plus the light of every other patch, Σ_j F_{i→j} B_j with B the full solution (emission included).
 * This is what the raster frame's hemisphere ambient stands in for — the sun and the lamps it draws
 * itself, with their shadows — so the bake replaces exactly that term: sky occlusion and colour bleeding.
 */
export function ambientIrradiance(
  patches: Patches,
  formFactors: FormFactors,
  radiosity: Float64Array,
  skyDirect: Float64Array,
): Float64Array {
  const { count, reflectance } = patches;
  if (radiosity.length !== count * 3 || skyDirect.length !== count * 3)
    throw new Error(`radiosity: the ambient light of ${count} patches needs 3 values a patch`);
  const out = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    const { patches: js, values } = formFactors.row(i);
    for (let c = 0; c < 3; c++) {
      const rho = reflectance[i * 3 + c];
      let sum = rho > 0 ? skyDirect[i * 3 + c] / rho : 0;
      for (let k = 0; k < js.length; k++) sum += values[k] * radiosity[js[k] * 3 + c];
      out[i * 3 + c] = sum;
    }
  }
  return out;
}

/** A mesh of the race cut on its patches' grid, each vertex with the bake's colour. */
export interface BakedMesh {
  positions: Float32Array;
  normals: Float32Array;
  uvs: Float32Array | null;
  /** 4 per vertex (direction and handedness) when the mesh has tangents, for its tangent-space normal map. */
  tangents: Float32Array | null;
  indices: Uint32Array;
  /** 3 per vertex: the colour drawn (irradiance for the baked light, B/π for the radiosity view). */
  colors: Float32Array;
}

/** Local index of grid vertex (i, j), i + j ≤ n, as `radiosityMap` numbers them. */
function gridVertexIndex(n: number, i: number, j: number): number {
  return i * (n + 1) - (i * (i - 1)) / 2 + j;
}

/**
 * One of the race's meshes re-cut on the patch grid the solver used (`cutIntoPatches`: each triangle in
 * n × n on a barycentric grid): its triangles are the scene's `firstTriangle`, `firstTriangle + 1`, … in
 * order. Positions, normals and UVs are interpolated on the grid, and every grid vertex takes the colour
 * of the welded vertex it is (`perVertex`, 3 per welded vertex), so the colour is continuous across the
 * original triangles' edges.
 */
export function bakedMesh(
  mesh: Mesh,
  firstTriangle: number,
  map: RadiosityMap,
  perVertex: Float32Array,
): BakedMesh {
  const triangles = mesh.indices.length / 3;
  if (firstTriangle + triangles > map.divisions.length)
    throw new Error(
      `radiosity: mesh "${mesh.name ?? '?'}" has ${triangles} triangles from ${firstTriangle}, the solution ${map.divisions.length}`,
    );
  let vertices = 0;
  let cells = 0;
  for (let k = 0; k < triangles; k++) {
    const n = map.divisions[firstTriangle + k];
    vertices += ((n + 1) * (n + 2)) / 2;
    cells += n * n;
  }
  const positions = new Float32Array(vertices * 3);
  const normals = new Float32Array(vertices * 3);
  const uvs = mesh.uvs ? new Float32Array(vertices * 2) : null;
  const hasTangents = mesh.tangents !== undefined && mesh.tangents.length === (mesh.positions.length / 3) * 4;
  const tangents = hasTangents ? new Float32Array(vertices * 4) : null;
  const colors = new Float32Array(vertices * 3);
  const indices = new Uint32Array(cells * 3);
  const p = mesh.positions;
  const nm = mesh.normals;
  let base = 0;
  let at = 0;
  for (let k = 0; k < triangles; k++) {
    const t = firstTriangle + k;
    const n = map.divisions[t];
    const [a, b, c] = [mesh.indices[k * 3], mesh.indices[k * 3 + 1], mesh.indices[k * 3 + 2]];
    for (let i = 0; i <= n; i++)
      for (let j = 0; j <= n - i; j++) {
        const v = base + gridVertexIndex(n, i, j);
        // Grid vertex (i, j) is v0 + (i/n)(v1 − v0) + (j/n)(v2 − v0), as cutIntoPatches places it.
        const w1 = i / n;
        const w2 = j / n;
        const w0 = 1 - w1 - w2;
        for (let e = 0; e < 3; e++)
          positions[v * 3 + e] = w0 * p[a * 3 + e] + w1 * p[b * 3 + e] + w2 * p[c * 3 + e];
        if (nm) {
          let x = w0 * nm[a * 3] + w1 * nm[b * 3] + w2 * nm[c * 3];
          let y = w0 * nm[a * 3 + 1] + w1 * nm[b * 3 + 1] + w2 * nm[c * 3 + 1];
          let z = w0 * nm[a * 3 + 2] + w1 * nm[b * 3 + 2] + w2 * nm[c * 3 + 2];
          const l = Math.hypot(x, y, z) || 1;
          x /= l;
          y /= l;
          z /= l;
          normals.set([x, y, z], v * 3);
        }
        if (uvs && mesh.uvs)
          for (let e = 0; e < 2; e++)
            uvs[v * 2 + e] = w0 * mesh.uvs[a * 2 + e] + w1 * mesh.uvs[b * 2 + e] + w2 * mesh.uvs[c * 2 + e];
        const tg = mesh.tangents;
        if (tangents && tg) {
          // The direction interpolated like the normal; the handedness is the triangle's first corner's.
          let x = w0 * tg[a * 4] + w1 * tg[b * 4] + w2 * tg[c * 4];
          let y = w0 * tg[a * 4 + 1] + w1 * tg[b * 4 + 1] + w2 * tg[c * 4 + 1];
          let z = w0 * tg[a * 4 + 2] + w1 * tg[b * 4 + 2] + w2 * tg[c * 4 + 2];
          const l = Math.hypot(x, y, z) || 1;
          x /= l;
          y /= l;
          z /= l;
          tangents.set([x, y, z, tg[a * 4 + 3]], v * 4);
        }
        const welded = map.vertexOfGrid[map.firstGridVertex[t] + gridVertexIndex(n, i, j)];
        for (let e = 0; e < 3; e++) colors[v * 3 + e] = perVertex[welded * 3 + e];
      }
    // The grid's triangles, wound as the original: "up" (i, j), (i+1, j), (i, j+1) and "down"
    // (i+1, j), (i+1, j+1), (i, j+1).
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n - i; j++) {
        indices.set(
          [
            base + gridVertexIndex(n, i, j),
            base + gridVertexIndex(n, i + 1, j),
            base + gridVertexIndex(n, i, j + 1),
          ],
          at,
        );
        at += 3;
        if (i + j <= n - 2) {
          indices.set(
            [
              base + gridVertexIndex(n, i + 1, j),
              base + gridVertexIndex(n, i + 1, j + 1),
              base + gridVertexIndex(n, i, j + 1),
            ],
            at,
          );
          at += 3;
        }
      }
    base += ((n + 1) * (n + 2)) / 2;
  }
  return { positions, normals, uvs, tangents, indices, colors };
}
