import { drawBatch, sceneProgram } from '../draw-batch';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import flatFragmentShader from '../shaders/flat.frag.glsl?raw';

export interface FlatPassOptions {
  /**
   * Polygon offset [factor, units] applied to the filled triangles so the wireframe drawn afterwards on
   * the same surfaces wins the depth test (chapter 5 ("Turning Vertices into Pixels"), the depth buffer
   * and polygon offset).
   */
  polygonOffset?: [number, number];
  /** Direction towards the fixed light (world space, need not be unit length). */
  lightDirection?: [number, number, number];
}

/**
 * Filled geometry in one colour per item (book clients 3.0–5.0), into the screen's colour and depth,
 * which it clears first (the background colour, the far plane). With the `directionalLight` setting
 * each face is shaded by a fixed light, so the sides of buildings and cars read in perspective views
 * (Phong lighting arrives with §6.9). The face normal comes from the screen-space derivatives of
 * the world position (`shaders/face-normal.glsl`), so every face is flat, as in the book's figures.
 */
export class FlatPass implements Pass<{ camera: ViewRef }> {
  readonly name = 'flat';
  private readonly polygonOffset: [number, number];
  private readonly lightDirection: [number, number, number];

  constructor({ polygonOffset = [1, 1], lightDirection = [0.35, 0.85, 0.4] }: FlatPassOptions = {}) {
    this.polygonOffset = polygonOffset;
    const length = Math.hypot(...lightDirection);
    this.lightDirection = [
      lightDirection[0] / length,
      lightDirection[1] / length,
      lightDirection[2] / length,
    ];
  }

  setup(b: PassBuilder, frame: FrameSetup) {
    b.write('screen.color', { clear: frame.clearColor });
    b.write('screen.depth', { clear: 1 });
    const camera = b.view('camera');
    if (b.written('screen.stencil')) b.read('screen.stencil');
    return { camera };
  }

  execute(frame: Frame, { camera }: { camera: ViewRef }): void {
    const { state } = frame.context;
    const { settings } = frame;
    const view = camera.view;
    const program = frame.programs.get(
      sceneProgram('flat', flatFragmentShader, settings.instancing, {
        DIRECTIONAL_LIGHT: settings.directionalLight,
      }),
    );
    program.use();
    program.setMat4('uViewProjectionMatrix', view.camera.viewProjection as Float32Array);
    if (settings.directionalLight) program.setVec3('uLightDirection', this.lightDirection);
    for (const batch of view.batches) {
      if (batch.count === 0) continue;
      const bias = batch.item.depthBias ?? 1;
      state.applyPipeline({
        depthTest: settings.depthTest,
        depthWrite: true,
        depthFunc: 'less',
        cullFace: settings.backFaceCulling ? 'back' : 'none',
        polygonOffset: [this.polygonOffset[0] * bias, this.polygonOffset[1] * bias],
        // Not behind the cockpit (book client 5.0): the stencil holds 1 where the cockpit is.
        stencil: view.options.cockpitMask ? { mode: 'notEqual', ref: 1 } : null,
      });
      program.setVec3('uColor', batch.item.material.baseColor);
      drawBatch(program, batch, 'triangles', settings.instancing);
    }
  }
}
