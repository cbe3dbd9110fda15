/**
 * The table of linearly transformed cosines (Heitz, Dupuy, Hill and Neubelt 2016, "Real-Time
 * Polygonal-Light Shading with Linearly Transformed Cosines") fitted to our Cook–Torrance lobe by
 * `scripts/assets/make-ltc-table.ts` (ltc-fit.ts) and stored in `assets/ltc/cook-torrance.ltc`.
 *
 * A cell for roughness u = i/(size−1) and view angle v = j/(size−1) = √(1 − cos θ_v) holds 8 floats,
 * two RGBA texels side by side in a texture 2·size wide (row j, columns 2i and 2i + 1):
 *   a, b, c, d   the inverse transform M⁻¹ = [[a, 0, b], [0, 1, 0], [c, 0, d]] in the frame where the
 *                normal is +z and the eye lies in the xz plane (x towards it), scaled so M⁻¹₁₁ = 1;
 *   n, f, 0, 0   the lobe's integral ∫ f_r cos θ dω with Fresnel 1 (n) and with Fresnel (1 − V·H)⁵ (f),
 *                so that with Schlick's F = F0 + (1 − F0)(1 − V·H)⁵ the lobe holds F0 · (n − f) + f.
 *
 * The file: the 4 bytes "NLTC", then little-endian uint32 version (1) and size, 4 bytes of zero, then the
 * cells' floats (float32, little-endian) row by row.
 */

export const ltcTableVersion = 1;
export const ltcFloatsPerCell = 8;
const headerBytes = 16;

export interface LtcTable {
  size: number;
  /** size · size cells of `ltcFloatsPerCell` floats, row j (view angle) after row. */
  data: Float32Array;
}

/** The smallest view cosine the table holds (its last row): grazing views reuse it. */
export const ltcMinimumCosine = 0.02;

/** The table's coordinates of a roughness and a view cosine, 0 … 1 each. */
export function ltcCoordinates(roughness: number, cosTheta: number): [number, number] {
  const c = Math.min(1, Math.max(ltcMinimumCosine, cosTheta));
  return [Math.min(1, Math.max(0, roughness)), Math.sqrt(1 - c)];
}

/** The view cosine of row j (the fit's: the inverse of `ltcCoordinates`). */
export function ltcRowCosine(j: number, size: number): number {
  const v = j / (size - 1);
  return Math.max(ltcMinimumCosine, 1 - v * v);
}

export function encodeLtcTable(table: LtcTable): Uint8Array {
  const floats = table.size * table.size * ltcFloatsPerCell;
  if (table.data.length !== floats)
    throw new Error(`ltc: a ${table.size}² table has ${floats} floats, not ${table.data.length}`);
  const bytes = new Uint8Array(headerBytes + floats * 4);
  const view = new DataView(bytes.buffer);
  bytes.set([0x4e, 0x4c, 0x54, 0x43]);
  view.setUint32(4, ltcTableVersion, true);
  view.setUint32(8, table.size, true);
  for (let k = 0; k < floats; k++) view.setFloat32(headerBytes + 4 * k, table.data[k], true);
  return bytes;
}

/** Reads a table file; a wrong magic, version, size or length is an error naming `where`. */
export function decodeLtcTable(bytes: Uint8Array, where: string): LtcTable {
  if (bytes.length < headerBytes) throw new Error(`ltc: ${where}: ${bytes.length} bytes, not a table`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = String.fromCharCode(bytes[0], bytes[1], bytes[2], bytes[3]);
  if (magic !== 'NLTC') throw new Error(`ltc: ${where}: starts with ${JSON.stringify(magic)}, not "NLTC"`);
  const version = view.getUint32(4, true);
  if (version !== ltcTableVersion)
    throw new Error(`ltc: ${where}: version ${version}, this reader knows ${ltcTableVersion}`);
  const size = view.getUint32(8, true);
  const floats = size * size * ltcFloatsPerCell;
  if (size < 2 || size > 256 || bytes.length !== headerBytes + floats * 4)
    throw new Error(
      `ltc: ${where}: a ${size}² table should be ${headerBytes + floats * 4} bytes, not ${bytes.length}`,
    );
  const data = new Float32Array(floats);
  for (let k = 0; k < floats; k++) data[k] = view.getFloat32(headerBytes + 4 * k, true);
  return { size, data };
}

/**
 * The cell values at a roughness and view cosine, bilinear between the cells' centres (what the shader
 * does with texelFetch: float textures need not be filterable).
 */
export function ltcLookup(table: LtcTable, roughness: number, cosTheta: number): Float32Array {
  const [u, v] = ltcCoordinates(roughness, cosTheta);
  const n = table.size - 1;
  const x = u * n;
  const y = v * n;
  const i0 = Math.min(n - 1, Math.floor(x));
  const j0 = Math.min(n - 1, Math.floor(y));
  const fx = x - i0;
  const fy = y - j0;
  const out = new Float32Array(ltcFloatsPerCell);
  const cell = (i: number, j: number) => (j * table.size + i) * ltcFloatsPerCell;
  for (let k = 0; k < ltcFloatsPerCell; k++) {
    const top = table.data[cell(i0, j0) + k] * (1 - fx) + table.data[cell(i0 + 1, j0) + k] * fx;
    const bottom = table.data[cell(i0, j0 + 1) + k] * (1 - fx) + table.data[cell(i0 + 1, j0 + 1) + k] * fx;
    out[k] = top * (1 - fy) + bottom * fy;
  }
  return out;
}
