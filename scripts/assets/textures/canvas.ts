import type { RgbaImage } from '@nvmc/scene';

/** A colour in [0, 1] per channel (sRGB-encoded for colour maps, as PNGs store them). */
export type Rgb = readonly [number, number, number];

/**
 * An image painted texel by texel: `paint(u, v)` at each texel's centre, in [0, 1). Row 0 is v = 0: the
 * client uploads rows as they are, so texture coordinate t is the row over the height (a façade, whose v
 * climbs the wall, looks upside down in an image viewer).
 */
export function paintImage(width: number, height: number, paint: (u: number, v: number) => Rgb): RgbaImage {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = paint((x + 0.5) / width, (y + 0.5) / height);
      const i = (y * width + x) * 4;
      data[i] = toByte(c[0]);
      data[i + 1] = toByte(c[1]);
      data[i + 2] = toByte(c[2]);
      data[i + 3] = 255;
    }
  }
  return { width, height, data };
}

/**
 * A tangent-space normal map from a height field (book 7.8.4 Tangent Space Normal Mapping): the normal of the surface
 * z = strength · height(u, v), from central differences that wrap (so the map tiles like its albedo),
 * encoded as (n + 1) / 2 with +z (blue) out of the surface.
 */
export function normalMapFromHeight(
  width: number,
  height: number,
  heightAt: (u: number, v: number) => number,
  strength: number,
): RgbaImage {
  const h = new Float32Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) h[y * width + x] = heightAt((x + 0.5) / width, (y + 0.5) / height);
  const at = (x: number, y: number) => h[((y + height) % height) * width + ((x + width) % width)];
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const dx = ((at(x + 1, y) - at(x - 1, y)) / 2) * strength;
      const dy = ((at(x, y + 1) - at(x, y - 1)) / 2) * strength;
      const length = Math.hypot(dx, dy, 1);
      const i = (y * width + x) * 4;
      data[i] = toByte((-dx / length + 1) / 2);
      data[i + 1] = toByte((-dy / length + 1) / 2);
      data[i + 2] = toByte((1 / length + 1) / 2);
      data[i + 3] = 255;
    }
  }
  return { width, height, data };
}

/**
 * How a relief map stores its height in the alpha channel: h ∈ [0, 1] (1 the surface, 0 the deepest) as
 * 128 + 127·h. Alpha never drops below 128 because the browser decodes a PNG through a 2D canvas, which
 * keeps colours premultiplied: at a low alpha the normal's bytes would not survive the round trip. The
 * client's shader (texturing.frag.glsl, reliefHeight) undoes the same mapping.
 */
export const reliefAlpha = { base: 128, span: 127 } as const;

/**
 * A relief map (chapter 9, relief mapping): the tangent-space normal map of `heightAt` (normalMapFromHeight,
 * the same texels) with the height itself in alpha (reliefAlpha), `heightAt / maxHeight`, so the
 * shader's ray march and the shading read one texture whose depth and normals cannot disagree.
 */
export function reliefMapFromHeight(
  width: number,
  height: number,
  heightAt: (u: number, v: number) => number,
  strength: number,
  maxHeight: number,
): RgbaImage {
  const image = normalMapFromHeight(width, height, heightAt, strength);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const h = Math.min(1, Math.max(0, heightAt((x + 0.5) / width, (y + 0.5) / height) / maxHeight));
      image.data[(y * width + x) * 4 + 3] = reliefAlpha.base + Math.round(reliefAlpha.span * h);
    }
  return image;
}

export function mixRgb(a: Rgb, b: Rgb, t: number): Rgb {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

export function scaleRgb(a: Rgb, k: number): Rgb {
  return [a[0] * k, a[1] * k, a[2] * k];
}

function toByte(c: number): number {
  return Math.min(255, Math.max(0, Math.round(c * 255)));
}
