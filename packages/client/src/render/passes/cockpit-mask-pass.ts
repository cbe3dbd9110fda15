import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import { VertexArray } from '../../gl/vertex-array';
import { cockpitTriangles } from '../cockpit-shape';
import type { Frame, Pass, PassBuilder } from '../frame';
import clipSpaceVertex from '../shaders/clip-space.vert.glsl?raw';
import solidColorFragment from '../shaders/solid-color.frag.glsl?raw';

/** The cockpit's fill program (mask and colour): clip-space positions, one colour. */
export const cockpitProgram = { name: 'cockpit', vertex: clipSpaceVertex, fragment: solidColorFragment };

/**
 * Book client 5.0, first step (chapter 5 ("Turning Vertices into Pixels"), the stencil buffer): the
 * cockpit written into the screen's
 * stencil (1 where it covers the screen, 0 elsewhere: this pass clears it) before the scene, colour and
 * depth untouched; the driver's view then draws only where the stencil is not 1, so nothing is shaded
 * behind the dashboard and the pillars.
 */
export class CockpitMaskPass implements Pass<null> {
  readonly name = 'cockpit-mask';
  private readonly vertexArray: VertexArray;
  private readonly vertexCount: number;

  constructor(context: GLContext) {
    const triangles = cockpitTriangles();
    this.vertexCount = triangles.length / 2;
    this.vertexArray = new VertexArray(context, {
      attributes: [{ location: 0, buffer: new Buffer(context, { data: triangles }), size: 2 }],
    });
  }

  setup(b: PassBuilder): null {
    b.write('screen.stencil', { clear: 0 });
    return null;
  }

  execute(frame: Frame): void {
    const { state } = frame.context;
    state.applyPipeline({
      depthTest: false,
      depthWrite: false,
      colorWrite: false,
      stencil: { mode: 'write', ref: 1 },
    });
    const program = frame.programs.get(cockpitProgram);
    program.use();
    program.setVec3('uColor', [0, 0, 0]);
    this.vertexArray.bind();
    state.drawArrays(state.gl.TRIANGLES, this.vertexCount);
  }
}
