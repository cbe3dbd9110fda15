import type { Race } from '@nvmc/core';
import type { Camera } from './camera';
import { ChaseCamera } from './chase-camera';
import { DriverCamera } from './driver-camera';
import { FrontCamera } from './front-camera';
import { ObserverCamera } from './observer-camera';
import { PhotographerCamera } from './photographer-camera';
import { TopCamera } from './top-camera';
import { TopOrthoCamera } from './top-ortho-camera';

/** The cameras' names in the order of their number keys 1–6 (settings and the URL use them). */
export const cameraNames = ['top', 'chase', 'photographer', 'observer', 'driver', 'front'] as const;
export type CameraName = (typeof cameraNames)[number];

export interface BookCameraOptions {
  /** Vertical field of view of the perspective cameras, radians. */
  fovY?: number;
}

/**
 * The book's cameras for a race, in `cameraNames` order: top (4.0), chase (4.1), photographer at
 * `photoPosition` and observer at `observerPosition` (4.2), both first looking at the race's centre,
 * driver (5.0) and front (the chapter-4 exercise).
 */
export function createBookCameras(race: Race, { fovY }: BookCameraOptions = {}): Camera[] {
  const [minX, minY, minZ, maxX, , maxZ] = race.bbox;
  const centre: [number, number, number] = [(minX + maxX) / 2, minY, (minZ + maxZ) / 2];
  const cameras: Camera[] = [
    new TopCamera(new TopOrthoCamera(race.bbox)),
    new ChaseCamera({ fovY }),
    new PhotographerCamera({ position: [...race.photoPosition], lookAt: centre, fovY }),
    new ObserverCamera({ position: [...race.observerPosition], lookAt: centre, fovY }),
    new DriverCamera({ fovY }),
    new FrontCamera({ fovY }),
  ];
  cameras.forEach((camera, i) => {
    if (camera.name !== cameraNames[i])
      throw new Error(`camera: camera ${i + 1} is "${camera.name}", expected "${cameraNames[i]}"`);
  });
  return cameras;
}
