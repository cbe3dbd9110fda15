import { mat4, vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { Box6, CameraMatrices } from '../../../src/render/frame';
import {
  cascadeSplits,
  projectionNearFar,
  sliceCorners,
  sunCascades,
} from '../../../src/render/shadows/sun-cascades';

function perspectiveCamera(eye: vec3, target: vec3, near: number, far: number): CameraMatrices {
  const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), Math.PI / 3, 16 / 9, near, far);
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}

function orthoCamera(): CameraMatrices {
  const view = mat4.lookAt(mat4.create(), [0, 100, 0], [0, 0, 0], [0, 0, -1]);
  const projection = mat4.ortho(mat4.create(), -80, 80, -45, 45, 1, 200);
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}

const scene: Box6 = [-300, -1, -300, 300, 40, 300];

/** A point in a light camera's clip space (orthographic: w = 1). */
function clip(camera: CameraMatrices, p: vec3): vec4 {
  return vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], camera.viewProjection as mat4);
}

describe("the sun's light cameras fitted to the camera's frustum slices (8.2.1.1 Directional Light, cascades)", () => {
  const cameras = {
    'chase, low': perspectiveCamera([10, 3, 70], [20, 1, 70], 0.1, 900),
    'photographer, high': perspectiveCamera([-50, 30, 10], [0, 0, 0], 0.5, 700),
    'top, orthographic': orthoCamera(),
  };
  const suns: [number, number, number][] = [
    [-0.42, 0.66, -0.62],
    [0, 1, 0],
    [0.9, 0.1, 0.3],
  ];

  for (const [name, camera] of Object.entries(cameras))
    for (const sun of suns)
      for (const count of [1, 2, 3, 4])
        it(`${name}, sun ${sun.join(' ')}, ${count} cascade(s): each light frustum contains its slice`, () => {
          const cascades = sunCascades(camera, sun, scene, count, 1024, 240);
          expect(cascades).toHaveLength(count);
          for (const cascade of cascades) {
            for (const corner of sliceCorners(camera, cascade.sliceNear, cascade.sliceFar)) {
              const c = clip(cascade.camera, corner);
              for (let k = 0; k < 3; k++) {
                expect(c[k]).toBeGreaterThanOrEqual(-1);
                expect(c[k]).toBeLessThanOrEqual(1);
              }
            }
            // A caster on the scene's box between the sun and the slice is not clipped by the near plane.
            const centre = vec3.create();
            for (const p of sliceCorners(camera, cascade.sliceNear, cascade.sliceFar))
              vec3.scaleAndAdd(centre, centre, p, 1 / 8);
            const up = (scene[4] - centre[1]) / sun[1];
            const caster = vec3.scaleAndAdd(vec3.create(), centre, sun, Math.min(up, 50));
            expect(clip(cascade.camera, caster)[2]).toBeGreaterThanOrEqual(-1);
          }
          // The slices tile the camera's depth, one after the other.
          for (let i = 1; i < count; i++) expect(cascades[i].sliceNear).toBe(cascades[i - 1].sliceFar);
        });

  it('the splits run from near to far, each farther than the last, blending log and uniform', () => {
    const splits = cascadeSplits(0.1, 240, 4);
    expect(splits[0]).toBe(0.1);
    expect(splits[4]).toBe(240);
    for (let i = 1; i < splits.length; i++) expect(splits[i]).toBeGreaterThan(splits[i - 1]);
    // Between the logarithmic split (0.1 · 2400^¼ ≈ 0.7) and the uniform one (60).
    expect(splits[1]).toBeGreaterThan(0.7);
    expect(splits[1]).toBeLessThan(60);
    expect(() => cascadeSplits(0.1, 240, 5)).toThrow(/cascades must be an integer in \[1, 4\]/);
  });

  it('reads near and far back from perspective and orthographic projections', () => {
    const p = projectionNearFar(mat4.perspective(mat4.create(), 1, 1.5, 0.25, 500));
    expect(p.near).toBeCloseTo(0.25, 6);
    expect(p.far).toBeCloseTo(500, 0);
    const o = projectionNearFar(mat4.ortho(mat4.create(), -1, 1, -1, 1, 2, 90));
    expect(o.near).toBeCloseTo(2, 5);
    expect(o.far).toBeCloseTo(90, 3);
  });

  it('keeps the texel size from frame to frame as the camera turns (no swimming shadows)', () => {
    const a = sunCascades(perspectiveCamera([0, 2, 0], [10, 1, 0], 0.1, 900), suns[0], scene, 3, 1024, 240);
    const b = sunCascades(perspectiveCamera([0, 2, 0], [7, 1, 7], 0.1, 900), suns[0], scene, 3, 1024, 240);
    for (let i = 0; i < 3; i++) expect(b[i].texelWorld).toBe(a[i].texelWorld);
  });
});
