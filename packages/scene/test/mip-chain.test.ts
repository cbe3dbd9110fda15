import { describe, expect, it } from 'vitest';
import {
  downsample,
  mipAtlasLayout,
  mipBaseSize,
  mipChain,
  mipLevelSizes,
  packMipChain,
  type RgbaImage,
} from '../src/textures/mip-chain';

function image(width: number, height: number, texel: (x: number, y: number) => number[]): RgbaImage {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) data.set(texel(x, y), (y * width + x) * 4);
  return { width, height, data };
}

describe('mip chains (book 7.3.2 Minification with Mipmapping)', () => {
  it('halves each side down to 1×1: log2(max side) + 1 levels', () => {
    expect(mipLevelSizes(256, 64).map((s) => `${s.width}x${s.height}`)).toEqual([
      '256x64',
      '128x32',
      '64x16',
      '32x8',
      '16x4',
      '8x2',
      '4x1',
      '2x1',
      '1x1',
    ]);
    expect(mipLevelSizes(1, 1)).toHaveLength(1);
    expect(mipLevelSizes(512, 512)).toHaveLength(10);
    expect(() => mipLevelSizes(100, 64)).toThrow(/power-of-two/);
  });

  it("makes each level the 2×2 box average of the one above (exact for 'linear' data)", () => {
    const base = image(4, 2, (x, y) => [x * 40, y * 100, (x + y) * 10, 255]);
    const next = downsample(base, 'linear');
    expect([next.width, next.height]).toEqual([2, 1]);
    // Texel (0, 0) averages (0,0), (1,0), (0,1), (1,1).
    expect(Array.from(next.data.subarray(0, 4))).toEqual([20, 50, 10, 255]);
    expect(Array.from(next.data.subarray(4, 8))).toEqual([100, 50, 30, 255]);
  });

  it('averages sRGB colours in linear light: black and white make 188, not 128', () => {
    const checker = image(2, 2, (x, y) => ((x + y) % 2 ? [255, 255, 255, 255] : [0, 0, 0, 255]));
    expect(downsample(checker, 'srgb').data[0]).toBe(188);
    expect(downsample(checker, 'linear').data[0]).toBe(128);
  });

  it('renormalises averaged normals', () => {
    // Two normals tilted ±45° about y average to straight up, length 1 (not cos 45°).
    const tilted = image(2, 1, (x) => (x === 0 ? [218, 128, 218, 255] : [37, 128, 218, 255]));
    const n = downsample(tilted, 'normal').data;
    expect(n[2]).toBeGreaterThanOrEqual(254);
  });

  it('packs the chain level 0 left, the rest in a column right of it, and finds level 0 back from the size', () => {
    const layout = mipAtlasLayout(8, 4);
    expect([layout.width, layout.height]).toEqual([12, 4]);
    expect(layout.rects.map((r) => [r.x, r.y, r.width, r.height])).toEqual([
      [0, 0, 8, 4],
      [8, 0, 4, 2],
      [8, 2, 2, 1],
      [8, 3, 1, 1],
    ]);
    for (const [w, h] of [
      [256, 256],
      [256, 64],
      [32, 32],
      [2, 1],
      [1, 2],
    ])
      expect(mipBaseSize(mipAtlasLayout(w, h).width, mipAtlasLayout(w, h).height)).toEqual({
        width: w,
        height: h,
      });
    const chain = mipChain(
      image(8, 4, () => [9, 9, 9, 255]),
      'linear',
    );
    const packed = packMipChain(chain);
    // The 1×1 level's texel sits at (8, 3).
    expect(packed.data[(3 * 12 + 8) * 4]).toBe(9);
    expect(packed.data[(3 * 12 + 11) * 4 + 3]).toBe(0);
  });
});
