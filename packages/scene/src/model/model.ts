import type { Material } from '../materials';
import type { Mesh } from '../mesh';

/**
 * A loaded 3D model as plain data (a glTF scene, an OBJ file): what the client draws and the ray
 * tracer will trace. Node matrices are 4×4 column-major, each relative to its parent (book chapter 4,
 * "Hierarchies of Frames"); a mesh is a list of primitives, each one indexed triangle mesh with one
 * material.
 */
export interface Model {
  /** Where it came from (a file name or URL), for messages. */
  source: string;
  nodes: ModelNode[];
  /** The nodes of the scene with no parent, in order. */
  roots: number[];
  meshes: ModelMesh[];
  materials: Material[];
  /** KHR_lights_punctual lights, in the frame of the node that holds them (at its origin, along its −z). */
  lights: ModelLight[];
  cameras: ModelCamera[];
}

export interface ModelNode {
  name: string;
  /** Local transform: relative to the parent node. */
  matrix: Float32Array;
  children: number[];
  /** Index into `Model.meshes`, or null. */
  mesh: number | null;
  light: number | null;
  camera: number | null;
}

export interface ModelPrimitive {
  mesh: Mesh;
  /** Index into `Model.materials`. */
  material: number;
}

export interface ModelMesh {
  name: string;
  primitives: ModelPrimitive[];
}

/** A light of the model, as KHR_lights_punctual describes it (intensity in its units, range 0 = none). */
export interface ModelLight {
  name: string;
  type: 'directional' | 'point' | 'spot';
  color: [number, number, number];
  intensity: number;
  /** Distance past which it lights nothing; null: unlimited. */
  range: number | null;
  /** Spotlights: half-angles of the full and of the fading cone, radians. */
  innerConeAngle: number;
  outerConeAngle: number;
}

/** A perspective camera of the model (an orthographic one is read with its sizes in `yfov` null). */
export interface ModelCamera {
  name: string;
  type: 'perspective' | 'orthographic';
  /** Vertical field of view, radians (perspective). */
  yfov: number | null;
  aspectRatio: number | null;
  znear: number;
  zfar: number | null;
}

/** The world matrix of every node (parent · local, from the roots down), by node index. */
export function worldMatrices(model: Model): Float32Array[] {
  const world: Float32Array[] = new Array(model.nodes.length);
  const visit = (index: number, parent: Float32Array | null, path: number[]) => {
    if (path.includes(index))
      throw new Error(
        `model: ${model.source}: node ${index} "${model.nodes[index].name}" is its own ancestor`,
      );
    const local = model.nodes[index].matrix;
    world[index] = parent ? multiply(parent, local) : local.slice();
    for (const child of model.nodes[index].children) visit(child, world[index], [...path, index]);
  };
  for (const root of model.roots) visit(root, null, []);
  return world;
}

/** a · b for 4×4 column-major matrices. */
function multiply(a: Float32Array, b: Float32Array): Float32Array {
  const out = new Float32Array(16);
  for (let column = 0; column < 4; column++)
    for (let row = 0; row < 4; row++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[k * 4 + row] * b[column * 4 + k];
      out[column * 4 + row] = sum;
    }
  return out;
}
