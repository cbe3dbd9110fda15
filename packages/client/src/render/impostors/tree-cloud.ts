import { type Mesh, treeMesh } from '@nvmc/scene';
import { buildBillboardCloud, type CloudModel, type CloudPlane, type Vec3 } from './billboard-cloud';
import type { Picture } from './sprite-pictures';
import { pictureLight, rasteriseMesh } from './tree-picture';

/**
 * The race tree as a billboard cloud (book client 9.3, chapter 9, 9.2 Billboarding, "even better trees"):
 * the unit tree's trunk and crown (`@nvmc/scene` race/trees.ts) cut into planes within `treeCloudEpsilon`
 * (render/impostors/billboard-cloud.ts), each plane textured on the CPU with its triangles projected
 * orthographically onto it, shaded as the billboard's picture is (render/impostors/tree-picture.ts). The
 * pictures share one atlas; the planes are quads in the unit tree's space, drawn instanced per tree.
 */

/** How far (unit tree: 1 m tall) a vertex may lie from its plane: 12 cm: four planes
 * (6 cm keeps every facet of the cone on a plane of its own: ten). */
export const treeCloudEpsilon = 0.12;
/** Texels per metre of the unit tree in the atlas. */
const texelsPerUnit = 96;
/** Empty texels round each plane's picture in the atlas, so linear filtering never reads a neighbour. */
const padding = 2;
const atlasWidth = 256;

export interface TreeCloud {
  planes: CloudPlane[];
  /** The merged model the planes were cut from (trunk triangles first). */
  model: CloudModel;
  atlas: Picture;
  /** The quads: four corners a plane (x, y, z in the unit tree), their atlas uvs, two triangles each. */
  positions: Float32Array;
  uvs: Float32Array;
  indices: Uint16Array;
}

/** The trunk and crown as one model, with each triangle's colour (0 trunk, 1 crown) and normals. */
function treeModel(resolution: number): { model: Mesh; part: Uint8Array } {
  const { trunk, crown } = treeMesh({ resolution });
  const trunkVertices = trunk.positions.length / 3;
  const positions = new Float32Array([...trunk.positions, ...crown.positions]);
  const normals = new Float32Array([...trunk.normals!, ...crown.normals!]);
  const indices = new Uint16Array([...trunk.indices, ...Array.from(crown.indices, (i) => i + trunkVertices)]);
  const part = new Uint8Array(indices.length / 3);
  part.fill(1, trunk.indices.length / 3);
  return { model: { positions, normals, indices, name: 'tree.cloud-source' }, part };
}

/** Two unit axes in the plane: v as near the world's up as the plane allows, u = v × n. */
function planeAxes(normal: Vec3): { u: Vec3; v: Vec3 } {
  const up: Vec3 = Math.abs(normal[1]) > 0.99 ? [0, 0, -1] : [0, 1, 0];
  const along = normal[0] * up[0] + normal[1] * up[1] + normal[2] * up[2];
  const raw: Vec3 = [up[0] - along * normal[0], up[1] - along * normal[1], up[2] - along * normal[2]];
  const length = Math.hypot(...raw);
  const v: Vec3 = [raw[0] / length, raw[1] / length, raw[2] / length];
  const u: Vec3 = [
    v[1] * normal[2] - v[2] * normal[1],
    v[2] * normal[0] - v[0] * normal[2],
    v[0] * normal[1] - v[1] * normal[0],
  ];
  return { u, v };
}

/** The unit tree's billboard cloud in the race's tree colours (linear RGB), premultiplied in the atlas. */
export function treeCloud(
  crownColour: readonly number[],
  trunkColour: readonly number[],
  resolution = 8,
): TreeCloud {
  const { model, part } = treeModel(resolution);
  const planes = buildBillboardCloud(model, treeCloudEpsilon);
  // Each plane's rectangle: its triangles' vertices in (u, v), padded.
  const tiles = planes.map((plane) => {
    const { u, v } = planeAxes(plane.normal);
    let [u0, v0, u1, v1] = [Infinity, Infinity, -Infinity, -Infinity];
    for (const t of plane.triangles)
      for (let k = 0; k < 3; k++) {
        const i = model.indices[3 * t + k];
        const p = [model.positions[3 * i], model.positions[3 * i + 1], model.positions[3 * i + 2]];
        const pu = p[0] * u[0] + p[1] * u[1] + p[2] * u[2];
        const pv = p[0] * v[0] + p[1] * v[1] + p[2] * v[2];
        [u0, u1, v0, v1] = [Math.min(u0, pu), Math.max(u1, pu), Math.min(v0, pv), Math.max(v1, pv)];
      }
    const width = Math.max(1, Math.ceil((u1 - u0) * texelsPerUnit)) + 2 * padding;
    const height = Math.max(1, Math.ceil((v1 - v0) * texelsPerUnit)) + 2 * padding;
    return { plane, u, v, u0, v0, width, height, x: 0, y: 0 };
  });
  // Shelf packing, tallest first, into rows of the atlas's width.
  const order = [...tiles].sort((a, b) => b.height - a.height);
  let [x, y, shelf] = [0, 0, 0];
  for (const tile of order) {
    if (tile.width > atlasWidth) throw new Error(`tree cloud: a plane is ${tile.width} texels wide`);
    if (x + tile.width > atlasWidth) [x, y, shelf] = [0, y + shelf, 0];
    [tile.x, tile.y] = [x, y];
    x += tile.width;
    shelf = Math.max(shelf, tile.height);
  }
  const atlasHeight = 2 ** Math.ceil(Math.log2(Math.max(1, y + shelf)));
  const texels = new Uint8Array(atlasWidth * atlasHeight * 4);
  const positions: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  const samples = 3;
  tiles.forEach((tile, index) => {
    const { plane, u, v } = tile;
    const n = plane.normal;
    // The plane's triangles only, projected along its normal into the tile (texel units).
    const own = new Uint16Array(
      plane.triangles.flatMap((t) => [0, 1, 2].map((k) => model.indices[3 * t + k])),
    );
    const project = (px: number, py: number, pz: number): [number, number, number] => [
      (px * u[0] + py * u[1] + pz * u[2] - tile.u0) * texelsPerUnit + padding,
      (px * v[0] + py * v[1] + pz * v[2] - tile.v0) * texelsPerUnit + padding,
      px * n[0] + py * n[1] + pz * n[2],
    ];
    const grid = rasteriseMesh(
      { positions: model.positions, indices: own },
      project,
      tile.width,
      tile.height,
      samples,
    );
    // Each triangle's colour, shaded by its mean vertex normal as the billboard's picture is.
    const shades = plane.triangles.map((t) => {
      const normal = [0, 0, 0];
      for (let k = 0; k < 3; k++)
        for (let c = 0; c < 3; c++) normal[c] += model.normals![3 * model.indices[3 * t + k] + c];
      const length = Math.hypot(normal[0], normal[1], normal[2]) || 1;
      const lambert = Math.max(
        0,
        (normal[0] * pictureLight[0] + normal[1] * pictureLight[1] + normal[2] * pictureLight[2]) / length,
      );
      const colour = part[t] === 0 ? trunkColour : crownColour;
      return colour.map((c) => c * (0.45 + 0.55 * lambert));
    });
    const s2 = samples * samples;
    for (let ty = 0; ty < tile.height; ty++)
      for (let tx = 0; tx < tile.width; tx++) {
        const sum = [0, 0, 0];
        let covered = 0;
        for (let sy = 0; sy < samples; sy++)
          for (let sx = 0; sx < samples; sx++) {
            const hit = grid.triangle[(ty * samples + sy) * tile.width * samples + tx * samples + sx];
            if (hit < 0) continue;
            covered++;
            const shade = shades[hit];
            for (let c = 0; c < 3; c++) sum[c] += shade[c];
          }
        const i = ((tile.y + ty) * atlasWidth + tile.x + tx) * 4;
        for (let c = 0; c < 3; c++) texels[i + c] = Math.round((255 * sum[c]) / s2);
        texels[i + 3] = Math.round((255 * covered) / s2);
      }
    // The quad: the tile's corners back on the plane (n·p = offset), uvs into the atlas.
    for (const [cu, cv] of [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]) {
      const su = tile.u0 + (cu * tile.width - padding) / texelsPerUnit;
      const sv = tile.v0 + (cv * tile.height - padding) / texelsPerUnit;
      for (let c = 0; c < 3; c++) positions.push(n[c] * plane.offset + u[c] * su + v[c] * sv);
      uvs.push((tile.x + cu * tile.width) / atlasWidth, (tile.y + cv * tile.height) / atlasHeight);
    }
    const base = index * 4;
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  });
  return {
    planes,
    model,
    atlas: { width: atlasWidth, height: atlasHeight, texels },
    positions: new Float32Array(positions),
    uvs: new Float32Array(uvs),
    indices: new Uint16Array(indices),
  };
}
