/**
 * Tiled forward shading (not in the book; the book's client 6.1 loops over every light in every fragment
 * and invites the learner to watch the frame rate fall as lights are added): the screen is cut into
 * square tiles and each point light is listed in the tiles its sphere of influence covers, so a pixel
 * loops only over its own tile's lights. The lists travel to the shader as one float texture.
 *
 * Layout of `data` (one float per texel, rows of `tileTextureWidth`): texel t < tileCount holds where
 * tile t's list starts; a list is its length followed by that many light indices.
 */

// Scratch arrays reused from frame to frame (binning allocates nothing once they are large enough).
let rectangles = new Int32Array(0);
let counts = new Int32Array(0);
let cursors = new Int32Array(0);

/** Texels per row of the light and tile textures (every WebGL2 implementation allows 2048). */
export const tileTextureWidth = 1024;

export interface TileGrid {
  /** Pixels per tile side. */
  tileSize: number;
  columns: number;
  rows: number;
}

export interface LightTiles extends TileGrid {
  data: Float32Array;
  /** How many floats of `data` are used. */
  length: number;
  /** Light references over all tiles (for the figures: average lights per tile = references / tiles). */
  references: number;
}

export function tileGrid(width: number, height: number, tileSize = 16): TileGrid {
  if (!(width > 0 && height > 0)) throw new Error(`lighting: tile grid of a ${width}×${height} screen`);
  return { tileSize, columns: Math.ceil(width / tileSize), rows: Math.ceil(height / tileSize) };
}

/**
 * The tiles each light (view-space centre and range, 4 floats per light: x, y, z, range) may light,
 * from the screen rectangle its bounding box projects to under `projection` (column-major). A light whose
 * box crosses the eye's plane covers every tile; one wholly behind the eye, or off screen, none.
 * Conservative: a tile may list a light that lights none of its pixels, never the reverse.
 */
export function binLights(
  lights: Float32Array,
  count: number,
  projection: ArrayLike<number>,
  width: number,
  height: number,
  tileSize = 16,
  out: Float32Array | null = null,
): LightTiles {
  const grid = tileGrid(width, height, tileSize);
  const tileCount = grid.columns * grid.rows;
  // Two passes without allocating per tile: each light's tile rectangle and the count per tile, then
  // the lists laid out one after the other and filled.
  if (rectangles.length < count * 4) rectangles = new Int32Array(count * 8);
  if (counts.length < tileCount) counts = new Int32Array(tileCount * 2);
  if (cursors.length < tileCount) cursors = new Int32Array(tileCount * 2);
  counts.fill(0, 0, tileCount);
  const p = projection;
  let references = 0;
  for (let i = 0; i < count; i++) {
    rectangles[i * 4] = -1;
    const cx = lights[i * 4];
    const cy = lights[i * 4 + 1];
    const cz = lights[i * 4 + 2];
    const r = lights[i * 4 + 3];
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    let behind = 0;
    for (let k = 0; k < 8; k++) {
      const x = cx + (k & 1 ? r : -r);
      const y = cy + (k & 2 ? r : -r);
      const z = cz + (k & 4 ? r : -r);
      const w = p[3] * x + p[7] * y + p[11] * z + p[15];
      if (w <= 1e-6) {
        behind++;
        continue;
      }
      const nx = (p[0] * x + p[4] * y + p[8] * z + p[12]) / w;
      const ny = (p[1] * x + p[5] * y + p[9] * z + p[13]) / w;
      if (nx < minX) minX = nx;
      if (nx > maxX) maxX = nx;
      if (ny < minY) minY = ny;
      if (ny > maxY) maxY = ny;
    }
    if (behind === 8) continue;
    if (behind > 0) [minX, minY, maxX, maxY] = [-1, -1, 1, 1];
    if (maxX < -1 || minX > 1 || maxY < -1 || minY > 1) continue;
    // NDC to tiles: x from the left, y from the bottom (gl_FragCoord's origin).
    const c0 = Math.max(0, Math.floor((((minX + 1) / 2) * width) / tileSize));
    const c1 = Math.min(grid.columns - 1, Math.floor((((maxX + 1) / 2) * width) / tileSize));
    const r0 = Math.max(0, Math.floor((((minY + 1) / 2) * height) / tileSize));
    const r1 = Math.min(grid.rows - 1, Math.floor((((maxY + 1) / 2) * height) / tileSize));
    rectangles.set([c0, c1, r0, r1], i * 4);
    for (let row = r0; row <= r1; row++)
      for (let column = c0; column <= c1; column++) counts[row * grid.columns + column]++;
    references += (c1 - c0 + 1) * (r1 - r0 + 1);
  }
  const length = tileCount + tileCount + references;
  const size = Math.ceil(length / tileTextureWidth) * tileTextureWidth;
  const data = out && out.length >= size ? out : new Float32Array(size);
  let at = tileCount;
  for (let t = 0; t < tileCount; t++) {
    data[t] = at;
    data[at] = counts[t];
    cursors[t] = at + 1;
    at += 1 + counts[t];
  }
  for (let i = 0; i < count; i++) {
    const c0 = rectangles[i * 4];
    if (c0 < 0) continue;
    const [c1, r0, r1] = [rectangles[i * 4 + 1], rectangles[i * 4 + 2], rectangles[i * 4 + 3]];
    for (let row = r0; row <= r1; row++)
      for (let column = c0; column <= c1; column++) data[cursors[row * grid.columns + column]++] = i;
  }
  return { ...grid, data, length, references };
}

/** The lights tile (column, row) lists, read back from `binLights`'s layout (tests, the inspector). */
export function lightsOfTile(tiles: LightTiles, column: number, row: number): number[] {
  const start = tiles.data[row * tiles.columns + column];
  const count = tiles.data[start];
  return Array.from(tiles.data.subarray(start + 1, start + 1 + count));
}
