import type { Mesh } from '../mesh';
import type { CarModel, CarPiece } from './car-model';

/**
 * The "car pack": a `CarModel` already read from glTF and fitted to the car's box, as bytes the
 * client turns back into meshes without a glTF reader. The built-in car ships as one (made from its
 * GLB by `npm run assets:car`), so the page's first frame does not wait for gltf-transform's chunk;
 * a `?car=` model still goes through the readers. Layout: the magic `NVCP`, a version, the length of
 * a JSON header (UTF-8, padded to 4 bytes), the header, then the typed arrays it points into, each
 * 4-byte aligned. All numbers little-endian.
 */
const magic = 0x5043564e; // 'NVCP' read as a little-endian uint32
const version = 1;

type ArrayKind = 'f32' | 'u16' | 'u32';
/** Where a typed array lies in the binary part: kind, byte offset, element count. */
type Slice = [ArrayKind, number, number];

interface PackedMesh {
  name?: string;
  positions: Slice;
  normals?: Slice;
  uvs?: Slice;
  tangents?: Slice;
  indices: Slice;
}

interface PackedPiece extends Omit<CarPiece, 'mesh'> {
  mesh: PackedMesh;
}

interface PackedModel extends Omit<CarModel, 'body' | 'wheels'> {
  body: PackedPiece[];
  wheels: (Omit<CarModel['wheels'][number], 'pieces'> & { pieces: PackedPiece[] })[];
}

/** The car model as pack bytes (deterministic: the same model gives the same bytes). */
export function packCarModel(model: CarModel): Uint8Array {
  const chunks: Uint8Array[] = [];
  let offset = 0;
  const put = (array: Float32Array | Uint16Array | Uint32Array): Slice => {
    const kind: ArrayKind =
      array instanceof Float32Array ? 'f32' : array instanceof Uint16Array ? 'u16' : 'u32';
    const bytes = new Uint8Array(array.buffer, array.byteOffset, array.byteLength).slice();
    const slice: Slice = [kind, offset, array.length];
    chunks.push(bytes);
    offset += bytes.length;
    const padding = (4 - (offset % 4)) % 4;
    if (padding) {
      chunks.push(new Uint8Array(padding));
      offset += padding;
    }
    return slice;
  };
  // Wheels that share their pieces share the meshes too: each array is written once.
  const written = new Map<Mesh, PackedMesh>();
  const mesh = (m: Mesh): PackedMesh => {
    let packed = written.get(m);
    if (!packed) {
      packed = meshSlices(m);
      written.set(m, packed);
    }
    return packed;
  };
  const meshSlices = (m: Mesh): PackedMesh => ({
    ...(m.name === undefined ? {} : { name: m.name }),
    positions: put(m.positions),
    ...(m.normals ? { normals: put(m.normals) } : {}),
    ...(m.uvs ? { uvs: put(m.uvs) } : {}),
    ...(m.tangents ? { tangents: put(m.tangents) } : {}),
    indices: put(m.indices),
  });
  const piece = (p: CarPiece): PackedPiece => ({ ...p, mesh: mesh(p.mesh) });
  const header: PackedModel = {
    ...model,
    body: model.body.map(piece),
    // A wheel that shares another's pieces is written without them (they are the same meshes).
    wheels: model.wheels.map((wheel, w) => ({
      ...wheel,
      pieces: wheel.sharesPiecesWith === w ? wheel.pieces.map(piece) : [],
    })),
  };
  let json = new TextEncoder().encode(JSON.stringify(header));
  const jsonPadding = (4 - (json.length % 4)) % 4;
  if (jsonPadding) {
    const padded = new Uint8Array(json.length + jsonPadding).fill(0x20);
    padded.set(json);
    json = padded;
  }
  const out = new Uint8Array(12 + json.length + offset);
  const view = new DataView(out.buffer);
  view.setUint32(0, magic, true);
  view.setUint32(4, version, true);
  view.setUint32(8, json.length, true);
  out.set(json, 12);
  let at = 12 + json.length;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return out;
}

/** A car model from pack bytes; a file that is not a version-1 pack, or is cut short, is an error naming `source`. */
export function unpackCarModel(bytes: Uint8Array, source: string): CarModel {
  const fail = (why: string): never => {
    throw new Error(`car pack: ${source}: ${why}`);
  };
  if (bytes.length < 12) fail(`${bytes.length} bytes is too short for a car pack`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== magic) fail('not a car pack (no NVCP magic)');
  const fileVersion = view.getUint32(4, true);
  if (fileVersion !== version) fail(`version ${fileVersion}, this client reads version ${version}`);
  const jsonLength = view.getUint32(8, true);
  if (12 + jsonLength > bytes.length) fail(`the header runs past the end (${jsonLength} bytes)`);
  let header: PackedModel;
  try {
    header = JSON.parse(new TextDecoder().decode(bytes.subarray(12, 12 + jsonLength)));
  } catch (error) {
    return fail(`the header is not JSON: ${(error as Error).message}`);
  }
  const binaryStart = bytes.byteOffset + 12 + jsonLength;
  const binaryLength = bytes.length - 12 - jsonLength;
  // Copied out once, 4-byte aligned, so every typed array can be a view on it.
  const binary = bytes.buffer.slice(binaryStart, binaryStart + binaryLength);
  const take = ([kind, offset, count]: Slice, what: string) => {
    const size = kind === 'u16' ? 2 : 4;
    if (offset % 4 !== 0 || offset + count * size > binaryLength)
      fail(`${what} lies outside the file (offset ${offset}, ${count} × ${kind})`);
    if (kind === 'f32') return new Float32Array(binary, offset, count);
    return kind === 'u16' ? new Uint16Array(binary, offset, count) : new Uint32Array(binary, offset, count);
  };
  const floats = (slice: Slice, what: string) => {
    const array = take(slice, what);
    if (!(array instanceof Float32Array)) return fail(`${what} is ${slice[0]}, not f32`);
    return array;
  };
  const mesh = (m: PackedMesh, what: string): Mesh => {
    const indices = take(m.indices, `${what}.indices`);
    if (indices instanceof Float32Array) return fail(`${what}.indices are f32`);
    return {
      ...(m.name === undefined ? {} : { name: m.name }),
      positions: floats(m.positions, `${what}.positions`),
      ...(m.normals ? { normals: floats(m.normals, `${what}.normals`) } : {}),
      ...(m.uvs ? { uvs: floats(m.uvs, `${what}.uvs`) } : {}),
      ...(m.tangents ? { tangents: floats(m.tangents, `${what}.tangents`) } : {}),
      indices,
    };
  };
  const piece = (p: PackedPiece, what: string): CarPiece => ({ ...p, mesh: mesh(p.mesh, what) });
  const wheels: CarModel['wheels'] = [];
  header.wheels.forEach((wheel, w) => {
    const shared = wheel.sharesPiecesWith;
    if (shared !== w && !(shared >= 0 && shared < w))
      fail(`wheel "${wheel.name}" shares the pieces of wheel ${shared}, which is not before it`);
    wheels.push({
      ...wheel,
      pieces:
        shared === w
          ? wheel.pieces.map((p) => piece(p, `wheel "${wheel.name}" "${p.key}"`))
          : wheels[shared].pieces,
    });
  });
  return { ...header, body: header.body.map((p) => piece(p, `body "${p.key}"`)), wheels };
}
