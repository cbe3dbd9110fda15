import {
  type Accessor,
  type Document,
  type Material as GltfMaterial,
  type Node as GltfNode,
  type PlatformIO,
  Primitive,
  WebIO,
} from '@gltf-transform/core';
import {
  type EmissiveStrength,
  KHRLightsPunctual,
  KHRMaterialsEmissiveStrength,
  type Light as KhrLight,
} from '@gltf-transform/extensions';
import type { Material } from '../materials';
import { indexArray, type Mesh } from '../mesh';
import type { Model, ModelCamera, ModelLight, ModelMesh, ModelNode } from '../model/model';

/** The extensions read as data (an unknown extension is left out, with gltf-transform's warning). */
export const gltfExtensions = [KHRMaterialsEmissiveStrength, KHRLightsPunctual];

/** A reader for glTF 2.0 in the browser and in Node (WebIO needs no file system; NodeIO works too). */
export function gltfIO(): PlatformIO {
  return new WebIO().registerExtensions(gltfExtensions);
}

/** True when the bytes are a GLB container (its magic is "glTF"). */
export function isGlb(bytes: Uint8Array): boolean {
  return (
    bytes.length >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46
  );
}

/**
 * Reads a GLB, or a .gltf whose buffers are embedded (data: URIs), into a `Model`. A file that is not
 * glTF, or breaks it, is an error naming the source and what is wrong
 * (`model: car.glb: not a glTF 2.0 file: …`, `model: car.glb: mesh "body" primitive 0 has no POSITION`).
 */
export async function readGltf(bytes: Uint8Array, source: string, io: PlatformIO = gltfIO()): Promise<Model> {
  let document: Document;
  try {
    if (isGlb(bytes)) document = await io.readBinary(bytes);
    else {
      const text = new TextDecoder().decode(bytes);
      let json: unknown;
      try {
        json = JSON.parse(text);
      } catch (error) {
        throw new Error(`neither a GLB (no "glTF" magic) nor glTF JSON (${(error as Error).message})`);
      }
      document = await io.readJSON({ json: json as never, resources: {} });
    }
  } catch (error) {
    throw new Error(`model: ${source}: not a glTF 2.0 file: ${(error as Error).message}`);
  }
  return modelFromDocument(document, source);
}

/**
 * A gltf-transform document as a `Model`: the default scene's nodes (or the first scene's), every
 * mesh's triangle primitives with positions, normals, UVs and tangents, PBR metallic-roughness
 * materials (base colour factor, roughness, metalness, emissive times KHR_materials_emissive_strength,
 * alpha mode, textures by name), KHR_lights_punctual lights and cameras.
 */
export function modelFromDocument(document: Document, source: string): Model {
  const root = document.getRoot();
  const where = (what: string) => `model: ${source}: ${what}`;
  const gltfNodes = root.listNodes();
  const gltfMaterials = root.listMaterials();
  const gltfMeshes = root.listMeshes();
  const lightsUsed: KhrLight[] = [];
  const camerasUsed = root.listCameras();

  const materials = gltfMaterials.map(readMaterial);
  // Primitives with no material get glTF's default material, added after the file's own.
  let defaultMaterial = -1;
  const materialIndex = (m: GltfMaterial | null): number => {
    if (m) return gltfMaterials.indexOf(m);
    if (defaultMaterial < 0) {
      defaultMaterial = materials.length;
      materials.push(plainMaterial('default'));
    }
    return defaultMaterial;
  };

  const meshes: ModelMesh[] = gltfMeshes.map((mesh, m) => {
    const meshName = mesh.getName() || `mesh ${m}`;
    const primitives = mesh
      .listPrimitives()
      .map((primitive, p) => ({ primitive, p }))
      .filter(({ primitive }) => primitive.getMode() === Primitive.Mode.TRIANGLES);
    if (primitives.length === 0 && mesh.listPrimitives().length > 0)
      throw new Error(
        where(`mesh "${meshName}" has no triangles (only points or lines, which are not drawn)`),
      );
    return {
      name: meshName,
      primitives: primitives.map(({ primitive, p }) => ({
        mesh: readPrimitive(primitive, `${meshName}.${p}`, (what) =>
          where(`mesh "${meshName}" primitive ${p} ${what}`),
        ),
        material: materialIndex(primitive.getMaterial()),
      })),
    };
  });

  const nodes: ModelNode[] = gltfNodes.map((node, n) => {
    const light = node.getExtension<KhrLight>('KHR_lights_punctual');
    let lightIndex: number | null = null;
    if (light) {
      lightIndex = lightsUsed.indexOf(light);
      if (lightIndex < 0) lightIndex = lightsUsed.push(light) - 1;
    }
    const camera = node.getCamera();
    const matrix = Float32Array.from(node.getMatrix());
    if (!matrix.every(Number.isFinite))
      throw new Error(where(`node ${n} "${node.getName()}" has a matrix that is not finite`));
    return {
      name: node.getName() || `node ${n}`,
      matrix,
      children: node.listChildren().map((child) => gltfNodes.indexOf(child)),
      mesh: node.getMesh() ? gltfMeshes.indexOf(node.getMesh()!) : null,
      light: lightIndex,
      camera: camera ? camerasUsed.indexOf(camera) : null,
    };
  });

  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  const roots = scene
    ? scene.listChildren().map((node: GltfNode) => gltfNodes.indexOf(node))
    : nodes.map((_, i) => i).filter((i) => !gltfNodes[i].getParentNode());
  if (roots.length === 0) throw new Error(where('has no nodes to show (its scene is empty)'));

  const lights: ModelLight[] = lightsUsed.map((light, i) => ({
    name: light.getName() || `light ${i}`,
    type: light.getType() as ModelLight['type'],
    color: [...light.getColor()] as [number, number, number],
    intensity: light.getIntensity(),
    range: light.getRange(),
    innerConeAngle: light.getInnerConeAngle(),
    outerConeAngle: light.getOuterConeAngle(),
  }));
  const cameras: ModelCamera[] = camerasUsed.map((camera, i) => {
    const perspective = camera.getType() === 'perspective';
    return {
      name: camera.getName() || `camera ${i}`,
      type: perspective ? 'perspective' : 'orthographic',
      yfov: perspective ? camera.getYFov() : null,
      aspectRatio: perspective ? camera.getAspectRatio() : null,
      znear: camera.getZNear(),
      zfar: camera.getZFar(),
    };
  });
  return { source, nodes, roots, meshes, materials, lights, cameras };
}

function readMaterial(m: GltfMaterial, i: number): Material {
  const [r, g, b, a] = m.getBaseColorFactor();
  const strength =
    m.getExtension<EmissiveStrength>('KHR_materials_emissive_strength')?.getEmissiveStrength() ?? 1;
  const [er, eg, eb] = m.getEmissiveFactor();
  const textures: Record<string, string> = {};
  const texture = (role: string, t: ReturnType<GltfMaterial['getBaseColorTexture']>) => {
    if (t) textures[role] = t.getName() || t.getURI() || `texture of ${m.getName() || `material ${i}`}`;
  };
  texture('baseColor', m.getBaseColorTexture());
  texture('metallicRoughness', m.getMetallicRoughnessTexture());
  texture('normal', m.getNormalTexture());
  texture('emissive', m.getEmissiveTexture());
  texture('occlusion', m.getOcclusionTexture());
  const alpha = m.getAlphaMode();
  return {
    name: m.getName() || `material ${i}`,
    baseColor: [r, g, b],
    roughness: m.getRoughnessFactor(),
    metalness: m.getMetallicFactor(),
    specular: 0.5,
    emission: [er * strength, eg * strength, eb * strength],
    textures,
    // Glass keeps its opacity in the base colour's alpha: BLEND draws it back to front, blended.
    alphaMode: alpha === 'BLEND' ? 'blend' : alpha === 'MASK' ? 'mask' : 'opaque',
    opacity: a,
  };
}

/** glTF's default material: white, fully rough, not metal. */
function plainMaterial(name: string): Material {
  return {
    name,
    baseColor: [1, 1, 1],
    roughness: 1,
    metalness: 1,
    specular: 0.5,
    emission: [0, 0, 0],
    textures: {},
    alphaMode: 'opaque',
  };
}

function readPrimitive(primitive: Primitive, name: string, fail: (what: string) => string): Mesh {
  const positionAccessor = primitive.getAttribute('POSITION');
  if (!positionAccessor) throw new Error(fail('has no POSITION'));
  const positions = floats(positionAccessor, 3, 'POSITION', fail);
  const count = positions.length / 3;
  const mesh: Mesh = { name, positions, indices: new Uint32Array(0) };
  const normal = primitive.getAttribute('NORMAL');
  if (normal) mesh.normals = floats(normal, 3, 'NORMAL', fail, count);
  const uv = primitive.getAttribute('TEXCOORD_0');
  if (uv) mesh.uvs = floats(uv, 2, 'TEXCOORD_0', fail, count);
  const tangent = primitive.getAttribute('TANGENT');
  if (tangent) mesh.tangents = floats(tangent, 4, 'TANGENT', fail, count);
  const indexAccessor = primitive.getIndices();
  const indices = indexAccessor?.getArray() ?? Uint32Array.from({ length: count }, (_, i) => i);
  if (indices.length % 3 !== 0) throw new Error(fail(`has ${indices.length} indices, not a multiple of 3`));
  for (let i = 0; i < indices.length; i++)
    if (!(indices[i] < count))
      throw new Error(fail(`index ${i} is ${indices[i]}, past its ${count} vertices`));
  mesh.indices = indexArray(indices, count);
  return mesh;
}

/** An attribute as floats (a normalised integer attribute is scaled to [0, 1] or [−1, 1]), checked. */
function floats(
  accessor: Accessor,
  size: number,
  attribute: string,
  fail: (what: string) => string,
  count?: number,
): Float32Array {
  if (accessor.getElementSize() !== size)
    throw new Error(fail(`${attribute} has ${accessor.getElementSize()} components, not ${size}`));
  const array = accessor.getArray();
  if (!array) throw new Error(fail(`${attribute} has no data`));
  const out = new Float32Array(array.length);
  const element: number[] = [];
  for (let i = 0; i < accessor.getCount(); i++) {
    accessor.getElement(i, element);
    out.set(element, i * size);
  }
  if (count !== undefined && accessor.getCount() !== count)
    throw new Error(fail(`${attribute} has ${accessor.getCount()} values for ${count} vertices`));
  for (let i = 0; i < out.length; i++)
    if (!Number.isFinite(out[i]))
      throw new Error(fail(`${attribute} value ${Math.floor(i / size)} is not finite`));
  return out;
}
