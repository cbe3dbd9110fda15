import type { CarState, Race, Vec3 } from '@nvmc/core';
import type { CarModel } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { carPaints, paintIndex } from '../render/car-paint';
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

/** Opens the photo mode on the frame: the cars where they stand in their paints, the hour's sun and sky. */
export function openPhotoMode(frame: FrozenFrame): PhotoMode {
  const { race, settings } = frame;
  const weather = race.environment.weather;
  const sky = skyAtHour(settings.timeOfDay, weather.sunLightDirection as Vec3, weather.cloudDensity);
  const lighting = photoLighting(sky, race.materials[race.groundSurface].color as Vec3);
  const job: PhotoJob = {
    race,
    carModel: frame.carModel,
    cars: frame.cars.map((car) => {
      const paint = carPaints[paintIndex(car.id)];
      const place = mat4.multiply(mat4.create(), car.frame as unknown as mat4, halfTurn);
      return {
        frame: Array.from(place),
        ...(paint === 'model' ? {} : { paint: [...paint] as [number, number, number] }),
      };
    }),
    ...lighting,
    pose: photoPose(frame.camera.view, frame.camera.projection),
    ...photoSize(frame.canvas.width, frame.canvas.height),
  };
  return new PhotoMode(job, { canvas: frame.canvas, fileName: frame.fileName, onClose: frame.onClose });
}
