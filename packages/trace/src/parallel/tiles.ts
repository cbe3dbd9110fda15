import type { Picture } from '../integrators/render';

/**
 * The tiles a picture is cut into for rendering on several threads (issue 17, Parallel), and the
 * queue that hands them out. Pure: the thread host (Node's worker_threads in packages/cli, Web
 * Workers in the browser) only moves tiles and pixels. Tiles are handed out one at a time as threads
 * ask for them, not split up front: a tile of sky costs a fraction of a tile of the car's glass, so
 * a fixed split would leave threads idle while one finishes the expensive part.
 */

/** A rectangle of the picture, in pixels, rows from the top; `index` is its place in reading order. */
export interface Tile {
  index: number;
  x: number;
  y: number;
  width: number;
  height: number;
}

export const defaultTileSize = 32;

/** The picture cut into size × size tiles in reading order (the last row and column narrower). */
export function cutIntoTiles(width: number, height: number, size = defaultTileSize): Tile[] {
  for (const [name, value] of [
    ['width', width],
    ['height', height],
    ['tile size', size],
  ] as const)
    if (!(Number.isInteger(value) && value > 0))
      throw new Error(`trace: tiles need a positive integer ${name}, got ${value}`);
  const tiles: Tile[] = [];
  for (let y = 0; y < height; y += size)
    for (let x = 0; x < width; x += size)
      tiles.push({
        index: tiles.length,
        x,
        y,
        width: Math.min(size, width - x),
        height: Math.min(size, height - y),
      });
  return tiles;
}

/** Hands out tiles in order, each once, to whichever thread asks next. */
export class TileQueue {
  private nextIndex = 0;
  private finished = 0;

  constructor(readonly tiles: readonly Tile[]) {}

  /** The next tile nobody has yet, or undefined when all are handed out. */
  take(): Tile | undefined {
    return this.tiles[this.nextIndex++];
  }

  /** Counts a finished tile; true when it was the last. */
  finish(): boolean {
    this.finished++;
    return this.finished === this.tiles.length;
  }

  get done(): number {
    return this.finished;
  }
}

/** Copies a tile's pixels (3 floats a pixel, rows of tile.width) into their place in the picture. */
export function placeTile(picture: Picture, tile: Tile, pixels: Float32Array): void {
  if (pixels.length !== tile.width * tile.height * 3)
    throw new Error(
      `trace: tile ${tile.index} has ${pixels.length} floats, expected ${tile.width * tile.height * 3}`,
    );
  if (tile.x + tile.width > picture.width || tile.y + tile.height > picture.height)
    throw new Error(
      `trace: tile ${tile.index} reaches outside the ${picture.width}×${picture.height} picture`,
    );
  for (let row = 0; row < tile.height; row++) {
    const from = row * tile.width * 3;
    picture.pixels.set(
      pixels.subarray(from, from + tile.width * 3),
      ((tile.y + row) * picture.width + tile.x) * 3,
    );
  }
}
