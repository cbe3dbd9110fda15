import type { CarState, Race, Vec3 } from '@nvmc/core';
import { type CarModel, srgbToLinear } from '@nvmc/scene';
import type { PlacedCar } from '@nvmc/trace';
import { mat4 } from 'gl-matrix';
import { carPaints, paintIndex, pickedPaint } from '../render/car-paint';
import { skyAtHour } from '../render/lighting/time-of-day';
import type { Settings } from '../settings/settings';
import { type PhotoJob, photoLighting, photoPose } from './photo-job';
import { PhotoMode } from './photo-mode';

/** The frame on screen, frozen: what the photo mode traces. */
export interface FrozenFrame {
  canvas: HTMLCanvasElement;
  race: Race;
  carModel: CarModel;
  cars: readonly CarState[];
  /** The colour a car's driver picked (`#rrggbb`, `Session.carColour`), or null for the paint of its id. */
  carColour(carId: number): string | null;
  camera: { view: ArrayLike<number>; projection: ArrayLike<number> };
  settings: Settings;
  fileName: string;
  onClose(): void;
}

/** The photo's size: half the canvas's pixels a side (a CPU path tracer), at most 960 wide. */
export function photoSize(canvasWidth: number, canvasHeight: number): { width: number; height: number } {
  const scale = Math.min(0.5, 960 / canvasWidth);
  return {
    width: Math.max(16, Math.round(canvasWidth * scale)),
    height: Math.max(9, Math.round(canvasHeight * scale)),
  };
}

/** As the car hierarchy draws a car: its frame, then half a turn (the model faces +z, the frame −z). */
const halfTurn = mat4.fromYRotation(mat4.create(), Math.PI);

/**
 * The cars as the tracer places them, each in the paint the frame shows it in: the colour its driver
 * picked (a display colour, decoded to the linear RGB the tracer's materials take, as the lit pass
 * decodes it), else the paint of its id, else (id 0's 'model') the model's own paint.
 */
export function photoCars(
  cars: readonly CarState[],
  carColour: (carId: number) => string | null,
): PlacedCar[] {
  return cars.map((car) => {
    const place = mat4.multiply(mat4.create(), car.frame as unknown as mat4, halfTurn);
    const picked = carColour(car.id);
    const paint = picked ? pickedPaint(picked).map(srgbToLinear) : carPaints[paintIndex(car.id)];
    return {
      frame: Array.from(place),
      ...(paint === 'model' ? {} : { paint: [paint[0], paint[1], paint[2]] as [number, number, number] }),
    };
  });
}

/** Opens the photo mode on the frame: the cars where they stand in their paints, the hour's sun and sky. */
export function openPhotoMode(frame: FrozenFrame): PhotoMode {
  const { race, settings } = frame;
  const weather = race.environment.weather;
  const sky = skyAtHour(settings.timeOfDay, weather.sunLightDirection as Vec3, weather.cloudDensity);
  const lighting = photoLighting(sky, race.materials[race.groundSurface].color as Vec3);
  const job: PhotoJob = {
    race,
    carModel: frame.carModel,
    cars: photoCars(frame.cars, (carId) => frame.carColour(carId)),
    ...lighting,
    pose: photoPose(frame.camera.view, frame.camera.projection),
    ...photoSize(frame.canvas.width, frame.canvas.height),
  };
  return new PhotoMode(job, { canvas: frame.canvas, fileName: frame.fileName, onClose: frame.onClose });
}
