import type { Vec3 } from '@nvmc/core';

/**
 * An equirectangular panorama (an HDR sky, chapter 7's skybox 7.7.3 from a photograph): linear RGB
 * radiance, `width` × `height` texels, row 0 at the zenith, column 0 looking along −z (the texel centres
 * at (i + ½)/width, (j + ½)/height). The same mapping as `equirectDirection` in sky.glsl's twin,
 * shaders/equirect-cube.frag.glsl.
 */
export interface Panorama {
  width: number;
  height: number;
  /** width × height × 3 floats, row by row from the top. */
  rgb: Float32Array;
}

/**
 * The panorama's texture coordinates (u along the horizon, v down from the zenith, both 0…1) of a unit
 * direction: u = ½ + atan2(x, −z)/2π, v = acos(y)/π.
 */
export function equirectUv(d: readonly number[]): [number, number] {
  const u = 0.5 + Math.atan2(d[0], -d[2]) / (2 * Math.PI);
  const v = Math.acos(Math.max(-1, Math.min(1, d[1]))) / Math.PI;
  return [u, v];
}

/** The unit direction at panorama coordinates (u, v): `equirectUv`'s inverse. */
export function equirectDirection(u: number, v: number): Vec3 {
  const azimuth = (u - 0.5) * 2 * Math.PI;
  const polar = v * Math.PI;
  const s = Math.sin(polar);
  return [s * Math.sin(azimuth), Math.cos(polar), -s * Math.cos(azimuth)];
}

/** The panorama's radiance towards a unit direction, bilinear, wrapping round the horizon. */
export function samplePanorama(p: Panorama, d: readonly number[]): [number, number, number] {
  const [u, v] = equirectUv(d);
  const x = u * p.width - 0.5;
  const y = Math.min(p.height - 1, Math.max(0, v * p.height - 0.5));
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const fx = x - x0;
  const fy = y - y0;
  const out: [number, number, number] = [0, 0, 0];
  for (const [dx, dy, w] of [
    [0, 0, (1 - fx) * (1 - fy)],
    [1, 0, fx * (1 - fy)],
    [0, 1, (1 - fx) * fy],
    [1, 1, fx * fy],
  ] as const) {
    const i = (((x0 + dx) % p.width) + p.width) % p.width;
    const j = Math.min(p.height - 1, y0 + dy);
    const k = (j * p.width + i) * 3;
    for (let c = 0; c < 3; c++) out[c] += w * p.rgb[k + c];
  }
  return out;
}
