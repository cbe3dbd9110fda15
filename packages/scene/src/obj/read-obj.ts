import { MTLLoader, OBJLoader } from '@loaders.gl/obj';
import type { Material } from '../materials';
import { indexArray, type Mesh } from '../mesh';
import type { Model } from '../model/model';
import { computeNormals } from '../normals';

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * Reads a Wavefront OBJ (the book's clients load their car from one) and, if given, its MTL, with
 * `@loaders.gl/obj`, into a one-node `Model`. loaders.gl joins every group of the file into one
 * triangle list, so the model has one primitive; its material is the MTL's first (its diffuse colour
 * as the base colour, `Ke` as emission, `Ns` as roughness), or a plain one named `paint` (the client
 * gives each car its own colour). A file with no faces is an error naming the source.
 */
export function readObj(text: string, source: string, mtlText?: string): Model {
  const where = (what: string) => `model: ${source}: ${what}`;
  let parsed: ReturnType<typeof OBJLoader.parseTextSync>;
  try {
    parsed = OBJLoader.parseTextSync(text);
  } catch (error) {
    throw new Error(where(`not an OBJ file: ${(error as Error).message}`));
  }
  const position = parsed.attributes.POSITION;
  if (!position || position.value.length === 0)
    throw new Error(where('not an OBJ file, or one with no faces (no "f" lines)'));
  const positions = Float32Array.from(position.value as ArrayLike<number>);
  for (let i = 0; i < positions.length; i++)
    if (!Number.isFinite(positions[i]))
      throw new Error(
        where(`vertex ${Math.floor(i / 3)} of the faces has a coordinate that is not a number`),
      );
  const count = positions.length / 3;
  let mesh: Mesh = {
    name: 'obj',
    positions,
    indices: indexArray(
      Array.from({ length: count }, (_, i) => i),
      count,
    ),
  };
  const normal = parsed.attributes.NORMAL;
  if (normal && normal.value.length === positions.length)
    mesh.normals = Float32Array.from(normal.value as ArrayLike<number>);
  else mesh = computeNormals(mesh);
  const uv = parsed.attributes.TEXCOORD_0;
  if (uv && uv.value.length === count * 2) mesh.uvs = Float32Array.from(uv.value as ArrayLike<number>);

  let material: Material = {
    name: 'paint',
    baseColor: [0.8, 0.8, 0.8],
    roughness: 0.4,
    metalness: 0,
    specular: 0.5,
    emission: [0, 0, 0],
    textures: {},
    alphaMode: 'opaque',
  };
  if (mtlText !== undefined) {
    const mtl = MTLLoader.parseTextSync(mtlText)[0];
    if (!mtl) throw new Error(where('its MTL file has no material (no "newmtl" line)'));
    material = {
      ...material,
      name: mtl.name,
      baseColor: mtl.diffuseColor ?? material.baseColor,
      emission: mtl.emissiveColor ?? [0, 0, 0],
      // Phong's shininess Ns as a Beckmann roughness, m = √(2 / (Ns + 2)) (chapter 6, "Reflectance
      // and BRDF"): the sharper the highlight, the smoother the surface.
      roughness: mtl.shininess !== undefined ? Math.sqrt(2 / (mtl.shininess + 2)) : material.roughness,
      textures: mtl.diffuseTextureUrl ? { baseColor: mtl.diffuseTextureUrl } : {},
    };
  }
  return {
    source,
    nodes: [
      { name: 'obj', matrix: Float32Array.from(identity), children: [], mesh: 0, light: null, camera: null },
    ],
    roots: [0],
    meshes: [{ name: 'obj', primitives: [{ mesh, material: 0 }] }],
    materials: [material],
    lights: [],
    cameras: [],
  };
}
