import type { CarModel } from '@nvmc/scene';
import builtInCarUrl from '../../../../assets/cars/nvmc-car.carpack?url';
import { boxCarModel } from '../render/box-car';
import { loadCarModel, loadCarPack } from './load-car-model';

/** What the race drives: the model, and why it is not the one asked for (null when it is). */
export interface ChosenCar {
  model: CarModel;
  /** The address asked for (`?car=`), or null for the built-in car. */
  requested: string | null;
  /** The failure that made the client fall back, or null. */
  error: string | null;
}

/**
 * The car of the race: `?car=URL`'s model when it loads; otherwise, and without `?car=`, the
 * built-in car (assets/cars/nvmc-car.glb, made by scripts/assets/make-car.ts, read from its pack
 * nvmc-car.carpack so that no glTF reader loads before the first frame); and the box car of
 * chapter 4 if even that fails. Never throws: a failure is kept in `error` for the page to show.
 */
export async function chooseCar(
  requested: string | null,
  baseUrl: string,
  log: (line: string) => void,
): Promise<ChosenCar> {
  const errors: string[] = [];
  if (requested !== null) {
    try {
      const model = await loadCarModel(requested, baseUrl);
      log(
        `car model ${requested}: ${model.body.length} body pieces, ${model.wheels.length} wheels, scaled ×${model.scale.toFixed(3)}`,
      );
      return { model, requested, error: null };
    } catch (error) {
      errors.push((error as Error).message);
    }
  }
  try {
    const model = await loadCarPack(builtInCarUrl, baseUrl);
    return {
      model,
      requested,
      error: errors[0] ?? null,
    };
  } catch (error) {
    errors.push((error as Error).message);
    return { model: boxCarModel(), requested, error: errors.join('\n') };
  }
}
