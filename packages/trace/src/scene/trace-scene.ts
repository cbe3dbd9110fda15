import type { Mesh } from '@nvmc/scene';
import type { Accelerator, AcceleratorKind } from '../accel/accelerator';
import { buildAccelerator } from '../accel/build-accelerator';
import { type TriangleSet, triangleSet } from '../accel/triangle-set';
import type { PointLight, Sky, SunLight } from './lights';
import { isEmissive, type Material } from './materials';

/** Where a picture is taken from: eye, point looked at, up, vertical field of view (radians). */
export interface CameraPose {
  name: string;
  eye: [number, number, number];
  target: [number, number, number];
  up: [number, number, number];
  fovY: number;
}

/** The scene as the integrators read it. Build one with `buildTraceScene`. */
export interface TraceScene {
  triangles: TriangleSet;
  accelerator: Accelerator;
  /** Per triangle: 9 numbers (a unit normal per vertex), or NaN in the first when the mesh had none. */
  vertexNormals: Float64Array;
  /** Per triangle: unit geometric normal (v1 − v0) × (v2 − v0), and its area. */
  faceNormals: Float64Array;
  areas: Float64Array;
  /** Per triangle: index into `materials`. */
  materialOf: Uint16Array;
  materials: Material[];
  /** Emissive triangles and their cumulative area, for picking one in proportion to area · power. */
  emitters: Int32Array;
  emitterCdf: Float64Array;
  emitterTotal: number;
  sun: SunLight | null;
  sky: Sky | null;
  lamps: PointLight[];
  cameras: CameraPose[];
  /** Diagonal of the scene box (sets ray offsets and the lamps' fall-off clamp). */
  size: number;
}

/** One mesh of the scene and the material it is made of. */
export interface SceneObject {
  mesh: Mesh;
  material: number;
}

export interface SceneDescription {
  objects: SceneObject[];
  materials: Material[];
  sun?: SunLight | null;
  sky?: Sky | null;
  lamps?: PointLight[];
  cameras?: CameraPose[];
}

/** Flattens the objects into one triangle set and builds the accelerator over it. */
export function buildTraceScene(
  description: SceneDescription,
  accelerator: AcceleratorKind = 'bvh',
): TraceScene {
  const { objects, materials } = description;
  objects.forEach((o, i) => {
    if (!(o.material >= 0 && o.material < materials.length))
      throw new Error(
        `trace: scene object ${i}${o.mesh.name ? ` "${o.mesh.name}"` : ''}: material ${o.material} does not exist`,
      );
  });
  const triangles = triangleSet(objects.map((o) => o.mesh));
  const n = triangles.count;
  const materialOf = new Uint16Array(n);
  const vertexNormals = new Float64Array(n * 9);
  let t = 0;
  for (const o of objects) {
    const { indices, normals } = o.mesh;
    for (let k = 0; k < indices.length; k += 3, t++) {
      materialOf[t] = o.material;
      if (!normals) {
        vertexNormals[t * 9] = Number.NaN;
        continue;
      }
      for (let v = 0; v < 3; v++)
        for (let a = 0; a < 3; a++) vertexNormals[t * 9 + v * 3 + a] = normals[indices[k + v] * 3 + a];
    }
  }
  const faceNormals = new Float64Array(n * 3);
  const areas = new Float64Array(n);
  const p = triangles.positions;
  for (let i = 0; i < n; i++) {
    const b = i * 9;
    const e1x = p[b + 3] - p[b];
    const e1y = p[b + 4] - p[b + 1];
    const e1z = p[b + 5] - p[b + 2];
    const e2x = p[b + 6] - p[b];
    const e2y = p[b + 7] - p[b + 1];
    const e2z = p[b + 8] - p[b + 2];
    const cx = e1y * e2z - e1z * e2y;
    const cy = e1z * e2x - e1x * e2z;
    const cz = e1x * e2y - e1y * e2x;
    const length = Math.hypot(cx, cy, cz);
    areas[i] = 0.5 * length;
    const inverse = length > 0 ? 1 / length : 0;
    faceNormals[i * 3] = cx * inverse;
    faceNormals[i * 3 + 1] = cy * inverse;
    faceNormals[i * 3 + 2] = cz * inverse;
  }
  const emitterList: number[] = [];
  const cdf: number[] = [];
  let total = 0;
  for (let i = 0; i < n; i++) {
    const m = materials[materialOf[i]];
    if (!isEmissive(m) || areas[i] === 0) continue;
    const e = m.emission as [number, number, number];
    total += areas[i] * (e[0] + e[1] + e[2]);
    emitterList.push(i);
    cdf.push(total);
  }
  let size = 1;
  if (n > 0) {
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < p.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3], p[i]);
      hi[i % 3] = Math.max(hi[i % 3], p[i]);
    }
    size = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  }
  return {
    triangles,
    accelerator: buildAccelerator(triangles, accelerator),
    vertexNormals,
    faceNormals,
    areas,
    materialOf,
    materials,
    emitters: Int32Array.from(emitterList),
    emitterCdf: Float64Array.from(cdf),
    emitterTotal: total,
    sun: description.sun ?? null,
    sky: description.sky ?? null,
    lamps: description.lamps ?? [],
    cameras: description.cameras ?? [],
    size,
  };
}
