/**
 * Mip chains of RGBA8 images, pre-filtered offline (book 7.3.2 Minification with Mipmapping, Figure 7.6 —
 * each level the 2×2 box average of the one above), and their packing into one image so a texture's
 * whole chain is one file: level 0 on the left, every smaller level stacked in a column to its right.
 * Shared by the asset script (scripts/assets/make-textures.ts), which builds and packs, and the client,
 * which unpacks each level into its texture.
 */

/** An RGBA8 image, rows top to bottom. */
export interface RgbaImage {
  width: number;
  height: number;
  data: Uint8Array;
}

/** How a texture's texels average: colours in linear light (sRGB-encoded), data linearly, or as unit normals. */
export type TexelKind = 'srgb' | 'linear' | 'normal';

/** Where one level lies in a packed chain. */
export interface MipRect {
  level: number;
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The sizes of every level down to 1×1 (each side halved, never below 1). */
export function mipLevelSizes(width: number, height: number): { width: number; height: number }[] {
  checkPowerOfTwo(width, height);
  const sizes = [{ width, height }];
  while (width > 1 || height > 1) {
    width = Math.max(1, width >> 1);
    height = Math.max(1, height >> 1);
    sizes.push({ width, height });
  }
  return sizes;
}

/**
 * The packed chain's layout for a level-0 size: level 0 at (0, 0), level k ≥ 1 at x = width, below the
 * levels 1…k−1; the image is 1.5 × width wide (1 + the widest level-1 column) and height high.
 */
export function mipAtlasLayout(
  width: number,
  height: number,
): { width: number; height: number; rects: MipRect[] } {
  const sizes = mipLevelSizes(width, height);
  const rects: MipRect[] = [{ level: 0, x: 0, y: 0, width, height }];
  let y = 0;
  for (let level = 1; level < sizes.length; level++) {
    rects.push({ level, x: width, y, ...sizes[level] });
    y += sizes[level].height;
  }
  const columnWidth = sizes.length > 1 ? sizes[1].width : 0;
  return { width: width + columnWidth, height: Math.max(height, y), rects };
}

/** One level half the size of `image` (a side of 1 stays 1), each texel the average of the 2×2 (or 2×1) below. */
export function downsample(image: RgbaImage, kind: TexelKind): RgbaImage {
  const width = Math.max(1, image.width >> 1);
  const height = Math.max(1, image.height >> 1);
  const sx = image.width > 1 ? 2 : 1;
  const sy = image.height > 1 ? 2 : 1;
  const out = new Uint8Array(width * height * 4);
  const sum = [0, 0, 0, 0];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      sum.fill(0);
      for (let dy = 0; dy < sy; dy++) {
        for (let dx = 0; dx < sx; dx++) {
          const i = ((y * sy + dy) * image.width + (x * sx + dx)) * 4;
          for (let c = 0; c < 4; c++) sum[c] += decode(image.data[i + c], c, kind);
        }
      }
      const n = sx * sy;
      const o = (y * width + x) * 4;
      if (kind === 'normal') {
        // The average of unit normals is shorter than 1 where they disagree: renormalised, so a
        // minified normal map still holds unit normals.
        const length = Math.hypot(sum[0], sum[1], sum[2]) || 1;
        for (let c = 0; c < 3; c++) out[o + c] = encode(sum[c] / length, c, kind);
        out[o + 3] = Math.round(sum[3] / n);
      } else for (let c = 0; c < 4; c++) out[o + c] = encode(sum[c] / n, c, kind);
    }
  }
  return { width, height, data: out };
}

/** Every level of `image`'s chain, level 0 first. */
export function mipChain(image: RgbaImage, kind: TexelKind): RgbaImage[] {
  const chain = [image];
  mipLevelSizes(image.width, image.height); // checks the size
  while (chain[chain.length - 1].width > 1 || chain[chain.length - 1].height > 1)
    chain.push(downsample(chain[chain.length - 1], kind));
  return chain;
}

/** The chain packed into one image (`mipAtlasLayout`); texels outside every level are transparent black. */
export function packMipChain(chain: readonly RgbaImage[]): RgbaImage {
  const layout = mipAtlasLayout(chain[0].width, chain[0].height);
  if (chain.length !== layout.rects.length)
    throw new Error(
      `scene: packMipChain: ${chain.length} levels given, a ${chain[0].width}×${chain[0].height} chain has ${layout.rects.length}`,
    );
  const data = new Uint8Array(layout.width * layout.height * 4);
  layout.rects.forEach((rect, level) => {
    const image = chain[level];
    if (image.width !== rect.width || image.height !== rect.height)
      throw new Error(
        `scene: packMipChain: level ${level} is ${image.width}×${image.height}, expected ${rect.width}×${rect.height}`,
      );
    for (let y = 0; y < rect.height; y++)
      data.set(
        image.data.subarray(y * rect.width * 4, (y + 1) * rect.width * 4),
        ((rect.y + y) * layout.width + rect.x) * 4,
      );
  });
  return { width: layout.width, height: layout.height, data };
}

/**
 * Level 0's size of a packed chain from the packed image's size: 1.5 w wide (w + 1 for w = 1), and h high
 * or, for a wide texture whose column of small levels overflows h, a little higher.
 */
export function mipBaseSize(packedWidth: number, packedHeight: number): { width: number; height: number } {
  const width = packedWidth <= 2 ? 1 : Math.round((packedWidth * 2) / 3);
  for (let height = 1; height <= packedHeight; height *= 2) {
    const layout = mipAtlasLayout(width, height);
    if (layout.width === packedWidth && layout.height === packedHeight) return { width, height };
  }
  throw new Error(`scene: a packed mip chain cannot be ${packedWidth}×${packedHeight}`);
}

function checkPowerOfTwo(width: number, height: number): void {
  const ok = (n: number) => Number.isInteger(n) && n >= 1 && (n & (n - 1)) === 0;
  if (!ok(width) || !ok(height))
    throw new Error(`scene: a mip chain needs power-of-two sides, got ${width}×${height}`);
}

function decode(byte: number, channel: number, kind: TexelKind): number {
  if (channel === 3 || kind === 'linear') return byte;
  if (kind === 'normal') return byte / 127.5 - 1;
  const c = byte / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

function encode(value: number, channel: number, kind: TexelKind): number {
  if (channel === 3 || kind === 'linear') return clampByte(value);
  if (kind === 'normal') return clampByte((value + 1) * 127.5);
  const c = value <= 0.0031308 ? value * 12.92 : 1.055 * value ** (1 / 2.4) - 0.055;
  return clampByte(c * 255);
}

function clampByte(v: number): number {
  return Math.min(255, Math.max(0, Math.round(v)));
}
