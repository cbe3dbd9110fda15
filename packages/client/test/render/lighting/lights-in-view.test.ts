import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  emptyAreaLights,
  type FrameLights,
  floatsPerPointLight,
} from '../../../src/render/lighting/frame-lights';
import { lightsInView } from '../../../src/render/lighting/lights-in-view';
import { reflectionThroughPlane } from '../../../src/render/mirror/rear-mirror';

const at = (m: mat4, p: readonly number[]) => [...vec3.transformMat4(vec3.create(), [p[0], p[1], p[2]], m)];
const turn = (m: mat4, d: readonly number[]) => {
  const r = mat4.clone(m);
  r[12] = r[13] = r[14] = 0;
  return [...vec3.transformMat4(vec3.create(), [d[0], d[1], d[2]], r)];
};

/** A tunnel's rectangle light 4 m up, emitting downwards, its corners counter-clockwise seen from below. */
const rectangle = [
  [-1, 4, -2],
  [1, 4, -2],
  [1, 4, 2],
  [-1, 4, 2],
];

function rectangleIn(view: mat4) {
  const areas = emptyAreaLights();
  rectangle.forEach((corner, k) => {
    areas.corners.set(at(view, corner), 3 * k);
  });
  areas.side.set([...turn(view, [0, -1, 0]), 12]);
  areas.radiance.set([5, 5, 5]);
  areas.count = 1;
  return areas;
}

/** The sign of the rectangle's winding against its emitting side: the polygon integral reads it. */
function winding(areas: FrameLights['areas']): number {
  const c = (k: number) =>
    vec3.fromValues(areas.corners[3 * k], areas.corners[3 * k + 1], areas.corners[3 * k + 2]);
  const n = vec3.cross(
    vec3.create(),
    vec3.sub(vec3.create(), c(1), c(0)),
    vec3.sub(vec3.create(), c(2), c(0)),
  );
  return Math.sign(vec3.dot(n, [areas.side[0], areas.side[1], areas.side[2]]));
}

/** One lamp, one spotlight, the sun, a rectangle light, in the view space of `view`, from world-space values. */
function lightsIn(view: mat4): FrameLights {
  const points = new Float32Array(floatsPerPointLight);
  points.set([...at(view, [3, 4, 5]), 16, 1, 0.9, 0.6, 1, ...turn(view, [0, -1, 0]), 0.03]);
  const spheres = new Float32Array([...at(view, [3, 4, 5]), 16]);
  return {
    list: { directional: [], point: [], spot: [], area: [] },
    directional: [
      { direction: turn(view, [0.6, 0.8, 0]) as [number, number, number], irradiance: [1, 1, 1] },
    ],
    ambient: [0.1, 0.1, 0.1],
    ambientGround: [0.05, 0.05, 0.05],
    up: turn(view, [0, 1, 0]) as [number, number, number],
    sky: [0.5, 0.6, 0.8],
    exposure: 1,
    night: 0,
    points,
    pointCount: 1,
    spheres,
    spots: {
      position: new Float32Array([...at(view, [-2, 1, 7]), 30]),
      axis: new Float32Array([...turn(view, [0, 0, -1]), 0.9]),
      color: new Float32Array([1, 1, 1, 8]),
      count: 1,
    },
    areas: rectangleIn(view),
    bookAttenuation: false,
  };
}

function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) expect(actual[i]).toBeCloseTo(expected[i], 4);
}

describe('the lights moved into another view (the mirror, a cube face)', () => {
  it('equal the lights built in that view, for a turned camera and for a mirroring one', () => {
    const camera = mat4.lookAt(mat4.create(), [10, 2, -4], [0, 1, 0], [0, 1, 0]);
    const other = mat4.lookAt(mat4.create(), [-3, 5, 8], [1, 0, 2], [0, 1, 0]);
    const mirrored = mat4.multiply(
      mat4.create(),
      camera,
      reflectionThroughPlane(vec3.fromValues(0, 1, 3), vec3.normalize(vec3.create(), [0.2, 0.1, 1])),
    );
    for (const target of [other, mirrored]) {
      const moved = lightsInView(lightsIn(camera), camera, target);
      const built = lightsIn(target);
      expectClose(moved.points, built.points);
      expectClose(moved.spheres, built.spheres);
      expectClose(moved.spots.position, built.spots.position);
      expectClose(moved.spots.axis, built.spots.axis);
      expectClose(moved.directional[0].direction, built.directional[0].direction);
      expectClose(moved.up, built.up);
      expectClose(moved.areas.side, built.areas.side);
      // The same corners; under the mirror two are swapped so the winding keeps its side.
      const corners = (a: FrameLights['areas']) =>
        [0, 1, 2, 3].map((k) =>
          [...a.corners.subarray(3 * k, 3 * k + 3)]
            .map((x) => (Math.abs(x) < 5e-4 ? 0 : x).toFixed(3))
            .join(),
        );
      expect(corners(moved.areas).sort()).toEqual(corners(built.areas).sort());
      expect(winding(moved.areas)).toBe(winding(lightsIn(camera).areas));
    }
  });

  it('refills the last result in place to the same values a fresh call gives (no new arrays per frame)', () => {
    const camera = mat4.lookAt(mat4.create(), [10, 2, -4], [0, 1, 0], [0, 1, 0]);
    const first = mat4.lookAt(mat4.create(), [-3, 5, 8], [1, 0, 2], [0, 1, 0]);
    const second = mat4.lookAt(mat4.create(), [4, 3, -9], [0, 2, 1], [0, 1, 0]);
    const lights = lightsIn(camera);
    const reused = lightsInView(lights, camera, first);
    const arrays = [reused.points, reused.spheres, reused.spots.position, reused.areas.corners, reused.up];
    const again = lightsInView(lights, camera, second, reused);
    expect(again).toBe(reused);
    const after = [again.points, again.spheres, again.spots.position, again.areas.corners, again.up];
    after.forEach((array, i) => {
      expect(array).toBe(arrays[i]);
    });
    const fresh = lightsInView(lights, camera, second);
    expectClose(again.points, fresh.points);
    expectClose(again.spheres, fresh.spheres);
    expectClose(again.spots.position, fresh.spots.position);
    expectClose(again.spots.axis, fresh.spots.axis);
    expectClose(again.areas.corners, fresh.areas.corners);
    expectClose(again.areas.side, fresh.areas.side);
    expectClose(again.directional[0].direction, fresh.directional[0].direction);
    expectClose(again.up, fresh.up);
    // The frame's own lights are left as they were.
    expectClose(lights.points, lightsIn(camera).points);
  });
});
