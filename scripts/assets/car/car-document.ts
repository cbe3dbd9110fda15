import { Document, type Document as GltfDocument, type Material as GltfMaterial } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength } from '@gltf-transform/extensions';
import type { Mesh } from '@nvmc/scene';
import { bodyParts, type CarPart, wheelHubs, wheelParts } from './car-shape';

/** The car's materials, PBR metallic-roughness (chapter 6, "Reflectance and BRDF"), linear RGB. */
interface MaterialLook {
  baseColor: [number, number, number, number];
  roughness: number;
  metalness: number;
  emissive?: [number, number, number];
  /** KHR_materials_emissive_strength: lamps brighter than 1. */
  emissiveStrength?: number;
  alphaMode?: 'OPAQUE' | 'BLEND';
}

const looks: Record<string, MaterialLook> = {
  // The paint: each car of a race gets its own colour (the client's car-paint.ts); this is the player's.
  paint: { baseColor: [0.9, 0.08, 0.05, 1], roughness: 0.3, metalness: 0 },
  glass: { baseColor: [0.05, 0.07, 0.09, 0.55], roughness: 0.05, metalness: 0, alphaMode: 'BLEND' },
  chrome: { baseColor: [0.95, 0.93, 0.88, 1], roughness: 0.08, metalness: 1 },
  trim: { baseColor: [0.04, 0.04, 0.045, 1], roughness: 0.7, metalness: 0 },
  headlight: {
    baseColor: [1, 0.98, 0.9, 1],
    roughness: 0.1,
    metalness: 0,
    emissive: [1, 0.96, 0.85],
    emissiveStrength: 4,
  },
  tailLight: {
    baseColor: [0.95, 0.1, 0.06, 1],
    roughness: 0.2,
    metalness: 0,
    // Almost no green or blue: a bright red with 5 % green tone-maps to pink at night.
    emissive: [1, 0.006, 0.003],
    emissiveStrength: 2,
  },
  tyre: { baseColor: [0.035, 0.035, 0.035, 1], roughness: 0.9, metalness: 0 },
  rim: { baseColor: [0.75, 0.76, 0.78, 1], roughness: 0.3, metalness: 1 },
};

/** Names of the car's materials, in the order the document holds them. */
export const carMaterialNames = Object.keys(looks);

/**
 * The car as a glTF 2.0 document: a root node `car` holding the body's node (one mesh, a primitive
 * per material) and four wheel nodes sharing one wheel mesh, each at its hub, so a renderer spins and
 * steers them by their names (`wheel.front*` steer). No textures: the look is the materials' factors.
 */
export function carDocument(): GltfDocument {
  const document = new Document();
  document.getRoot().getAsset().generator = 'EnvyMyCar scripts/assets/make-car.ts';
  const buffer = document.createBuffer('car');
  const emissiveStrength = document.createExtension(KHRMaterialsEmissiveStrength);
  const materials = new Map<string, GltfMaterial>();
  for (const [name, look] of Object.entries(looks)) {
    const material = document
      .createMaterial(name)
      .setBaseColorFactor(look.baseColor)
      .setRoughnessFactor(look.roughness)
      .setMetallicFactor(look.metalness)
      .setAlphaMode(look.alphaMode ?? 'OPAQUE');
    if (look.emissive) material.setEmissiveFactor(look.emissive);
    if (look.emissiveStrength !== undefined)
      material.setExtension(
        'KHR_materials_emissive_strength',
        emissiveStrength.createEmissiveStrength().setEmissiveStrength(look.emissiveStrength),
      );
    materials.set(name, material);
  }
  const meshOf = (name: string, parts: CarPart[]) => {
    const mesh = document.createMesh(name);
    for (const part of parts) {
      const material = materials.get(part.material);
      if (!material) throw new Error(`make-car: part "${part.mesh.name}" has no material "${part.material}"`);
      mesh.addPrimitive(primitive(document, buffer, part.mesh).setMaterial(material));
    }
    return mesh;
  };
  const scene = document.createScene('car');
  const root = document.createNode('car');
  scene.addChild(root);
  root.addChild(document.createNode('body').setMesh(meshOf('body', bodyParts())));
  const wheel = meshOf('wheel', wheelParts());
  for (const { name, hub } of wheelHubs)
    root.addChild(document.createNode(name).setTranslation(hub).setMesh(wheel));
  document.getRoot().setDefaultScene(scene);
  return document;
}

function primitive(document: GltfDocument, buffer: ReturnType<GltfDocument['createBuffer']>, mesh: Mesh) {
  const accessor = (type: 'VEC2' | 'VEC3' | 'SCALAR', array: Float32Array | Uint16Array | Uint32Array) =>
    document.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const p = document
    .createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', mesh.positions))
    .setIndices(accessor('SCALAR', mesh.indices));
  if (mesh.normals) p.setAttribute('NORMAL', accessor('VEC3', mesh.normals));
  if (mesh.uvs) p.setAttribute('TEXCOORD_0', accessor('VEC2', mesh.uvs));
  return p;
}
