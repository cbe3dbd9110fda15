import type { GLContext } from '../gl/context';
import { Framebuffer } from '../gl/framebuffer';
import type { Program } from '../gl/program';
import type { Texture } from '../gl/texture';
import type { Frame } from './frame';
import cubeFaceDirection from './shaders/cube-face-direction.glsl?raw';

/**
 * The chunk a cube face's fragment shader includes (`#include <cube-face-direction>`), for its program
 * spec's `chunks`: the direction through a point of a face, GL's face table.
 */
export const cubeFaceChunks: Readonly<Record<string, string>> = { 'cube-face-direction': cubeFaceDirection };

/**
 * The framebuffers of the six faces of one mip level of a cube texture, GL's face order
 * (+x −x +y −y +z −z): what a program drawing a cube map face by face renders into (book 7.7.2, cube
 * mapping; the HDR sky's cube, sky/hdri-cube.ts, and the image-based light's levels, ibl/ibl-pass.ts).
 */
export function cubeFaceFramebuffers(context: GLContext, cube: Texture, level = 0): Framebuffer[] {
  return Array.from(
    { length: 6 },
    (_, face) =>
      new Framebuffer(context, {
        attachments: { colors: [{ texture: cube, layer: face, level }], depth: null },
      }),
  );
}

/**
 * Draws the full-screen triangle once into each face of `faces` with `program` in use, its `uFace` set
 * to the face's index: the fragment shader turns its uv into the face's direction
 * (shaders/cube-face-direction.glsl) and writes what the cube holds there.
 */
export function drawCubeFaces(frame: Frame, program: Program, faces: readonly Framebuffer[]): void {
  for (let face = 0; face < 6; face++) {
    faces[face].bind();
    program.setInt('uFace', face);
    frame.fullScreen.draw();
  }
}
