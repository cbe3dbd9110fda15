import type { Panorama } from './equirect';

/**
 * Reads a Radiance HDR picture (`.hdr`, Greg Ward's RGBE: a shared 8-bit exponent for three 8-bit
 * mantissas, radiance ≈ (m + ½) · 2^(e − 136)), the format of chapter 7's HDR skies
 * (assets/hdri/, made by scripts/assets/make-hdri.ts): the text header, the `-Y height +X width`
 * resolution line, then each scanline flat or in the adaptive run-length form (four channels one after
 * the other, runs of one byte or literal stretches). Throws, naming the file, on anything else.
 */
export function readRadianceHdr(bytes: Uint8Array, name = 'the HDR picture'): Panorama {
  const fail = (why: string): never => {
    throw new Error(`hdr: ${name}: ${why}`);
  };
  let p = 0;
  const line = (): string => {
    const start = p;
    while (p < bytes.length && bytes[p] !== 0x0a) p++;
    if (p >= bytes.length) fail('the header ends before the resolution line');
    const text = String.fromCharCode(...bytes.subarray(start, p));
    p++;
    return text;
  };
  const magic = line();
  if (magic !== '#?RADIANCE' && magic !== '#?RGBE')
    fail(`not a Radiance file (it starts "${magic.slice(0, 16)}")`);
  for (let header = line(); header !== ''; header = line())
    if (header.startsWith('FORMAT=') && header !== 'FORMAT=32-bit_rle_rgbe')
      fail(`format ${header.slice(7)} is not 32-bit_rle_rgbe`);
  const resolution = /^-Y (\d+) \+X (\d+)$/.exec(line());
  if (!resolution) fail('only the "-Y height +X width" orientation is read');
  const height = Number(resolution![1]);
  const width = Number(resolution![2]);
  if (width < 1 || height < 1) fail(`its size ${width}×${height} is empty`);
  const rgb = new Float32Array(width * height * 3);
  const scanline = new Uint8Array(width * 4);
  for (let row = 0; row < height; row++) {
    if (p + 4 > bytes.length) fail(`it ends at scanline ${row} of ${height}`);
    const runLength =
      width >= 8 && width < 32768 && bytes[p] === 2 && bytes[p + 1] === 2 && !(bytes[p + 2] & 0x80);
    if (runLength) {
      if (((bytes[p + 2] << 8) | bytes[p + 3]) !== width) fail(`scanline ${row} is not ${width} wide`);
      p += 4;
      for (let channel = 0; channel < 4; channel++) {
        let x = 0;
        while (x < width) {
          if (p >= bytes.length) fail(`it ends inside scanline ${row}`);
          let count = bytes[p++];
          if (count > 128) {
            count -= 128;
            if (x + count > width) fail(`a run overflows scanline ${row}`);
            const value = bytes[p++];
            for (let k = 0; k < count; k++) scanline[x++ * 4 + channel] = value;
          } else {
            if (count === 0 || x + count > width || p + count > bytes.length)
              fail(`a bad literal stretch in scanline ${row}`);
            for (let k = 0; k < count; k++) scanline[x++ * 4 + channel] = bytes[p++];
          }
        }
      }
    } else {
      if (p + width * 4 > bytes.length) fail(`it ends inside scanline ${row}`);
      scanline.set(bytes.subarray(p, p + width * 4));
      p += width * 4;
    }
    for (let x = 0; x < width; x++) {
      const e = scanline[x * 4 + 3];
      const f = e === 0 ? 0 : 2 ** (e - 136);
      const o = (row * width + x) * 3;
      for (let c = 0; c < 3; c++) rgb[o + c] = e === 0 ? 0 : (scanline[x * 4 + c] + 0.5) * f;
    }
  }
  return { width, height, rgb };
}
