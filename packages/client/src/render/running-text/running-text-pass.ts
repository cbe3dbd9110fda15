import type { GLContext } from '../../gl/context';
import { blendModes } from '../../gl/gl-state';
import { Texture } from '../../gl/texture';
import { isPaint } from '../car-paint';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import runningTextFragment from '../shaders/running-text.frag.glsl?raw';
import runningTextVertex from '../shaders/running-text.vert.glsl?raw';
import { runningTextTexels, scrollOffset } from './running-text';

/** The sign's size (metres) and how high its centre floats over the car's origin. */
const halfSize = [1.6, 0.2] as const;
const height = 1.9;

/**
 * The running text (chapter 7, a self-exercise of 7.11.2 Client): a floating polygon over the player's car with the
 * sign's texture scrolling on it by the race's clock, drawn into the lit scene after the sky (blended,
 * depth-tested, no depth written). Where the camera's view has no player's car (the driver's), nothing.
 */
export class RunningTextPass implements Pass<{ camera: ViewRef }> {
  readonly name = 'runningText';
  /** The sign's world centre in the last frame (null: not drawn), for the tests. */
  lastCenter: [number, number, number] | null = null;
  private readonly texture: Texture;
  /** The part of the strip the sign shows at once (its aspect over the strip's), in texture widths. */
  private readonly window: number;

  constructor(context: GLContext) {
    const texels = runningTextTexels();
    this.texture = new Texture(context, texels);
    this.window = halfSize[0] / halfSize[1] / (texels.width / texels.height);
  }

  setup(b: PassBuilder) {
    b.write('scene.color');
    b.write('scene.depth');
    return { camera: b.view('camera') };
  }

  execute(frame: Frame, { camera }: { camera: ViewRef }): void {
    const view = camera.view;
    const body = view.batches.find(
      (b) => b.count > 0 && b.item.playerCar === true && isPaint(b.item.material.name),
    );
    this.lastCenter = null;
    if (!body) return;
    const m = body.matrices;
    const center: [number, number, number] = [m[12], m[13] + height, m[14]];
    // Facing the camera about the vertical: the sign's right is the camera's right, kept level.
    const v = view.camera.view;
    const right = [v[0], 0, v[8]];
    const length = Math.hypot(right[0], right[2]) || 1;
    frame.context.state.applyPipeline({
      depthTest: true,
      depthWrite: false,
      depthFunc: 'less',
      cullFace: 'none',
      blend: blendModes.over,
      stencil: null,
      polygonOffset: null,
    });
    const program = frame.programs.get({
      name: 'running-text',
      vertex: runningTextVertex,
      fragment: runningTextFragment,
    });
    program.use();
    program.setMat4('uViewProjection', view.camera.viewProjection as Float32Array);
    program.setVec3('uCenter', center);
    program.setVec3('uRight', [right[0] / length, 0, right[2] / length]);
    program.setVec2('uHalfSize', halfSize);
    this.texture.bind(0);
    program.setInt('uText', 0);
    program.setFloat('uScroll', scrollOffset(frame.effects?.time ?? 0));
    program.setFloat('uWindow', this.window);
    program.setFloat('uGlow', 2);
    const { state } = frame.context;
    state.bindVertexArray(null);
    state.drawArrays(state.gl.TRIANGLES, 6);
    this.lastCenter = center;
  }
}
