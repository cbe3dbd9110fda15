import { carHeadlights } from '@nvmc/scene';
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { CameraMatrices } from '../../../src/render/frame';
import {
  closestLamps,
  eyeOf,
  lampFaceCamera,
  lampFaces,
  maxLampShadows,
  spotShadowAngle,
  spotShadowCamera,
  spotShadowNear,
} from '../../../src/render/shadows/local-lights';

type V3 = [number, number, number];

/** A world point in a camera's normalised device coordinates (null behind the eye). */
function ndc(camera: CameraMatrices, p: readonly number[]): [number, number, number] | null {
  const c = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], camera.viewProjection as mat4);
  if (c[3] <= 0) return null;
  return [c[0] / c[3], c[1] / c[3], c[2] / c[3]];
}

const inside = (q: [number, number, number] | null): boolean =>
  q?.every((v) => v >= -1 - 1e-9 && v <= 1 + 1e-9) ?? false;

/** Points on the surface of a cone (apex, unit axis, half angle) from `near` to `far`, and on its axis. */
function conePoints(apex: number[], axis: number[], angle: number, near: number, far: number): number[][] {
  // Two unit vectors across the axis.
  const helper = Math.abs(axis[1]) > 0.9 ? [1, 0, 0] : [0, 1, 0];
  const cross = (a: number[], b: number[]) => [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ];
  const norm = (v: number[]) => v.map((x) => x / Math.hypot(...v));
  const u = norm(cross(axis, helper));
  const w = cross(axis, u);
  const points: number[][] = [];
  for (let k = 0; k <= 8; k++) {
    // Distances along the axis from just past the near plane to the range (a point on the cone's slant
    // at axial distance t lies t / cos(angle) away: keep it within the range).
    const t = near * 1.01 + (k / 8) * (far * Math.cos(angle) * 0.999 - near * 1.01);
    const r = t * Math.tan(angle) * 0.999;
    for (let a = 0; a < 360; a += 15) {
      const c = Math.cos((a * Math.PI) / 180);
      const s = Math.sin((a * Math.PI) / 180);
      points.push(apex.map((x, i) => x + axis[i] * t + (u[i] * c + w[i] * s) * r));
    }
    points.push(apex.map((x, i) => x + axis[i] * t));
  }
  return points;
}

describe("the headlights' shadow cameras (8.2 Shadow Mapping for a spotlight)", () => {
  const box = {
    min: [-0.9, 0, -2.1] as [number, number, number],
    max: [0.9, 1.4, 2.1] as [number, number, number],
  };
  const headlights = carHeadlights(box);

  it('covers the cone where the headlight still gives more than 1 % of its axis light', () => {
    for (const spot of headlights) {
      const angle = spotShadowAngle(spot);
      // cos⁸ of the angle is 1 %: the book's fall-off, its cut-off of 78° much wider.
      expect(Math.cos(angle) ** spot.exponent).toBeCloseTo(0.01, 6);
      expect(angle).toBeLessThan(spot.cutoff);
      const camera = spotShadowCamera(spot);
      const points = conePoints([...spot.position], [...spot.direction], angle, spotShadowNear, spot.range);
      for (const p of points) expect(inside(ndc(camera, p)), `point ${p.join(', ')}`).toBe(true);
      // A cone 3° wider pokes out of the frustum's sides (the cone is the circle inscribed in its square):
      // the fit is tight, no texels wasted on a wider field.
      const wider = conePoints(
        [...spot.position],
        [...spot.direction],
        angle + 0.05,
        spotShadowNear,
        spot.range,
      );
      expect(wider.some((p) => !inside(ndc(camera, p)))).toBe(true);
    }
  });

  it("covers a narrow spotlight's whole cut-off cone", () => {
    const spot = {
      position: [1, 2, 3] as V3,
      direction: [0, -0.6, 0.8] as V3,
      cutoff: 0.3,
      exponent: 2,
      range: 25,
    };
    expect(spotShadowAngle(spot)).toBe(0.3);
    const camera = spotShadowCamera(spot);
    for (const p of conePoints(spot.position, spot.direction, 0.3, spotShadowNear, 25))
      expect(inside(ndc(camera, p))).toBe(true);
    // Behind the light and beyond its range: outside.
    expect(inside(ndc(camera, [1, 2.6, 2.2]))).toBe(false);
    expect(inside(ndc(camera, [1, 2 - 0.6 * 26, 3 + 0.8 * 26]))).toBe(false);
  });
});

describe("the street lamps' cube shadow maps (8.2 Shadow Mapping for a point light)", () => {
  const lamps: { position: V3 }[] = [
    { position: [0, 6, 0] },
    { position: [10, 6, 0] },
    { position: [-4, 6, 0] },
    { position: [0, 6, 30] },
    { position: [2, 6, 1] },
    { position: [-4, 6, 0] },
  ];

  it('chooses the N lamps nearest the camera, nearest first, ties in the lamps order', () => {
    expect(closestLamps(lamps, [1, 1.5, 0], 3)).toEqual([0, 4, 2]);
    expect(closestLamps(lamps, [1, 1.5, 0], 4)).toEqual([0, 4, 2, 5]);
    expect(closestLamps(lamps, [0, 2, 28], 2)).toEqual([3, 4]);
    expect(closestLamps(lamps, [0, 2, 28], 0)).toEqual([]);
    expect(closestLamps(lamps, [0, 0, 0], 100)).toHaveLength(Math.min(lamps.length, maxLampShadows));
    expect(() => closestLamps(lamps, [0, 0, 0], -1)).toThrow(/lampShadows/);
    expect(() => closestLamps(lamps, [0, 0, 0], 1.5)).toThrow(/lampShadows/);
  });

  it('finds the eye of a view matrix', () => {
    const view = mat4.lookAt(mat4.create(), [3, 4, 5], [0, 0, 0], [0, 1, 0]);
    const eye = eyeOf(view);
    expect(eye[0]).toBeCloseTo(3, 5);
    expect(eye[1]).toBeCloseTo(4, 5);
    expect(eye[2]).toBeCloseTo(5, 5);
  });

  it('the five faces drawn see every point below the lamp within its range', () => {
    const lamp = { position: [3, 6, -2] as V3, range: 24 };
    const cameras = lampFaces.map((face) => lampFaceCamera(lamp, face));
    for (let i = 0; i < 400; i++) {
      // Directions over the lower hemisphere (a golden spiral), at distances up to the range.
      const y = -(i + 0.5) / 400;
      const r = Math.sqrt(1 - y * y);
      const a = i * 2.399963;
      const d = (0.3 + (0.7 * ((i * 7) % 10)) / 10) * lamp.range * 0.95;
      const p = [
        lamp.position[0] + d * r * Math.cos(a),
        lamp.position[1] + d * y,
        lamp.position[2] + d * r * Math.sin(a),
      ];
      expect(
        cameras.some((camera) => inside(ndc(camera, p))),
        `point ${p.join(', ')}`,
      ).toBe(true);
    }
    // The +y face is not drawn: a point straight above is in none.
    expect(cameras.some((camera) => inside(ndc(camera, [3, 10, -2])))).toBe(false);
  });
});
