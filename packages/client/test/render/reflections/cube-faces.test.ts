import { vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { cubeFaceCamera, cubeFaceCoordinates } from '../../../src/render/reflections/cube-faces';
import { sphereMapCoordinates, sphereMapDirection } from '../../../src/render/reflections/sphere-map';

describe("the dynamic cube map's faces (book 7.7.4.1)", () => {
  it("draw each direction where GL's cube-map lookup reads it", () => {
    const centre = [4, 1.5, -7];
    const directions: [number, number, number][] = [
      [1, 0.2, -0.3],
      [-1, -0.4, 0.1],
      [0.3, 1, 0.5],
      [-0.2, -1, 0.6],
      [0.45, -0.1, 1],
      [-0.3, 0.25, -1],
      [0, 0, 1],
      [0.7, 0.69, 0.1],
    ];
    for (const d of directions) {
      const { face, s, t } = cubeFaceCoordinates(d);
      const camera = cubeFaceCamera(centre, face);
      const p = [centre[0] + d[0] * 10, centre[1] + d[1] * 10, centre[2] + d[2] * 10, 1];
      const c = vec4.transformMat4(vec4.create(), p, camera.viewProjection);
      expect(c[3]).toBeGreaterThan(0);
      // The framebuffer's row 0 (NDC y −1) is the texture's t = 0.
      expect((c[0] / c[3] + 1) / 2).toBeCloseTo(s, 5);
      expect((c[1] / c[3] + 1) / 2).toBeCloseTo(t, 5);
    }
  });

  it('selects the face of the major axis and hits its centre along each axis', () => {
    const axes: [number, number, number][] = [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0, 0, 1],
      [0, 0, -1],
    ];
    axes.forEach((axis, i) => {
      expect(cubeFaceCoordinates(axis)).toEqual({ face: i, s: 0.5, t: 0.5 });
    });
  });
});

describe("the book's sphere map (7.7.1)", () => {
  it('maps a direction to its texel and back, straight ahead at the centre', () => {
    expect(sphereMapCoordinates([0, 0, 1])).toEqual([0.5, 0.5]);
    for (const r of [
      [0.3, 0.4, 0.866],
      [-0.7, 0.1, -0.7],
      [0.1, -0.9, 0.42],
    ] as [number, number, number][]) {
      const length = Math.hypot(...r);
      const unit = r.map((v) => v / length) as [number, number, number];
      const [s, t] = sphereMapCoordinates(unit);
      const back = sphereMapDirection(s, t)!;
      for (let k = 0; k < 3; k++) expect(back[k]).toBeCloseTo(unit[k], 9);
    }
    expect(() => sphereMapCoordinates([0, 0, -1])).toThrow(/singularity/);
    expect(sphereMapDirection(0.95, 0.95)).toBeNull();
  });
});
