import type { CarState } from '@nvmc/core';
import { srgbToLinear } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { photoCars, photoSize } from '../../src/photo/open-photo';
import { PhotoAccumulator } from '../../src/photo/photo-accumulator';
import { photoLighting, photoPose, workerRows } from '../../src/photo/photo-job';
import { carPaints } from '../../src/render/car-paint';
import { skyAtHour } from '../../src/render/lighting/time-of-day';

describe('the photo mode camera', () => {
  it("recovers the eye, the direction looked in, the up vector and the field of view from the frame's matrices", () => {
    const eye: [number, number, number] = [3, 4, -7];
    const target: [number, number, number] = [10, 1, 2];
    const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
    const projection = mat4.perspective(mat4.create(), 0.9, 16 / 9, 0.1, 500);
    const pose = photoPose(view, projection);
    pose.eye.forEach((v, i) => {
      expect(v).toBeCloseTo(eye[i], 4);
    });
    const look = target.map((t, i) => t - eye[i]);
    const length = Math.hypot(...look);
    const got = pose.target.map((t, i) => t - pose.eye[i]);
    got.forEach((v, i) => {
      expect(v).toBeCloseTo(look[i] / length, 5);
    });
    // Up is perpendicular to the direction looked in and leans towards +y.
    expect(pose.up[0] * got[0] + pose.up[1] * got[1] + pose.up[2] * got[2]).toBeCloseTo(0, 6);
    expect(pose.up[1]).toBeGreaterThan(0.9);
    expect(pose.fovY).toBeCloseTo(0.9, 6);
  });

  it('refuses an orthographic camera (the top view) with the reason', () => {
    const view = mat4.lookAt(mat4.create(), [0, 100, 0], [0, 0, 0], [0, 0, -1]);
    const ortho = mat4.ortho(mat4.create(), -50, 50, -30, 30, 1, 200);
    expect(() => photoPose(view, ortho)).toThrow(/orthographic/);
  });
});

describe('the photo mode picture', () => {
  it("averages each row over its own samples, as workers' passes arrive out of step", () => {
    const photo = new PhotoAccumulator(2, 3);
    const row = (v: number) => new Float32Array([v, v, v, v, v, v]);
    photo.add([0, 2], new Float32Array([...row(1), ...row(3)]));
    expect(photo.samplesPerPixel).toBe(0); // row 1 has nothing yet
    photo.add([1], row(5));
    photo.add([0, 2], new Float32Array([...row(2), ...row(4)]));
    expect(photo.samplesPerPixel).toBe(1);
    const mean = photo.mean();
    expect(mean[0]).toBeCloseTo(1.5, 6); // row 0: (1 + 2) / 2
    expect(mean[6]).toBeCloseTo(5, 6); // row 1: one sample
    expect(mean[12]).toBeCloseTo(3.5, 6); // row 2: (3 + 4) / 2
    expect(() => photo.add([3], row(1))).toThrow(/row 3/);
    expect(() => photo.add([0], new Float32Array(5))).toThrow(/5 floats/);
  });

  it('hands every row to exactly one worker', () => {
    for (const [height, count] of [
      [90, 1],
      [90, 3],
      [7, 4],
    ]) {
      const all = Array.from({ length: count }, (_, k) => workerRows(height, k, count)).flat();
      expect(all.sort((a, b) => a - b)).toEqual(Array.from({ length: height }, (_, y) => y));
    }
  });

  it('is half the canvas a side, at most 960 wide', () => {
    expect(photoSize(640, 360)).toEqual({ width: 320, height: 180 });
    expect(photoSize(3840, 2160)).toEqual({ width: 960, height: 540 });
  });
});

describe('the photo mode light', () => {
  const raceSun: [number, number, number] = [0.3, 0.8, 0.5];
  it("is the hour's sun by day, with the raster frame's irradiance, and the moon at night", () => {
    const day = skyAtHour(15, raceSun);
    const lit = photoLighting(day, [0.3, 0.5, 0.2]);
    expect(lit.sun?.direction).toEqual([...day.sunDirection]);
    expect(lit.sun?.irradiance).toEqual([...day.sunIrradiance]);
    expect(lit.sky).toMatchObject({ kind: 'gradient', zenith: [...day.skyRadiance] });
    const night = skyAtHour(23, raceSun);
    const dark = photoLighting(night, [0.3, 0.5, 0.2]);
    expect(dark.sun?.direction).toEqual([...night.moonDirection]);
    expect(dark.sun?.irradiance).toEqual([...night.moonIrradiance]);
  });
});

describe("the photo mode's cars", () => {
  // Only a car's id and frame make its placement.
  const at = (id: number, x: number) =>
    ({ id, frame: Array.from(mat4.fromTranslation(mat4.create(), [x, 0, 0])) }) as unknown as CarState;

  it('paints the player’s car the colour picked on the start screen, decoded to linear RGB', () => {
    const cars = [at(0, 1), at(1, 2), at(2, 3)];
    const placed = photoCars(cars, (id) => (id === 0 ? '#1a80ff' : null));
    expect(placed[0].paint).toEqual([0x1a / 255, 0x80 / 255, 1].map(srgbToLinear));
    // The others keep the paint of their id; where it moved with the car's frame.
    expect(placed[1].paint).toEqual(carPaints[1]);
    expect(placed[2].paint).toEqual(carPaints[2]);
    expect(placed[2].frame[12]).toBeCloseTo(3, 9);
  });

  it("without a picked colour, the player's car wears the model's own paint", () => {
    const placed = photoCars([at(0, 0)], () => null);
    expect(placed[0].paint).toBeUndefined();
  });
});
