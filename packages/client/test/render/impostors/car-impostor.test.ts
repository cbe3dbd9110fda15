import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { DrawItem } from '../../../src/render/frame';
import { frameViews } from '../../../src/render/frame-plan';
import { carCloud, carCloudAlpha } from '../../../src/render/impostors/car-cloud';
import {
  carSwitchDistance,
  drawsCarImpostor,
  projectedPixels,
} from '../../../src/render/impostors/car-impostor-rule';
import { presetSettings } from '../../../src/settings/presets';

const fovY = (50 * Math.PI) / 180;
const height = 720;
const perspective = mat4.perspective(mat4.create(), fovY, 16 / 9, 0.5, 2000);
// A 4.2 × 1.4 × 1.9 m car box.
const box = { min: [-0.95, 0, -2.1], max: [0.95, 1.4, 2.1] };
const diagonal = Math.hypot(1.9, 1.4, 4.2);

describe("the car impostor's screen-space diagonal rule (9.4.2 #2)", () => {
  it('projects a segment by the scale the projection gives it', () => {
    // At distance d, a length L spans L / (2 d tan(f/2)) of the screen's height.
    const expected = (diagonal * height) / (2 * 30 * Math.tan(fovY / 2));
    expect(projectedPixels(diagonal, 30, perspective, height)).toBeCloseTo(expected, 3);
    // Twice as far, half as long; an orthographic camera keeps it the same everywhere.
    expect(projectedPixels(diagonal, 60, perspective, height)).toBeCloseTo(expected / 2, 3);
    const ortho = mat4.ortho(mat4.create(), -50, 50, -40, 40, 1, 500);
    expect(projectedPixels(diagonal, 10, ortho, height)).toBeCloseTo(
      projectedPixels(diagonal, 400, ortho, height),
      9,
    );
    expect(projectedPixels(4, 10, ortho, height)).toBeCloseTo((4 / 80) * height, 3);
  });

  it('switches a car at the distance predicted from the field of view, the height and the threshold', () => {
    for (const pixels of [20, 40, 120]) {
      const d = carSwitchDistance(diagonal, fovY, height, pixels);
      expect(d).toBeCloseTo((diagonal * height) / (2 * pixels * Math.tan(fovY / 2)), 6);
      expect(drawsCarImpostor(d * 0.99, diagonal, perspective, height, pixels)).toBe(false);
      expect(drawsCarImpostor(d * 1.01, diagonal, perspective, height, pixels)).toBe(true);
    }
    expect(() => carSwitchDistance(diagonal, fovY, height, 0)).toThrow(/threshold must be > 0/);
  });

  it("splits the cars between the camera's view and the impostors' view at that distance", () => {
    const settings = { ...presetSettings('9'), carImpostor: 'on' as const, carImpostorPixels: 40 };
    const d = carSwitchDistance(diagonal, fovY, height, 40);
    // The eye at the origin looking down −z; a car (body and one wheel) at each distance.
    const view = mat4.lookAt(mat4.create(), [0, 0.7, 0], [0, 0.7, -1], [0, 1, 0]);
    const camera = {
      view,
      projection: perspective,
      viewProjection: mat4.multiply(mat4.create(), perspective, view),
    };
    const distances = [0.5 * d, 0.98 * d, 1.02 * d, 3 * d];
    const bodies = distances.map((z) => mat4.fromTranslation(mat4.create(), [0, 0, -z]) as Float32Array);
    const views = frameViews(settings, 'chase', camera, { cars: { bodies, box, heightPixels: height } });
    const cameraView = views.find((v) => v.name === 'camera')!;
    const impostors = views.find((v) => v.name === 'carImpostors')!;
    const car = { group: 'cars', carPart: 'paint', mesh: { name: 'car.body' } } as DrawItem;
    const wheel = { group: 'cars', carPart: 'wheel', mesh: { name: 'car.wheel' } } as DrawItem;
    const wheelOf = (b: Float32Array) => mat4.translate(mat4.create(), b, [0.8, 0.3, 1.3]) as Float32Array;
    const asImpostor = bodies.map((b) => impostors.includeInstance!(car, b));
    expect(asImpostor).toEqual([false, false, true, true]);
    expect(bodies.map((b) => cameraView.includeInstance!(car, b))).toEqual([true, true, false, false]);
    // A wheel goes with its own car, the box's centre deciding for all of it.
    expect(bodies.map((b) => impostors.includeInstance!(wheel, wheelOf(b)))).toEqual(asImpostor);
    // Scenery is never an impostor; with the switch off there is no impostor view.
    expect(
      cameraView.includeInstance!({ group: 'scenery', mesh: { name: 'buildings' } } as DrawItem, bodies[3]),
    ).toBe(true);
    const off = frameViews({ ...settings, carImpostor: 'off' }, 'chase', camera, {
      cars: { bodies, box, heightPixels: height },
    });
    expect(off.map((v) => v.name)).not.toContain('carImpostors');
  });
});

describe("the car's billboard cloud: five faces of its box", () => {
  // A 2 × 1 × 4 m box for the body (the paint), moved 1 m up by its matrix, and a plate over it (a roof
  // rack, not paint) half as wide and long, 0.5 m above its top.
  const cube = {
    positions: new Float32Array([
      -1, 0, -2, 1, 0, -2, 1, 1, -2, -1, 1, -2, -1, 0, 2, 1, 0, 2, 1, 1, 2, -1, 1, 2,
    ]),
    indices: new Uint16Array([
      0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 3, 2, 6, 3, 6, 7, 0, 4, 5, 0, 5, 1, 1, 5, 6, 1, 6, 2, 0, 3, 7, 0, 7,
      4,
    ]),
  };
  const cloud = carCloud([
    { ...cube, matrix: mat4.fromTranslation(mat4.create(), [0, 1, 0]), colour: [1, 1, 1], paint: true },
    {
      positions: new Float32Array([-0.5, 2.5, -1, 0.5, 2.5, -1, 0.5, 2.5, 1, -0.5, 2.5, 1]),
      indices: new Uint16Array([0, 1, 2, 0, 2, 3]),
      matrix: mat4.create(),
      colour: [0.2, 0.2, 0.2],
      paint: false,
    },
  ]);

  it('lies on the box of the pieces as placed, without a bottom face', () => {
    expect(cloud.box).toEqual([-1, 1, -2, 1, 2.5, 2]);
    expect(cloud.indices.length).toBe(5 * 6);
    const ys: number[] = [];
    for (let i = 0; i < cloud.positions.length; i += 3) {
      const [x, y, z] = [cloud.positions[i], cloud.positions[i + 1], cloud.positions[i + 2]];
      expect(Math.abs(x) === 1 || y === 2.5 || Math.abs(z) === 2).toBe(true);
      ys.push(y);
    }
    // Four side faces reach the box's bottom, the top is at its top; no quad lies on the bottom alone.
    const bottom = [0, 1, 2, 3, 4].filter((q) => [0, 1, 2, 3].every((k) => ys[4 * q + k] === 1));
    expect(bottom).toEqual([]);
  });

  it("pictures the paint apart from the other pieces, and the car's outline", () => {
    const { width, texels } = cloud.atlas;
    const alphas = new Set<number>();
    for (let i = 3; i < texels.length; i += 4) alphas.add(texels[i]);
    expect([...alphas].sort((a, b) => a - b)).toEqual(
      [0, carCloudAlpha.paint, carCloudAlpha.other].sort((a, b) => a - b),
    );
    // The +x side face (first tile, 64 × 24 texels: z across, y up from 1 m): the body is paint up to
    // 2 m, the gap between it and the plate (seen edge-on from the side) empty.
    const at = (x: number, y: number) => texels[(y * width + x) * 4 + 3];
    expect(at(32, 8)).toBe(carCloudAlpha.paint);
    expect(at(32, 20)).toBe(0);
    // The top face (the fifth tile, 32 × 64: x across, z up): the plate in the middle, the body round it.
    const top = 64 + 1 + 64 + 1 + 32 + 1 + 32 + 1;
    expect(at(top + 16, 32)).toBe(carCloudAlpha.other);
    expect(at(top + 2, 32)).toBe(carCloudAlpha.paint);
  });
});
