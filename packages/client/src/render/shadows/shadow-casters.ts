import type { PipelineState } from '../../gl/gl-state';
import type { Program } from '../../gl/program';
import type { Settings } from '../../settings/settings';
import { drawBatch, sceneProgram } from '../draw-batch';
import type { DrawBatch, DrawItem, Frame } from '../frame';
import shadowMapFragment from '../shaders/shadow-map.frag.glsl?raw';

/** The unit a cut-out caster's picture is read from while a shadow map is drawn (nothing else is bound). */
const coverageUnit = 0;

/** True when an item casts through its picture's alpha (exercise 8.6.2 #2, `shadowAlphaTest`). */
export function alphaTestedCaster(item: DrawItem, settings: Pick<Settings, 'shadowAlphaTest'>): boolean {
  return item.coverage !== undefined && settings.shadowAlphaTest;
}

/**
 * The casters of one light view drawn into the bound map (8.2 Shadow Mapping, the shadow pass): the
 * depth-only program, and for a cut-out caster (the glass panel) its alpha-tested variant, which discards
 * the picture's clear texels ("account for the transparency in the shadow pass", exercise 8.6.2 #2). A
 * sheet has no back to keep: cut-out casters are drawn with culling off whatever `pipeline` says.
 */
export function drawShadowCasters(
  frame: Frame,
  batches: readonly DrawBatch[],
  viewProjection: Float32Array,
  defines: Record<string, boolean | number>,
  pipeline: PipelineState,
): void {
  const { settings } = frame;
  const { state } = frame.context;
  // The two programs and pipelines looked up once per view, not per batch (a view draws a dozen batches,
  // and a frame of chapter 8 some thirty views: the lookups' keys were a fair share of its JavaScript).
  let plain: Program | null = null;
  let cutOut: Program | null = null;
  const program = (alphaTest: boolean): Program => {
    const cached = alphaTest ? cutOut : plain;
    if (cached) return cached;
    const found = frame.programs.get(
      sceneProgram('shadowMap', shadowMapFragment, settings.instancing, {
        ...defines,
        ALPHA_TEST: alphaTest,
      }),
    );
    found.use();
    found.setMat4('uViewProjectionMatrix', viewProjection);
    if (alphaTest) cutOut = found;
    else plain = found;
    return found;
  };
  const sheetPipeline: PipelineState = { ...pipeline, cullFace: 'none' };
  for (const batch of batches) {
    if (batch.count === 0) continue;
    const alphaTest = alphaTestedCaster(batch.item, settings);
    const used = program(alphaTest);
    used.use();
    if (alphaTest) {
      batch.item.coverage!.bind(coverageUnit);
      used.setInt('uCoverage', coverageUnit);
    }
    const sheet = batch.item.coverage !== undefined;
    state.applyPipeline(sheet ? sheetPipeline : pipeline);
    drawBatch(used, batch, 'triangles', settings.instancing);
  }
}
