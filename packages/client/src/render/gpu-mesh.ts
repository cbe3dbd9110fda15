import { edges, type Mesh } from '@nvmc/scene';
import { Buffer } from '../gl/buffer';
import type { GLContext } from '../gl/context';
import { VertexArray, type VertexAttribute } from '../gl/vertex-array';

/**
 * The geometry a GPU mesh is made from: positions (x, y, z triples), triangle indices, edge index
 * pairs, and whichever per-vertex attributes `@nvmc/scene` built for it (normals, UVs, tangents, colours).
 */
export interface MeshGeometry {
  positions: ArrayLike<number>;
  indices: ArrayLike<number>;
  /** Index pairs of the edges drawn as wireframe; none means no wireframe for this mesh. */
  edges?: ArrayLike<number>;
  /** Unit x, y, z per vertex (§6.6, computing the surface normal). */
  normals?: ArrayLike<number>;
  /** u, v per vertex (§7.2, texture coordinates). */
  uvs?: ArrayLike<number>;
  /** x, y, z, w per vertex (§7.8.4, tangent space normal mapping). */
  tangents?: ArrayLike<number>;
  /** r, g, b per vertex. */
  colors?: ArrayLike<number>;
}

/**
 * Attribute locations shared by every pass's shaders (`layout(location = N)`). A mat4 attribute takes
 * four locations, one per column: the instance matrix is read from 2, 3, 4 and 5.
 */
export const attributeLocation = {
  position: 0,
  normal: 1,
  instanceMatrix: 2,
  uv: 6,
  tangent: 7,
  color: 8,
} as const;

/** The per-vertex attributes a mesh may have, their sizes and locations: one vertex layout per mesh kind. */
const vertexAttributes = [
  { name: 'positions', size: 3, location: attributeLocation.position },
  { name: 'normals', size: 3, location: attributeLocation.normal },
  { name: 'uvs', size: 2, location: attributeLocation.uv },
  { name: 'tangents', size: 4, location: attributeLocation.tangent },
  { name: 'colors', size: 3, location: attributeLocation.color },
] as const;

export type VertexAttributeName = (typeof vertexAttributes)[number]['name'];

const floatsPerMatrix = 16;
const bytesPerMatrix = floatsPerMatrix * 4;

/** A mesh's two vertex arrays (triangles, and edge lines when it has edges) reading one set of instances. */
export interface MeshArrays {
  triangles: VertexArray;
  edges: VertexArray | null;
}

/**
 * A mesh uploaded once: one buffer per attribute it has (its vertex layout), an index buffer of
 * triangles and one of edge lines. Its vertex arrays come in pairs (an element buffer belongs to its
 * vertex array, hence two): `plain` reads no instance matrix (one draw per copy with a uniform model
 * matrix), and `withInstances` makes a pair reading per-instance model matrices (divisor 1) from a
 * buffer the caller owns — each view of the frame has its own (render/views.ts).
 */
export class GpuMesh {
  readonly name: string;
  /** The attributes this mesh has, in location order. */
  readonly layout: readonly VertexAttributeName[];
  readonly plain: MeshArrays;
  readonly triangleIndexCount: number;
  readonly edgeIndexCount: number;
  readonly indexType: number;
  /** The positions and triangles it was made from (chapter 8's shadow volumes are built from them). */
  readonly triangles: Pick<MeshGeometry, 'positions' | 'indices'>;
  private readonly context: GLContext;
  private readonly vertexBuffers: VertexAttribute[] = [];
  private readonly triangleIndices: Buffer;
  private readonly edgeIndices: Buffer | null;

  constructor(context: GLContext, name: string, geometry: MeshGeometry) {
    const vertexCount = geometry.positions.length / 3;
    if (!Number.isInteger(vertexCount))
      throw new Error(
        `render: mesh "${name}": positions length ${geometry.positions.length} is not a multiple of 3`,
      );
    if (geometry.indices.length % 3 !== 0)
      throw new Error(
        `render: mesh "${name}": indices length ${geometry.indices.length} is not a multiple of 3`,
      );
    if (geometry.edges && geometry.edges.length % 2 !== 0)
      throw new Error(`render: mesh "${name}": edges length ${geometry.edges.length} is not a multiple of 2`);
    this.context = context;
    this.name = name;
    this.triangles = { positions: geometry.positions, indices: geometry.indices };
    const layout: VertexAttributeName[] = [];
    for (const { name: attribute, size, location } of vertexAttributes) {
      const values = geometry[attribute];
      if (!values) continue;
      if (values.length !== vertexCount * size)
        throw new Error(
          `render: mesh "${name}": ${attribute} has ${values.length} values, expected ${vertexCount * size} (${size} per vertex)`,
        );
      layout.push(attribute);
      this.vertexBuffers.push({
        location,
        size,
        buffer: new Buffer(context, { data: Float32Array.from(values) }),
      });
    }
    this.layout = layout;
    const wide = vertexCount > 65535;
    const toIndices = (values: ArrayLike<number>) =>
      wide ? Uint32Array.from(values) : Uint16Array.from(values);
    this.indexType = wide ? context.gl.UNSIGNED_INT : context.gl.UNSIGNED_SHORT;
    this.triangleIndices = new Buffer(context, { kind: 'indices', data: toIndices(geometry.indices) });
    this.triangleIndexCount = geometry.indices.length;
    const hasEdges = geometry.edges !== undefined && geometry.edges.length > 0;
    this.edgeIndices = hasEdges
      ? new Buffer(context, { kind: 'indices', data: toIndices(geometry.edges!) })
      : null;
    this.edgeIndexCount = hasEdges ? geometry.edges!.length : 0;
    this.plain = this.arrays([]);
  }

  /** True when the mesh has edges to draw as wireframe. */
  get hasEdges(): boolean {
    return this.edgeIndices !== null;
  }

  /**
   * A pair of vertex arrays reading per-instance model matrices from `instances` (16 floats each), the
   * first instance at matrix `first` of the buffer (a view keeps every item's copies in one buffer).
   */
  withInstances(instances: Buffer, first = 0): MeshArrays {
    const attributes: VertexAttribute[] = [];
    for (let column = 0; column < 4; column++)
      attributes.push({
        location: attributeLocation.instanceMatrix + column,
        buffer: instances,
        size: 4,
        stride: bytesPerMatrix,
        offset: first * bytesPerMatrix + column * 16,
        divisor: 1,
      });
    return this.arrays(attributes);
  }

  private arrays(extra: VertexAttribute[]): MeshArrays {
    const attributes = [...this.vertexBuffers, ...extra];
    return {
      triangles: new VertexArray(this.context, { attributes, indices: this.triangleIndices }),
      edges: this.edgeIndices
        ? new VertexArray(this.context, { attributes, indices: this.edgeIndices })
        : null,
    };
  }
}

/** Uploads a `@nvmc/scene` mesh with every attribute it has (its vertex layout) and, unless told not to,
 * its edges. */
export function uploadMesh(context: GLContext, name: string, mesh: Mesh, withEdges = true): GpuMesh {
  return new GpuMesh(context, name, {
    positions: mesh.positions,
    indices: mesh.indices,
    edges: withEdges ? edges(mesh) : undefined,
    normals: mesh.normals,
    uvs: mesh.uvs,
    tangents: mesh.tangents,
  });
}
