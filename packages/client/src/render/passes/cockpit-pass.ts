import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import { blendModes } from '../../gl/gl-state';
import { VertexArray } from '../../gl/vertex-array';
import { cockpitLight } from '../cockpit-light';
import {
  cockpitColor,
  cockpitTriangles,
  dashboardTop,
  windshieldBand,
  windshieldTint,
} from '../cockpit-shape';
import type { Frame, Pass, PassBuilder } from '../frame';
import shadedFragment from '../shaders/cockpit-shaded.frag.glsl?raw';
import shadedVertex from '../shaders/cockpit-shaded.vert.glsl?raw';
import bandFragment from '../shaders/windshield-band.frag.glsl?raw';
import bandVertex from '../shaders/windshield-band.vert.glsl?raw';
import { cockpitProgram } from './cockpit-mask-pass';

/**
 * Book client 5.0, last step (chapter 5 ("Turning Vertices into Pixels"), the stencil buffer; §5.3.2
 * "Blending"): the cockpit filled
 * where the stencil says it is, then the windshield's upper band blended over the view ("over"
 * blending, alpha fading downwards) where the stencil is not set, so the tint lies on the glass and
 * never on the pillars. In a lit frame (chapter 6 on) the fill follows the light of the hour and is
 * shaded as a dashboard and pillars (`cockpit-light.ts`, `cockpit-shaded.frag.glsl`); unlit, it is the
 * book's one colour.
 */
const shadedCockpitProgram = { name: 'cockpit-shaded', vertex: shadedVertex, fragment: shadedFragment };

export class CockpitPass implements Pass<null> {
  readonly name = 'cockpit';
  private readonly fill: VertexArray;
  private readonly fillVertexCount: number;
  private readonly band: VertexArray;

  constructor(context: GLContext) {
    const triangles = cockpitTriangles();
    this.fillVertexCount = triangles.length / 2;
    this.fill = new VertexArray(context, {
      attributes: [{ location: 0, buffer: new Buffer(context, { data: triangles }), size: 2 }],
    });
    const bandBuffer = new Buffer(context, { data: windshieldBand() });
    this.band = new VertexArray(context, {
      attributes: [
        { location: 0, buffer: bandBuffer, size: 2, stride: 12, offset: 0 },
        { location: 1, buffer: bandBuffer, size: 1, stride: 12, offset: 8 },
      ],
    });
  }

  setup(b: PassBuilder): null {
    b.read('screen.stencil');
    b.write('screen.color');
    return null;
  }

  execute(frame: Frame): void {
    const { state } = frame.context;
    const gl = state.gl;
    // THE COCKPIT, where the mask is
    state.applyPipeline({ depthTest: false, depthWrite: false, stencil: { mode: 'equal', ref: 1 } });
    const fillProgram = frame.programs.get(frame.lights ? shadedCockpitProgram : cockpitProgram);
    fillProgram.use();
    fillProgram.setVec3('uColor', cockpitColor);
    if (frame.lights) {
      fillProgram.setFloat('uLight', cockpitLight(frame.lights));
      // dashboardTop(x) = a + b·x²: a at x = 0, b from x = 1.
      const a = dashboardTop(0);
      fillProgram.setVec2('uDashboard', [a, dashboardTop(1) - a]);
    }
    this.fill.bind();
    state.drawArrays(gl.TRIANGLES, this.fillVertexCount);

    // THE WINDSHIELD'S UPPER BAND, over the view seen through the glass
    state.applyPipeline({
      depthTest: false,
      depthWrite: false,
      blend: blendModes.over,
      stencil: { mode: 'notEqual', ref: 1 },
    });
    const bandProgram = frame.programs.get({
      name: 'windshield-band',
      vertex: bandVertex,
      fragment: bandFragment,
    });
    bandProgram.use();
    bandProgram.setVec3('uColor', windshieldTint);
    this.band.bind();
    state.drawArrays(gl.TRIANGLES, 6);
  }
}
