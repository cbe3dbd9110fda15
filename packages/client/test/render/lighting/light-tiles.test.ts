import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { binLights, lightsOfTile, tileGrid } from '../../../src/render/lighting/light-tiles';

const width = 320;
const height = 160;
const projection = mat4.perspective(mat4.create(), Math.PI / 3, width / height, 0.5, 500);

/** The tile a view-space point falls in. */
function tileOf([x, y, z]: number[]) {
  const p = projection;
  const w = p[3] * x + p[7] * y + p[11] * z + p[15];
  const nx = (p[0] * x + p[4] * y + p[8] * z + p[12]) / w;
  const ny = (p[1] * x + p[5] * y + p[9] * z + p[13]) / w;
  return {
    column: Math.floor((((nx + 1) / 2) * width) / 16),
    row: Math.floor((((ny + 1) / 2) * height) / 16),
  };
}

describe('tiled forward shading: point lights binned per 16×16 screen tile', () => {
  it('cuts the screen into whole tiles, the last ones partly off screen', () => {
    expect(tileGrid(320, 160)).toEqual({ tileSize: 16, columns: 20, rows: 10 });
    expect(tileGrid(330, 161)).toEqual({ tileSize: 16, columns: 21, rows: 11 });
  });

  it('lists a small light in the tile its centre projects to and not in far tiles; none behind the eye', () => {
    // Light 0 ahead and to the left, light 1 ahead and to the right, light 2 behind the eye.
    const lights = new Float32Array([-8, 0, -30, 1, 8, 2, -30, 1, 0, 0, 20, 1]);
    const tiles = binLights(lights, 3, projection, width, height);
    const left = tileOf([-8, 0, -30]);
    const right = tileOf([8, 2, -30]);
    expect(lightsOfTile(tiles, left.column, left.row)).toEqual([0]);
    expect(lightsOfTile(tiles, right.column, right.row)).toEqual([1]);
    expect(lightsOfTile(tiles, 0, 0)).toEqual([]);
    expect(lightsOfTile(tiles, 19, 9)).toEqual([]);
    // A light of range 1 at 30 m covers a few tiles, not the screen.
    expect(tiles.references).toBeGreaterThan(1);
    expect(tiles.references).toBeLessThan(20);
  });

  it('lists a light whose sphere holds the eye in every tile', () => {
    const tiles = binLights(new Float32Array([0, 0, -1, 5]), 1, projection, width, height);
    expect(tiles.references).toBe(200);
    for (const [c, r] of [
      [0, 0],
      [19, 9],
      [10, 5],
    ])
      expect(lightsOfTile(tiles, c, r)).toEqual([0]);
  });

  it('never misses a pixel a light reaches: every screen point within range lists the light', () => {
    const lights = new Float32Array([3, -1, -12, 4]);
    const tiles = binLights(lights, 1, projection, width, height);
    for (let k = 0; k < 200; k++) {
      // Points on the sphere of influence, where the light still (just) reaches.
      const a = k * 2.399;
      const z = 1 - (2 * (k + 0.5)) / 200;
      const r = Math.sqrt(1 - z * z);
      const point = [3 + 3.99 * r * Math.cos(a), -1 + 3.99 * r * Math.sin(a), -12 + 3.99 * z];
      const { column, row } = tileOf(point);
      if (column < 0 || row < 0 || column >= 20 || row >= 10) continue;
      expect(lightsOfTile(tiles, column, row), `tile ${column}, ${row}`).toEqual([0]);
    }
  });
});
