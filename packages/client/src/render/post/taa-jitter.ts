import type { CameraMatrices } from '../frame';

/**
 * Temporal antialiasing's sub-pixel jitter (chapter 10's post-processing, beyond the book; chapter 5's
 * aliasing: the off-screen scene has no MSAA): each frame the projection is shifted by a fraction of a
 * pixel from the Halton sequence in bases 2 and 3, so successive frames sample each pixel at different
 * points of its area and their running average is the pixel's coverage.
 */
export const taaSampleCount = 8;

/** The radical inverse of `index` (≥ 1) in `base`: its digits mirrored behind the point (1 → 1/2 in base 2). */
export function halton(index: number, base: number): number {
  if (!(Number.isInteger(index) && index >= 1))
    throw new Error(`taa: Halton index ${index} must be an integer ≥ 1`);
  if (!(Number.isInteger(base) && base >= 2))
    throw new Error(`taa: Halton base ${base} must be an integer ≥ 2`);
  let result = 0;
  let fraction = 1 / base;
  for (let i = index; i > 0; i = Math.floor(i / base)) {
    result += (i % base) * fraction;
    fraction /= base;
  }
  return result;
}

/** Frame `frame`'s offset, pixels, each component in (−0.5, 0.5): Halton (2, 3) from index 1, cycling. */
export function taaJitter(frame: number): [number, number] {
  const index = 1 + (((frame % taaSampleCount) + taaSampleCount) % taaSampleCount);
  return [halton(index, 2) - 0.5, halton(index, 3) - 0.5];
}

/**
 * The camera with its projection shifted by `jitter` pixels on a width × height screen: the clip
 * position gains (2 jx / width, 2 jy / height) · w, so every projected point moves by exactly the jitter.
 */
export function jitteredCamera(
  camera: CameraMatrices,
  jitter: readonly [number, number],
  width: number,
  height: number,
): CameraMatrices {
  const dx = (2 * jitter[0]) / width;
  const dy = (2 * jitter[1]) / height;
  const shift = (m: ArrayLike<number>) => {
    const out = new Float32Array(m as ArrayLike<number>);
    for (let column = 0; column < 4; column++) {
      out[column * 4] += dx * m[column * 4 + 3];
      out[column * 4 + 1] += dy * m[column * 4 + 3];
    }
    return out;
  };
  return {
    view: camera.view,
    projection: shift(camera.projection),
    viewProjection: shift(camera.viewProjection),
  };
}
