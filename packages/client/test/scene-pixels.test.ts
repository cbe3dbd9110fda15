import { describe, expect, it } from 'vitest';
import { scenePixelsOf } from '../src/test-hook';

describe('scenePixelsOf (window.nvmc.readScenePixels)', () => {
  // A 3 × 2 image whose pixel (x, y) holds (x, y, 10x + y, 1), top row first.
  const width = 3;
  const height = 2;
  const data = new Float32Array(width * height * 4);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) data.set([x, y, 10 * x + y, 1], (y * width + x) * 4);
  const image = { width, height, data };

  it('picks each pixel by (x, y) from the top, in the order asked', () => {
    expect(
      scenePixelsOf(image, [
        { x: 2, y: 1 },
        { x: 0, y: 0 },
        { x: 1, y: 1 },
      ]),
    ).toEqual([
      [2, 1, 21, 1],
      [0, 0, 0, 1],
      [1, 1, 11, 1],
    ]);
  });

  it('names a pixel outside the image, or one that is not whole', () => {
    expect(() => scenePixelsOf(image, [{ x: 3, y: 0 }])).toThrow(
      'client: readScenePixels: (3, 0) is outside the 3×2 scene',
    );
    expect(() => scenePixelsOf(image, [{ x: 0.5, y: 0 }])).toThrow('(0.5, 0) is outside');
  });
});
