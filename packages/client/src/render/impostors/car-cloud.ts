import type { Picture } from './sprite-pictures';
import { pictureLight, rasteriseMesh } from './tree-picture';

/**
 * The car's billboard cloud of the book's exercise (chapter 9, 9.4.2 #2): "five faces of the car's
 * bounding box (all except the bottom one); the textures are found by making one orthogonal rendering
 * for each face". Each face's picture is the car seen from outside that face, orthographic along its
 * normal, rendered on the CPU from the car's triangles (render/impostors/tree-picture.ts's rasteriser),
 * each texel the nearest triangle's colour shaded by its face normal. The paint is kept apart (alpha 128
 * instead of 255), so each car tints it with its own colour; alpha 0 is empty.
 */

/** One piece of the car in the car's space: its triangles, its colour, whether it is the paint. */
export interface CarCloudPart {
  positions: ArrayLike<number>;
  indices: ArrayLike<number>;
  /** Column-major 4×4 from the piece's space to the car's (identity for the body, the hub for a wheel). */
  matrix: ArrayLike<number>;
  /** sRGB-encoded colour in [0, 1] (the picture stores it so, the shader decodes it). */
  colour: readonly number[];
  paint: boolean;
}

export interface CarCloud {
  /** Five quads (x, y, z in the car's space) on the faces of the box, their uvs in the atlas. */
  positions: Float32Array;
  uvs: Float32Array;
  indices: Uint16Array;
  atlas: Picture;
  /** The box the faces lie on: [minx, miny, minz, maxx, maxy, maxz] in the car's space. */
  box: readonly number[];
}

/** Alpha of a texel of the paint, of any other piece (empty texels are 0). */
export const carCloudAlpha = { paint: 128, other: 255 } as const;

/** The five faces: the axis of the normal, its sign, and the two axes (u, v) the picture spans. */
const faces = [
  { axis: 0, sign: 1, u: 2, v: 1 },
  { axis: 0, sign: -1, u: 2, v: 1 },
  { axis: 2, sign: 1, u: 0, v: 1 },
  { axis: 2, sign: -1, u: 0, v: 1 },
  { axis: 1, sign: 1, u: 0, v: 2 },
] as const;

/** Texels a metre of the car in the atlas: a 4.5 m car is 72 texels long. */
const texelsPerMetre = 16;

function transformed(part: CarCloudPart): Float32Array {
  const m = part.matrix;
  const p = part.positions;
  const out = new Float32Array(p.length);
  for (let i = 0; i < p.length; i += 3)
    for (let r = 0; r < 3; r++)
      out[i + r] = m[r] * p[i] + m[4 + r] * p[i + 1] + m[8 + r] * p[i + 2] + m[12 + r];
  return out;
}

/** The car's billboard cloud from its pieces. */
export function carCloud(parts: readonly CarCloudPart[]): CarCloud {
  if (parts.length === 0) throw new Error('car cloud: the car has no pieces');
  const placed = parts.map(transformed);
  const box = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (const positions of placed)
    for (let i = 0; i < positions.length; i += 3)
      for (let k = 0; k < 3; k++) {
        box[k] = Math.min(box[k], positions[i + k]);
        box[3 + k] = Math.max(box[3 + k], positions[i + k]);
      }
  if (!(box[3] > box[0])) throw new Error('car cloud: the car has no vertices');
  const size = (axis: number) => Math.max(1, Math.ceil((box[3 + axis] - box[axis]) * texelsPerMetre));
  // One row of tiles: the four sides, then the top.
  const tiles = faces.map((face) => ({ face, width: size(face.u), height: size(face.v), x: 0 }));
  let x = 0;
  for (const tile of tiles) {
    tile.x = x;
    x += tile.width + 1;
  }
  const atlasWidth = 2 ** Math.ceil(Math.log2(x));
  const atlasHeight = 2 ** Math.ceil(Math.log2(Math.max(...tiles.map((t) => t.height))));
  const texels = new Uint8Array(atlasWidth * atlasHeight * 4);
  const positions: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  tiles.forEach(({ face, width, height, x: tileX }, index) => {
    const { axis, sign, u, v } = face;
    // Texel coordinates across the face; depth: how far out along the face's normal (nearest wins).
    const project = (p: number[]): [number, number, number] => [
      ((p[u] - box[u]) / (box[3 + u] - box[u] || 1)) * width,
      ((p[v] - box[v]) / (box[3 + v] - box[v] || 1)) * height,
      sign * p[axis],
    ];
    let grid: { triangle: Int32Array; depth: Float32Array } | undefined;
    const owner: { part: number; first: number }[] = [];
    let offset = 0;
    placed.forEach((positions, part) => {
      owner.push({ part, first: offset });
      grid = rasteriseMesh(
        { positions, indices: parts[part].indices as Uint16Array, name: 'car.cloud-source' },
        (px, py, pz) => project([px, py, pz]),
        width,
        height,
        1,
        grid,
        offset,
      );
      offset += parts[part].indices.length / 3;
    });
    for (let ty = 0; ty < height; ty++)
      for (let tx = 0; tx < width; tx++) {
        const hit = grid!.triangle[ty * width + tx];
        if (hit < 0) continue;
        let which = owner.length - 1;
        while (owner[which].first > hit) which--;
        const part = parts[which];
        const t = hit - owner[which].first;
        const corner = (k: number) => {
          const i = part.indices[3 * t + k] * 3;
          const p = placed[which];
          return [p[i], p[i + 1], p[i + 2]];
        };
        const [a, b, c] = [corner(0), corner(1), corner(2)];
        const e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        const e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        const n = [
          e1[1] * e2[2] - e1[2] * e2[1],
          e1[2] * e2[0] - e1[0] * e2[2],
          e1[0] * e2[1] - e1[1] * e2[0],
        ];
        const length = Math.hypot(n[0], n[1], n[2]) || 1;
        // Two-sided: the face normal turned towards the picture's viewer.
        const facing = Math.sign(sign * n[axis]) || 1;
        const lambert = Math.abs(
          (facing * (n[0] * pictureLight[0] + n[1] * pictureLight[1] + n[2] * pictureLight[2])) / length,
        );
        const shade = 0.55 + 0.45 * lambert;
        const i = (ty * atlasWidth + tileX + tx) * 4;
        for (let k = 0; k < 3; k++)
          texels[i + k] = Math.round(255 * (part.paint ? shade : part.colour[k] * shade));
        texels[i + 3] = part.paint ? carCloudAlpha.paint : carCloudAlpha.other;
      }
    // The quad on the face, corners (0,0), (1,0), (1,1), (0,1) in (u, v).
    for (const [cu, cv] of [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]) {
      const p = [0, 0, 0];
      p[axis] = sign > 0 ? box[3 + axis] : box[axis];
      p[u] = cu ? box[3 + u] : box[u];
      p[v] = cv ? box[3 + v] : box[v];
      positions.push(...p);
      uvs.push((tileX + cu * width) / atlasWidth, (cv * height) / atlasHeight);
    }
    const base = 4 * index;
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  });
  return {
    positions: new Float32Array(positions),
    uvs: new Float32Array(uvs),
    indices: new Uint16Array(indices),
    atlas: { width: atlasWidth, height: atlasHeight, texels },
    box,
  };
}
