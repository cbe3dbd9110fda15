import { NodeIO } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength } from '@gltf-transform/extensions';
import { carDocument } from './car-document';

/** Where the built-in car is committed, from the repository's root. */
export const carAssetPath = 'assets/cars/nvmc-car.glb';

/** The built-in car's GLB bytes: nothing but the sources goes in, so every build is the same bytes. */
export async function carGlb(): Promise<Uint8Array> {
  const io = new NodeIO().registerExtensions([KHRMaterialsEmissiveStrength]);
  return io.writeBinary(carDocument());
}
