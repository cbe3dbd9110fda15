import type { Picture } from '../integrators/render';

/**
 * Linear radiance → 8-bit sRGB bytes (RGBA, rows from the top, what a PNG encoder takes): scaled by
 * 2^exposure, optionally compressed by a gentle Reinhard-style curve 1.25·x/(1 + x/4) (which keeps
 * values ≤ 0.2 nearly unchanged and maps 1 to 1), clamped to 1, then the sRGB transfer curve.
 */
export function toneMapToSrgb(picture: Picture, { exposure = 0, reinhard = true } = {}): Uint8Array {
  const { width, height, pixels } = picture;
  const out = new Uint8Array(width * height * 4);
  const scale = 2 ** exposure;
  for (let i = 0; i < width * height; i++) {
    for (let c = 0; c < 3; c++) {
      let v = pixels[i * 3 + c] * scale;
      if (!(v > 0)) v = 0;
      if (reinhard) v = (1.25 * v) / (1 + 0.25 * v);
      v = Math.min(1, v);
      const s = v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055;
      out[i * 4 + c] = Math.round(s * 255);
    }
    out[i * 4 + 3] = 255;
  }
  return out;
}

/**
 * Portable Float Map: "PF", width and height, −1 (little-endian), then float32 RGB rows from the
 * bottom — linear values, for comparing with other renderers.
 */
export function encodePfm(picture: Picture): Uint8Array {
  const { width, height, pixels } = picture;
  const header = new TextEncoder().encode(`PF\n${width} ${height}\n-1.0\n`);
  const out = new Uint8Array(header.length + width * height * 12);
  out.set(header, 0);
  const view = new DataView(out.buffer, header.length);
  let k = 0;
  for (let y = height - 1; y >= 0; y--) {
    for (let i = y * width * 3; i < (y + 1) * width * 3; i++, k += 4) view.setFloat32(k, pixels[i], true);
  }
  return out;
}
