import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { cube, quad, unpackCarModel } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import {
  extrudeVolume,
  shadowVolumeMesh,
  signedVolume,
  silhouetteEdges,
} from '../../../src/render/shadows/shadow-volume-mesh';

type V3 = [number, number, number];
const key = (p: readonly number[]) => p.map((x) => x.toFixed(3)).join(' ');
/** An undirected edge as a sorted pair of point keys. */
const edgeKey = ([a, b]: readonly V3[]) => [key(a), key(b)].sort().join(' — ');

describe('shadow volumes: silhouettes and the extruded volume (8.5 Shadow Volumes)', () => {
  it("a cube lit from straight above has its top face's four edges as silhouette", () => {
    const { positions, indices } = cube();
    const edges = silhouetteEdges(positions, indices, [0, 1, 0]).map(edgeKey).sort();
    expect(edges).toEqual(
      [
        [
          [-1, 1, -1],
          [1, 1, -1],
        ],
        [
          [1, 1, -1],
          [1, 1, 1],
        ],
        [
          [1, 1, 1],
          [-1, 1, 1],
        ],
        [
          [-1, 1, 1],
          [-1, 1, -1],
        ],
      ]
        .map((e) => edgeKey(e as V3[]))
        .sort(),
    );
  });

  it('a cube lit from a corner direction has the six-edge hexagon between its lit and unlit halves', () => {
    const { positions, indices } = cube();
    const l = 1 / Math.sqrt(3);
    const edges = silhouetteEdges(positions, indices, [l, l, l]);
    expect(edges).toHaveLength(6);
    // No silhouette edge touches the corner facing the light, nor the one opposite it.
    for (const edge of edges)
      for (const p of edge) {
        expect(key(p)).not.toBe(key([1, 1, 1]));
        expect(key(p)).not.toBe(key([-1, -1, -1]));
      }
    // Each edge, walked in its lit face's winding, turns the same way round the light's axis (a loop).
    for (const [a, b] of edges) {
      const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
      expect(cross[0] + cross[1] + cross[2]).toBeGreaterThan(0);
    }
  });

  it('the cube stretched away from the light is closed: it encloses the swept volume', () => {
    const { positions, indices } = cube();
    const mesh = shadowVolumeMesh(positions, indices);
    expect(mesh.openEdges).toBe(0);
    expect(mesh.doubled).toBe(false);
    // 12 triangles of caps, 18 edges' quads.
    expect(mesh.capIndexCount).toBe(36);
    expect(mesh.indices.length).toBe(36 + 18 * 6);
    // Unmoved, every quad has no area: the volume is the cube's own (8 m³).
    expect(Math.abs(signedVolume(mesh.positions, mesh.indices))).toBeCloseTo(8, 5);
    // Lit from above and stretched 5 m down: the lit top moves from y = 1 to y = −4, below the unlit bottom
    // (y = −1): the volume between them is 2 × 2 × 3 = 12 m³ (of either sign: the count is ±1 inside).
    const moved = extrudeVolume(mesh, [0, 1, 0], 5);
    expect(Math.abs(signedVolume(moved, mesh.indices))).toBeCloseTo(12, 4);
    // Lit from a slant, stretched 10 m: on each ray along the light the volume runs from the cube's unlit
    // side to its lit side moved 10 m, so it is the cube's cross-section seen along l (4·(|lx|+|ly|+|lz|)
    // m²) times 10 m, less the cube (8 m³).
    const l: V3 = [0.6, 0.8, 0];
    const slanted = Math.abs(signedVolume(extrudeVolume(mesh, l, 10), mesh.indices));
    const area = 4 * (0.6 + 0.8);
    expect(slanted).toBeCloseTo(area * 10 - 8, 3);
  });

  it('an open sheet is given a back, and its volume is the sheet swept away from the light', () => {
    const sheet = quad();
    const mesh = shadowVolumeMesh(sheet.positions, sheet.indices);
    expect(mesh.openEdges).toBe(4);
    expect(mesh.doubled).toBe(true);
    // The quad is [-1, 1]² in the xy plane, facing +z: lit along +z and swept 3 m, a 4 × 3 box.
    expect(Math.abs(signedVolume(extrudeVolume(mesh, [0, 0, 1], 3), mesh.indices))).toBeCloseTo(12, 4);
  });

  it("the built-in car's open pieces become closed volumes", () => {
    const car = unpackCarModel(
      new Uint8Array(
        readFileSync(fileURLToPath(new URL('../../../../../assets/cars/nvmc-car.carpack', import.meta.url))),
      ),
      'nvmc-car.carpack',
    );
    const paint = car.body.find((p) => p.material.name === 'paint')!;
    const mesh = shadowVolumeMesh(paint.mesh.positions, paint.mesh.indices);
    expect(mesh.openEdges).toBeGreaterThan(0);
    expect(mesh.doubled).toBe(true);
    // Closed: the stretched volume does not depend on where its (unchanged) interior is measured from.
    const moved = extrudeVolume(mesh, [0.3, 0.9, 0.3].map((x) => x / Math.hypot(0.3, 0.9, 0.3)) as V3, 4);
    const shifted = moved.map((x, i) => x + [7, -3, 5][i % 3]);
    const v = signedVolume(moved, mesh.indices);
    expect(Math.abs(v)).toBeGreaterThan(1);
    expect(signedVolume(shifted, mesh.indices)).toBeCloseTo(v, 2);
  });
});
