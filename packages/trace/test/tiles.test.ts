import { describe, expect, it } from 'vitest';
import { encodePfm } from '../src/image/encode';
import { type Picture, RegionRenderer, renderPicture } from '../src/integrators/render';
import { cutIntoTiles, placeTile, TileQueue } from '../src/parallel/tiles';
import { cornellBox } from '../src/scene/cornell-box';
import { buildTraceScene } from '../src/scene/trace-scene';

const cornell = buildTraceScene(cornellBox());
const pose = cornellBox().cameras?.[0];
if (!pose) throw new Error('the Cornell box has a camera');

describe('tiles', () => {
  it('cover every pixel exactly once, the last row and column narrower', () => {
    const tiles = cutIntoTiles(70, 40, 32);
    expect(tiles.map((t) => [t.x, t.y, t.width, t.height])).toEqual([
      [0, 0, 32, 32],
      [32, 0, 32, 32],
      [64, 0, 6, 32],
      [0, 32, 32, 8],
      [32, 32, 32, 8],
      [64, 32, 6, 8],
    ]);
    expect(tiles.map((t) => t.index)).toEqual([0, 1, 2, 3, 4, 5]);
    const covered = new Uint8Array(70 * 40);
    for (const t of tiles)
      for (let y = t.y; y < t.y + t.height; y++)
        for (let x = t.x; x < t.x + t.width; x++) covered[y * 70 + x]++;
    expect(covered.every((n) => n === 1)).toBe(true);
  });

  it('rejects a size that is not a positive integer', () => {
    expect(() => cutIntoTiles(10, 10, 0)).toThrow(/positive integer tile size, got 0/);
    expect(() => cutIntoTiles(10.5, 10)).toThrow(/positive integer width/);
  });

  it('the queue hands each tile out once, in order, and counts finished ones', () => {
    const queue = new TileQueue(cutIntoTiles(3, 3, 2));
    expect([queue.take()?.index, queue.take()?.index, queue.take()?.index, queue.take()?.index]).toEqual([
      0, 1, 2, 3,
    ]);
    expect(queue.take()).toBeUndefined();
    expect([queue.finish(), queue.finish(), queue.finish()]).toEqual([false, false, false]);
    expect(queue.finish()).toBe(true);
    expect(queue.done).toBe(4);
  });

  it('placeTile refuses pixels of the wrong size or a tile outside the picture', () => {
    const picture: Picture = { width: 4, height: 4, pixels: new Float32Array(48) };
    expect(() =>
      placeTile(picture, { index: 0, x: 0, y: 0, width: 2, height: 2 }, new Float32Array(3)),
    ).toThrow(/tile 0 has 3 floats, expected 12/);
    expect(() =>
      placeTile(picture, { index: 1, x: 3, y: 0, width: 2, height: 2 }, new Float32Array(12)),
    ).toThrow(/tile 1 reaches outside the 4×4 picture/);
  });

  it('tiles rendered in any order and placed give the bytes of the whole picture', () => {
    const options = { width: 19, height: 13, samplesPerPixel: 2, seed: 5 };
    const whole = renderPicture(cornell, pose, options);
    const renderer = new RegionRenderer(cornell, pose, options);
    const tiled: Picture = { width: 19, height: 13, pixels: new Float32Array(19 * 13 * 3) };
    for (const tile of cutIntoTiles(19, 13, 8).reverse()) {
      const pixels = new Float32Array(tile.width * tile.height * 3);
      renderer.render(tile.x, tile.y, tile.width, tile.height, pixels);
      placeTile(tiled, tile, pixels);
    }
    expect(Buffer.from(encodePfm(tiled)).equals(Buffer.from(encodePfm(whole)))).toBe(true);
  });
});
