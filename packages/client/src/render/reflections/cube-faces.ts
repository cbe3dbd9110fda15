import { mat4, vec3 } from 'gl-matrix';
import type { CameraMatrices } from '../frame';

/**
 * The six faces of a cube map in GL's order (+x −x +y −y +z −z): the axis each looks along and its up
 * vector (book 7.7.4.1 Computing the Cubemap on-the-fly; the clients' `drawOnReflectionMap` [CODE]: up
 * (0, −1, 0) for the side faces). Drawn with these, a face's framebuffer rows land where GL's cube-map
 * lookup reads them (its face-selection table, `cubeFaceCoordinates`).
 */
export const cubeFaceAxes: readonly { name: string; forward: vec3; up: vec3 }[] = [
  { name: '+x', forward: [1, 0, 0], up: [0, -1, 0] },
  { name: '-x', forward: [-1, 0, 0], up: [0, -1, 0] },
  { name: '+y', forward: [0, 1, 0], up: [0, 0, 1] },
  { name: '-y', forward: [0, -1, 0], up: [0, 0, -1] },
  { name: '+z', forward: [0, 0, 1], up: [0, -1, 0] },
  { name: '-z', forward: [0, 0, -1], up: [0, -1, 0] },
];

/** The names of the dynamic cube map's face views, GL's face order (frame-plan.ts defines them). */
export const cubeFaceViewNames = ['cube+x', 'cube-x', 'cube+y', 'cube-y', 'cube+z', 'cube-z'] as const;

/** The book clients' cube-map camera [CODE]: 90°, square, near 0.1 m, far 300 m. */
export const cubeFaceNear = 0.1;
export const cubeFaceFar = 300;

/** The camera of face `face` (0…5) of a cube map centred at `centre`. */
export function cubeFaceCamera(centre: ArrayLike<number>, face: number): CameraMatrices {
  const axis = cubeFaceAxes[face];
  if (!axis) throw new Error(`render: cube face ${face} is not one of 0…5`);
  const eye = vec3.fromValues(centre[0], centre[1], centre[2]);
  const view = mat4.lookAt(mat4.create(), eye, vec3.add(vec3.create(), eye, axis.forward), axis.up);
  const projection = mat4.perspective(mat4.create(), Math.PI / 2, 1, cubeFaceNear, cubeFaceFar);
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}

/**
 * GL's cube-map lookup of a direction (OpenGL ES 3.0, table 3.21): the face of its major axis and the
 * (s, t) in [0, 1] on it — what a sampler reads for `texture(cube, r)`.
 */
export function cubeFaceCoordinates(r: readonly [number, number, number]): {
  face: number;
  s: number;
  t: number;
} {
  const [x, y, z] = r;
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  const az = Math.abs(z);
  let face: number;
  let sc: number;
  let tc: number;
  let ma: number;
  if (ax >= ay && ax >= az) {
    face = x > 0 ? 0 : 1;
    sc = x > 0 ? -z : z;
    tc = -y;
    ma = ax;
  } else if (ay >= az) {
    face = y > 0 ? 2 : 3;
    sc = x;
    tc = y > 0 ? z : -z;
    ma = ay;
  } else {
    face = z > 0 ? 4 : 5;
    sc = z > 0 ? x : -x;
    tc = -y;
    ma = az;
  }
  return { face, s: (sc / ma + 1) / 2, t: (tc / ma + 1) / 2 };
}
