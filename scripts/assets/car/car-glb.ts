import { NodeIO } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength } from '@gltf-transform/extensions';
import { defaultArcadeSpec } from '@nvmc/core';
import { carModelFromModel, packCarModel } from '@nvmc/scene';
import { readGltf } from '@nvmc/scene/readers';
import { carDocument } from './car-document';

/** Where the built-in car is committed, from the repository's root. */
export const carAssetPath = 'assets/cars/nvmc-car.glb';

/** Where the built-in car's pack (the GLB read and fitted, for the client's first frame) is committed. */
export const carPackPath = 'assets/cars/nvmc-car.carpack';

/** The name the built-in car goes by in messages and in `state().carModel`. */
export const builtInCarSource = 'the built-in car (assets/cars/nvmc-car.glb)';

/**
 * The built-in car's pack: its GLB read back with the same reader and fitted the same way as a
 * `?car=` model, then packed (`packCarModel`), so the client draws it without loading a glTF reader.
 */
export async function carPack(glb: Uint8Array): Promise<Uint8Array> {
  const model = carModelFromModel(await readGltf(glb, carAssetPath), defaultArcadeSpec);
  return packCarModel({ ...model, source: builtInCarSource });
}

/** The built-in car's GLB bytes: nothing but the sources goes in, so every build is the same bytes. */
export async function carGlb(): Promise<Uint8Array> {
  const io = new NodeIO().registerExtensions([KHRMaterialsEmissiveStrength]);
  return io.writeBinary(carDocument());
}
