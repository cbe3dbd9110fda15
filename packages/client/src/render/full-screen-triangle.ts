import type { GLContext } from '../gl/context';
import type { PipelineState } from '../gl/gl-state';
import type { Program } from '../gl/program';
import type { Frame } from './frame';
import type { ProgramSpec } from './program-cache';
import fullScreenVertex from './shaders/full-screen.vert.glsl?raw';

/**
 * The one full-screen triangle every full-screen pass draws (post-processing, §10.1.2 uses a full-screen
 * quad; the
 * inspector): three vertices made from gl_VertexID in `shaders/full-screen.vert.glsl`, so no vertex
 * buffer exists at all, and one triangle instead of two avoids the seam along a quad's diagonal.
 */
export class FullScreenTriangle {
  /** The vertex shader to pair with a full-screen fragment shader (it writes `vUv`, 0–1 across the
   * viewport). */
  static readonly vertexShader = fullScreenVertex;
  private readonly context: GLContext;

  constructor(context: GLContext) {
    this.context = context;
  }

  /** Draws it with the program in use, into the bound target and viewport. */
  draw(): void {
    const { state } = this.context;
    state.bindVertexArray(null);
    state.drawArrays(state.gl.TRIANGLES, 3);
  }
}

/** A full-screen pass's pipeline: every pixel once, so no depth test or write, no culling, no stencil. */
const fullScreenPipeline: PipelineState = {
  depthTest: false,
  depthWrite: false,
  cullFace: 'none',
  stencil: null,
};

/**
 * The set-up every full-screen pass shares (chapter 10's post-processing, the full-screen quad of
 * §10.1.2): the full-screen pipeline applied, and the pass's fragment shader, paired with the triangle's
 * vertex shader, in use. The pass then binds its inputs and calls `frame.fullScreen.draw()`.
 */
export function useFullScreenProgram(frame: Frame, spec: Omit<ProgramSpec, 'vertex'>): Program {
  frame.context.state.applyPipeline(fullScreenPipeline);
  const program = frame.programs.get({ ...spec, vertex: FullScreenTriangle.vertexShader });
  program.use();
  return program;
}
