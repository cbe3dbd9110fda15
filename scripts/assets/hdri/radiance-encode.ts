/**
 * Writes a Radiance HDR picture (RGBE, the run-length scanlines), the inverse of the client's
 * `readRadianceHdr` (packages/client/src/render/sky/radiance-hdr.ts). `rgb` is width × height × 3
 * linear floats, row 0 at the top. The same floats always give the same bytes.
 */
export function writeRadianceHdr(width: number, height: number, rgb: Float32Array): Uint8Array {
  if (width < 8 || width >= 32768)
    throw new Error(`hdr: run-length scanlines need 8 ≤ width < 32768, got ${width}`);
  if (rgb.length !== width * height * 3)
    throw new Error(`hdr: ${width}×${height} takes ${width * height * 3} floats, got ${rgb.length}`);
  const header = `#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${height} +X ${width}\n`;
  const out: number[] = Array.from(header, (c) => c.charCodeAt(0));
  const channel = new Uint8Array(width);
  const rgbe = new Uint8Array(width * 4);
  for (let row = 0; row < height; row++) {
    for (let x = 0; x < width; x++) {
      const o = (row * width + x) * 3;
      rgbe.set(toRgbe(rgb[o], rgb[o + 1], rgb[o + 2]), x * 4);
    }
    out.push(2, 2, width >> 8, width & 0xff);
    for (let c = 0; c < 4; c++) {
      for (let x = 0; x < width; x++) channel[x] = rgbe[x * 4 + c];
      encodeChannel(channel, out);
    }
  }
  return Uint8Array.from(out);
}

/** One texel as RGBE: the mantissas share the largest component's power of two. */
export function toRgbe(r: number, g: number, b: number): [number, number, number, number] {
  const v = Math.max(r, g, b);
  if (!(v > 1e-32)) return [0, 0, 0, 0];
  const e = Math.ceil(Math.log2(v + v * 2 ** -9));
  const scale = 2 ** (8 - e);
  const m = (x: number) => Math.max(0, Math.min(255, Math.floor(x * scale)));
  return [m(r), m(g), m(b), e + 128];
}

/** One channel of a scanline: runs of 4 or more equal bytes as (128 + n, byte), the rest as literals. */
function encodeChannel(bytes: Uint8Array, out: number[]): void {
  let x = 0;
  while (x < bytes.length) {
    // Where the next run of at least 4 starts (or the end).
    let runStart = x;
    let runLength = 0;
    while (runStart < bytes.length) {
      runLength = 1;
      while (
        runStart + runLength < bytes.length &&
        runLength < 127 &&
        bytes[runStart + runLength] === bytes[runStart]
      )
        runLength++;
      if (runLength >= 4) break;
      runStart += runLength;
    }
    if (runStart >= bytes.length) runLength = 0;
    // The literals before it, at most 128 at a time.
    while (x < runStart) {
      const count = Math.min(128, runStart - x);
      out.push(count);
      for (let k = 0; k < count; k++) out.push(bytes[x + k]);
      x += count;
    }
    if (runLength >= 4) {
      out.push(128 + runLength, bytes[runStart]);
      x = runStart + runLength;
    }
  }
}
