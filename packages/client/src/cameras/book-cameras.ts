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
  /**
   * Chapter 10's photographer (clients 10.0 and 10.2): standing by the start (`photographerByStart`)
   * instead of at the race's `photoPosition`, and locked onto the car. Its depth of field focuses on
   * the car, and from `photoPosition` (chapter 4's, across the circuit) the car at the start is out of
   * sight behind the town: every pixel was out of focus.
   */
  photographerLocked?: boolean;
}

/** How far ahead of the start line and beside the road chapter 10's photographer stands, metres. */
export const photographerStartOffset = { ahead: 16, side: 10 } as const;

/**
 * Where chapter 10's photographer stands: `photographerStartOffset` ahead of the start along the start
 * heading (forward is (sin h, 0, cos h), as the car's frame has it) and to the side of the road that
 * faces the race's centre (the inside of the circuit, open ground), on the ground.
 */
export function photographerByStart(race: Race): [number, number, number] {
  const [x, , z] = race.startPosition;
  const h = race.startHeading;
  const forward = [Math.sin(h), Math.cos(h)];
  const side = [forward[1], -forward[0]];
  const [minX, , minZ, maxX, , maxZ] = race.bbox;
  const toCentre = [(minX + maxX) / 2 - x, (minZ + maxZ) / 2 - z];
  const inward = side[0] * toCentre[0] + side[1] * toCentre[1] >= 0 ? 1 : -1;
  const { ahead, side: aside } = photographerStartOffset;
  return [
    x + forward[0] * ahead + side[0] * aside * inward,
    race.startPosition[1],
    z + forward[1] * ahead + side[1] * aside * inward,
  ];
}

/**
 * The book's cameras for a race, in `cameraNames` order: top (4.0), chase (4.1), photographer at
 * `photoPosition` and observer at `observerPosition` (4.2), both first looking at the race's centre,
 * driver (5.0) and front (the chapter-4 exercise).
 */
export function createBookCameras(
  race: Race,
  { fovY, photographerLocked = false }: BookCameraOptions = {},
): Camera[] {
  const [minX, minY, minZ, maxX, , maxZ] = race.bbox;
  const centre: [number, number, number] = [(minX + maxX) / 2, minY, (minZ + maxZ) / 2];
  const cameras: Camera[] = [
    new TopCamera(new TopOrthoCamera(race.bbox)),
    new ChaseCamera({ fovY }),
    new PhotographerCamera({
      position: photographerLocked ? photographerByStart(race) : [...race.photoPosition],
      lookAt: centre,
      fovY,
      locked: photographerLocked,
    }),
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
