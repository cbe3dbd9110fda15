import { drawBatch, sceneProgram } from '../draw-batch';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import solidColorFragment from '../shaders/solid-color.frag.glsl?raw';

/**
 * The edges of every item drawn as lines over the filled geometry (chapter 5 ("Turning Vertices into
 * Pixels"), the depth buffer). The
 * filled triangles were pushed back with polygon offset by the flat pass, so lines lying on them pass a
 * LEQUAL depth test instead of stitching in and out of the surface.
 */
export class WireframePass implements Pass<{ camera: ViewRef }> {
  readonly name = 'wireframe';

  setup(b: PassBuilder) {
    b.read('screen.depth');
    if (b.written('screen.stencil')) b.read('screen.stencil');
    b.write('screen.color');
    return { camera: b.view('camera') };
  }

  execute(frame: Frame, { camera }: { camera: ViewRef }): void {
    const { state } = frame.context;
    const { settings } = frame;
    const view = camera.view;
    state.applyPipeline({
      depthTest: settings.depthTest,
      depthWrite: false,
      depthFunc: 'lequal',
      polygonOffset: null,
      stencil: view.options.cockpitMask ? { mode: 'notEqual', ref: 1 } : null,
    });
    const program = frame.programs.get(sceneProgram('wireframe', solidColorFragment, settings.instancing));
    program.use();
    program.setMat4('uViewProjectionMatrix', view.camera.viewProjection as Float32Array);
    for (const batch of view.batches) {
      if (!batch.item.mesh.hasEdges || batch.count === 0) continue;
      program.setVec3('uColor', batch.item.edgeColor);
      drawBatch(program, batch, 'edges', settings.instancing);
    }
  }
}
