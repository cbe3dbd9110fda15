import { type Mesh, treeMesh, treeProportions } from '@nvmc/scene';
import type { Picture } from './sprite-pictures';

/**
 * The tree billboard's picture (the book's tree.png, client 9.2) rendered from our own tree mesh
 * (`@nvmc/scene` race/trees.ts) on the CPU: the unit tree seen from the side along −z, orthographic,
 * each texel its material's colour shaded by the nearest triangle's normal, alpha its coverage (4×4
 * samples a texel). The same bytes every time; nothing is fetched.
 */

/** The picture covers x ∈ [−halfWidth, halfWidth], y ∈ [0, 1] of the unit tree. */
export const treePictureHalfWidth = treeProportions.crownRadius;
export const treePictureSize = { width: 64, height: 128 } as const;

/** Which way the picture's light comes from (front, above, a little from the right), for its shading. */
export const pictureLight = [0.35, 0.55, 0.76];

type Project = (x: number, y: number, z: number) => [number, number, number];

/**
 * Rasterises triangles of `mesh` into a width × height grid of samples (`samples`² per cell): for each
 * sample the nearest triangle's index (−1: none), nearest = the largest projected z. Shared by the
 * picture and the test that compares the billboard with the mesh.
 */
export function rasteriseMesh(
  mesh: Mesh,
  project: Project,
  width: number,
  height: number,
  samples = 1,
  out: { triangle: Int32Array; depth: Float32Array } = {
    triangle: new Int32Array(width * height * samples * samples).fill(-1),
    depth: new Float32Array(width * height * samples * samples).fill(Number.NEGATIVE_INFINITY),
  },
  triangleOffset = 0,
): { triangle: Int32Array; depth: Float32Array } {
  const w = width * samples;
  const h = height * samples;
  const p = mesh.positions;
  const projected = Array.from({ length: p.length / 3 }, (_, i) => {
    const [x, y, z] = project(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    return [x * samples, y * samples, z];
  });
  for (let t = 0; t < mesh.indices.length / 3; t++) {
    const [a, b, c] = [0, 1, 2].map((k) => projected[mesh.indices[3 * t + k]]);
    const area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (Math.abs(area) < 1e-12) continue;
    const x0 = Math.max(0, Math.floor(Math.min(a[0], b[0], c[0])));
    const x1 = Math.min(w - 1, Math.ceil(Math.max(a[0], b[0], c[0])));
    const y0 = Math.max(0, Math.floor(Math.min(a[1], b[1], c[1])));
    const y1 = Math.min(h - 1, Math.ceil(Math.max(a[1], b[1], c[1])));
    for (let y = y0; y <= y1; y++)
      for (let x = x0; x <= x1; x++) {
        const [px, py] = [x + 0.5, y + 0.5];
        const wa = ((b[0] - px) * (c[1] - py) - (c[0] - px) * (b[1] - py)) / area;
        const wb = ((c[0] - px) * (a[1] - py) - (a[0] - px) * (c[1] - py)) / area;
        const wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const z = wa * a[2] + wb * b[2] + wc * c[2];
        const i = y * w + x;
        if (z > out.depth[i]) {
          out.depth[i] = z;
          out.triangle[i] = triangleOffset + t;
        }
      }
  }
  return out;
}

/** The unit tree's side view as premultiplied RGBA: trunk and crown in these linear colours, shaded. */
export function treePicture(
  crownColour: readonly number[],
  trunkColour: readonly number[],
  resolution = 8,
): Picture {
  const { trunk, crown } = treeMesh({ resolution });
  const { width, height } = treePictureSize;
  const samples = 4;
  const hw = treePictureHalfWidth;
  // Rows bottom to top: y = 0 at the tree's foot.
  const project: Project = (x, y, z) => [((x + hw) / (2 * hw)) * width, y * height, z];
  const grid = rasteriseMesh(trunk, project, width, height, samples);
  const trunkTriangles = trunk.indices.length / 3;
  rasteriseMesh(crown, project, width, height, samples, grid, trunkTriangles);
  const shadeOf = (triangle: number) => {
    const [mesh, t] = triangle < trunkTriangles ? [trunk, triangle] : [crown, triangle - trunkTriangles];
    // The triangle's mean vertex normal.
    const n = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      const v = mesh.indices[3 * t + k];
      for (let c = 0; c < 3; c++) n[c] += mesh.normals![3 * v + c];
    }
    const length = Math.hypot(n[0], n[1], n[2]) || 1;
    const lambert = Math.max(
      0,
      (n[0] * pictureLight[0] + n[1] * pictureLight[1] + n[2] * pictureLight[2]) / length,
    );
    const colour = triangle < trunkTriangles ? trunkColour : crownColour;
    return colour.map((c) => c * (0.45 + 0.55 * lambert));
  };
  const texels = new Uint8Array(width * height * 4);
  const s2 = samples * samples;
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const sum = [0, 0, 0];
      let covered = 0;
      for (let sy = 0; sy < samples; sy++)
        for (let sx = 0; sx < samples; sx++) {
          const triangle = grid.triangle[(y * samples + sy) * width * samples + x * samples + sx];
          if (triangle < 0) continue;
          covered++;
          const colour = shadeOf(triangle);
          for (let c = 0; c < 3; c++) sum[c] += colour[c];
        }
      const i = (y * width + x) * 4;
      // Premultiplied: the colour summed over the covered samples, divided by all of them.
      for (let c = 0; c < 3; c++) texels[i + c] = Math.round((255 * sum[c]) / s2);
      texels[i + 3] = Math.round((255 * covered) / s2);
    }
  return { width, height, texels };
}
