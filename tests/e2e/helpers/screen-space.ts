import { mat4, vec4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import type { ClientState } from '../../../packages/client/src/test-hook';

/** A canvas pixel, y down from the top. */
export interface Pixel {
  x: number;
  y: number;
}

/** The canvas pixel a world point lands on in the last frame (y down), and whether it is in front of the eye. */
export function pixelOf(state: ClientState, point: readonly number[]): Pixel & { inFront: boolean } {
  const clip = vec4.transformMat4(
    vec4.create(),
    [point[0], point[1], point[2], 1],
    state.camera.viewProjection,
  );
  return {
    x: Math.floor(((clip[0] / clip[3] + 1) / 2) * state.canvas.width),
    y: Math.floor(((1 - clip[1] / clip[3]) / 2) * state.canvas.height),
    inFront: clip[3] > 0,
  };
}

/**
 * The world point at the centre of canvas pixel (x, y) on the plane where coordinate `axis` (0 x,
 * 1 y, 2 z) equals `value`: the ray through the pixel, from the near plane to the far, cut there.
 */
export function pointOnPlaneAt(
  state: ClientState,
  x: number,
  y: number,
  axis: 0 | 1 | 2,
  value: number,
): [number, number, number] {
  const inverse = mat4.invert(mat4.create(), state.camera.viewProjection as unknown as mat4);
  if (!inverse) throw new Error("e2e: the camera's view-projection is not invertible");
  const ndc = [((x + 0.5) / state.canvas.width) * 2 - 1, 1 - ((y + 0.5) / state.canvas.height) * 2];
  const at = (z: number) => {
    const p = vec4.transformMat4(vec4.create(), [ndc[0], ndc[1], z, 1], inverse);
    return [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
  };
  const [a, b] = [at(-1), at(1)];
  const t = (value - a[axis]) / (b[axis] - a[axis]);
  const point: [number, number, number] = [
    a[0] + (b[0] - a[0]) * t,
    a[1] + (b[1] - a[1]) * t,
    a[2] + (b[2] - a[2]) * t,
  ];
  point[axis] = value;
  return point;
}

/** The lit scene's linear radiance at a canvas pixel, before tone mapping (`window.nvmc.readScenePixel`). */
export function readScenePixel(page: Page, x: number, y: number): Promise<[number, number, number, number]> {
  return page.evaluate(([px, py]) => window.nvmc!.readScenePixel(px, py), [x, y] as const);
}
