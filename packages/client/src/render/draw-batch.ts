import type { Program } from '../gl/program';
import type { DrawBatch } from './frame';
import type { ProgramSpec } from './program-cache';
import sceneVertexShader from './shaders/scene.vert.glsl?raw';

/** The vertex shader every scene pass shares (`shaders/scene.vert.glsl`; INSTANCED picks the variant). */
export { sceneVertexShader };

/** A scene pass's program spec: the shared vertex shader, its fragment shader, the instancing variant. */
export function sceneProgram(
  name: string,
  fragment: string,
  instancing: boolean,
  defines: Record<string, boolean | number> = {},
): ProgramSpec {
  return { name, vertex: sceneVertexShader, fragment, defines: { ...defines, INSTANCED: instancing } };
}

const matrix = new Float32Array(16);

/**
 * Draws a batch's culled instances of one of its mesh's vertex arrays (instanced drawing is WebGL2's, not
 * the book's clients'): one
 * instanced call reading the view's instance buffer, or one call per copy with the model matrix as a
 * uniform when instancing is off (to compare the two, and as the book's clients draw).
 */
export function drawBatch(
  program: Program,
  batch: DrawBatch,
  part: 'triangles' | 'edges',
  instancing: boolean,
): void {
  const mesh = batch.item.mesh;
  if (batch.count === 0) return;
  const state = program.context.state;
  const gl = state.gl;
  const mode = part === 'triangles' ? gl.TRIANGLES : gl.LINES;
  const count = part === 'triangles' ? mesh.triangleIndexCount : mesh.edgeIndexCount;
  if (instancing) {
    if (!batch.arrays)
      throw new Error(
        `render: batch "${mesh.name}" has no instance data: its view was culled without instancing`,
      );
    const vertexArray = batch.arrays[part];
    if (!vertexArray) return;
    vertexArray.bind();
    state.drawElements(mode, count, mesh.indexType, batch.count);
    return;
  }
  const vertexArray = mesh.plain[part];
  if (!vertexArray) return;
  vertexArray.bind();
  for (let i = 0; i < batch.count; i++) {
    matrix.set(batch.matrices.subarray(i * 16, i * 16 + 16));
    program.setMat4('uModelMatrix', matrix);
    state.drawElements(mode, count, mesh.indexType);
  }
}
