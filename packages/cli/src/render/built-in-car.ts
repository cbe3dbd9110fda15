import { readFile } from 'node:fs/promises';
import { defaultArcadeSpec } from '@nvmc/core';
import { type CarModel, carModelFromModel } from '@nvmc/scene';
import { readGltf } from '@nvmc/scene/readers';

/** The built-in glTF car the game draws (made by scripts/assets/make-car.ts). */
export const builtInCarFile = new URL('../../../../assets/cars/nvmc-car.glb', import.meta.url);

/**
 * The built-in car fitted into the physics car's box exactly as the client fits it
 * (packages/client/src/car/load-car-model.ts: `carModelFromModel` with the arcade car's spec).
 */
export async function loadBuiltInCar(): Promise<CarModel> {
  const bytes = new Uint8Array(await readFile(builtInCarFile));
  const model = await readGltf(bytes, 'the built-in car (assets/cars/nvmc-car.glb)');
  return carModelFromModel(model, defaultArcadeSpec);
}
