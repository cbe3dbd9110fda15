import { describe, expect, it } from 'vitest';
import { buildingSurfaces, facadeCount, facadeTile } from '../src/race/building-surfaces';
import { curbsMesh } from '../src/race/curbs';
import { trackMesh } from '../src/race/track';
import { bookExampleRace } from './helpers/races';

// Book chapter 7 (texture coordinates; 7.5, textures on the terrain, street and buildings): what the
// textured client's tiles rely on.
describe('texture coordinates of the race (chapter 7)', () => {
  it('runs the road v along the centreline, continuous across every segment and across the loop seam', () => {
    const race = bookExampleRace();
    const mesh = trackMesh(race);
    const uvs = mesh.uvs as Float32Array;
    const { centerline, length } = race.track;
    const n = centerline.length;
    // Vertices come in left/right pairs, point i of the loop then the first point again at the end.
    expect(uvs.length / 2).toBe(2 * (n + 1));
    for (let i = 0; i < n; i++) {
      const a = centerline[i];
      const b = centerline[(i + 1) % n];
      const step = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      const v0 = uvs[4 * i + 1];
      const v1 = uvs[4 * (i + 1) + 1];
      // Each segment's v grows by its length: no jump, no stretch (the dashes keep their length).
      expect(v1 - v0).toBeCloseTo(step, 3);
      // Left and right of one cross-section share v; u is 0 on the left curb and 1 on the right.
      expect(uvs[4 * i + 3]).toBe(v0);
      expect([uvs[4 * i], uvs[4 * i + 2]]).toEqual([0, 1]);
    }
    expect(uvs[4 * n + 1]).toBeCloseTo(length, 3);
  });

  it('counts a whole even number of kerb stripes round the loop', () => {
    const mesh = curbsMesh(bookExampleRace());
    const uvs = mesh.uvs as Float32Array;
    let maxV = 0;
    for (let i = 1; i < uvs.length; i += 2) maxV = Math.max(maxV, uvs[i]);
    expect(maxV % 2).toBeCloseTo(0, 4);
  });

  it('gives every wall façade-tile uvs: one v per storey up, u per 16 m along, grouped by façade i mod 3', () => {
    const race = bookExampleRace();
    const { facades, roofs } = buildingSurfaces(race);
    expect(facades).toHaveLength(facadeCount);
    const wallsWanted = race.buildings.reduce((sum, b) => sum + b.outline.length, 0);
    const walls = facades.reduce((sum, m) => sum + m.positions.length / 3 / 4, 0);
    expect(walls).toBe(wallsWanted);
    for (const mesh of facades) {
      const p = mesh.positions;
      const uv = mesh.uvs as Float32Array;
      for (let q = 0; q < p.length / 3; q += 4) {
        // Quad a0 b0 b1 a1: its bottom at v = 0, its top at v = h / 3, its width along u = length / 16.
        const width = Math.hypot(p[3 * (q + 1)] - p[3 * q], p[3 * (q + 1) + 2] - p[3 * q + 2]);
        expect(uv[2 * q + 1]).toBe(0);
        expect(uv[2 * (q + 3) + 1]).toBeCloseTo(
          (p[3 * (q + 3) + 1] - p[3 * q + 1]) / facadeTile.storeyHeight,
          5,
        );
        expect(uv[2 * (q + 1)] - uv[2 * q]).toBeCloseTo(width / facadeTile.width, 5);
      }
      expect(mesh.tangents?.length).toBe((p.length / 3) * 4);
    }
    expect(roofs.positions.length).toBeGreaterThan(0);
  });
});
