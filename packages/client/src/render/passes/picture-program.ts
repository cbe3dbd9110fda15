import type { ReadonlyMat4 } from 'gl-matrix';
import type { PipelineState } from '../../gl/gl-state';
import type { Program } from '../../gl/program';
import type { Frame } from '../frame';
import type { ProgramSpec } from '../program-cache';

/** Pictures stand in for opaque things: depth-tested and written, both faces (a quad may face away). */
const picturePipeline: PipelineState = {
  depthTest: true,
  depthWrite: true,
  depthFunc: 'less',
  cullFace: 'none',
  blend: null,
  stencil: null,
};

/**
 * The set-up chapter 9's picture passes share (billboard trees, billboard clouds of trees and cars, the
 * on-the-fly impostors of tree groups): the opaque picture pipeline, the pass's program in use with its
 * picture on unit 0 and the camera's view-projection, and the frame's light as the pictures take it —
 * the ambient and the sum of the directional lights' irradiance, one light for the whole picture (the
 * book's billboards are lit as one surface).
 */
export function usePictureProgram(
  frame: Frame,
  viewProjection: ReadonlyMat4,
  picture: { bind(unit: number): void },
  spec: ProgramSpec,
): Program {
  frame.context.state.applyPipeline(picturePipeline);
  const program = frame.programs.get(spec);
  program.use();
  picture.bind(0);
  program.setInt('uPicture', 0);
  program.setMat4('uViewProjection', viewProjection as Float32Array);
  const lights = frame.lights;
  program.setVec3('uAmbient', lights?.ambient ?? [0.3, 0.3, 0.3]);
  const sun = [0, 0, 0];
  for (const light of lights?.directional ?? []) for (let c = 0; c < 3; c++) sun[c] += light.irradiance[c];
  program.setVec3('uSunIrradiance', sun);
  return program;
}
