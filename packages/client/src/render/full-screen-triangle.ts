import type { GLContext } from '../gl/context';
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
