import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import { VertexArray } from '../../gl/vertex-array';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import triangleFragment from '../shaders/triangle.frag.glsl?raw';
import triangleVertex from '../shaders/triangle.vert.glsl?raw';

/**
 * The book's first client (client 2.0, chapter 2): one vertex buffer with three vertices in clip
 * space, a trivial program, one draw call. No camera, no depth: the triangle is where its coordinates
 * say on the screen.
 */
export class TrianglePass implements Pass<null> {
  readonly name = 'triangle';
  private readonly vertexArray: VertexArray;

  constructor(context: GLContext) {
    // x, y per vertex, as the book's first listing; a colour per vertex, interpolated across.
    const positions = new Buffer(context, { data: new Float32Array([-0.6, -0.6, 0.6, -0.6, 0, 0.6]) });
    const colors = new Buffer(context, { data: new Float32Array([1, 0.2, 0.2, 0.2, 1, 0.2, 0.2, 0.4, 1]) });
    this.vertexArray = new VertexArray(context, {
      attributes: [
        { location: 0, buffer: positions, size: 2 },
        { location: 1, buffer: colors, size: 3 },
      ],
    });
  }

  setup(b: PassBuilder, frame: FrameSetup): null {
    b.write('screen.color', { clear: frame.clearColor });
    return null;
  }

  execute(frame: Frame): void {
    const { state } = frame.context;
    state.applyPipeline({ depthTest: false, depthWrite: false });
    frame.programs.get({ name: 'triangle', vertex: triangleVertex, fragment: triangleFragment }).use();
    this.vertexArray.bind();
    state.drawArrays(state.gl.TRIANGLES, 3);
  }
}
