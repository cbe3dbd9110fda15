import type { GLContext } from '../../gl/context';
import { DataTexture } from '../../gl/data-texture';
import { Texture } from '../../gl/texture';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import { billboardCamera, billboardFrame } from '../impostors/billboard-frame';
import { treePicture, treePictureHalfWidth } from '../impostors/tree-picture';
import { litBaseColor } from '../lighting/colour-space';
import treeFragment from '../shaders/billboard-tree.frag.glsl?raw';
import treeVertex from '../shaders/billboard-tree.vert.glsl?raw';

/** The view of the trees the billboards stand for (render/frame-plan.ts defines it). */
export const treesViewName = 'trees';

/**
 * Book client 9.2 (chapter 9, 9.2 Billboarding, "better trees"): every tree of the race drawn as one
 * billboard instead of its trunk and crown, into the lit scene after its opaque surfaces, alpha tested and
 * writing depth. Its frame is axis-aligned (turning about the vertical), parallel to the view plane or
 * spherical (`billboardMode`); the trees are those the `trees` view kept after frustum culling.
 */
export class BillboardTreePass implements Pass<{ trees: ViewRef }> {
  readonly name = 'billboard-trees';
  /** Billboards drawn in the last frame (state().render.impostors.billboards). */
  impostorsDrawn = 0;
  private readonly context: GLContext;
  private readonly data: DataTexture;
  private picture: Texture | null = null;
  private pictureKey = '';
  private floats = new Float32Array(0);

  constructor(context: GLContext) {
    this.context = context;
    this.data = new DataTexture(context, { format: 'rgba32f', width: 1024 });
  }

  setup(b: PassBuilder) {
    b.write('scene.color');
    b.write('scene.depth');
    return { trees: b.view(treesViewName) };
  }

  execute(frame: Frame, { trees }: { trees: ViewRef }): void {
    const view = trees.view;
    const crown = view.batches.find((batch) => batch.item.mesh.name === 'tree.crown');
    const trunk = view.batches.find((batch) => batch.item.mesh.name === 'tree.trunk');
    this.impostorsDrawn = 0;
    if (!crown || crown.count === 0) return;
    this.ensurePicture(frame, crown.item.material, trunk?.item.material ?? crown.item.material);
    const camera = billboardCamera(view.camera.view);
    const count = crown.count;
    if (this.floats.length < count * 12) this.floats = new Float32Array(count * 12 * 2);
    const m = crown.matrices;
    for (let i = 0; i < count; i++) {
      const o = i * 16;
      const origin = [m[o + 12], m[o + 13], m[o + 14]];
      // The instance's uniform scale is the tree's height (race/trees.ts).
      const height = Math.hypot(m[o], m[o + 1], m[o + 2]);
      const b = billboardFrame(frame.settings.billboardMode, origin, camera);
      this.floats.set([origin[0], origin[1], origin[2], height, ...b.x, 0, ...b.y, 0], i * 12);
    }
    this.data.upload(this.floats, count * 12);
    const { state } = frame.context;
    const gl = state.gl;
    state.applyPipeline({
      depthTest: true,
      depthWrite: true,
      depthFunc: 'less',
      cullFace: 'none',
      blend: null,
      stencil: null,
    });
    const program = frame.programs.get({
      name: 'billboard-tree',
      vertex: treeVertex,
      fragment: treeFragment,
    });
    program.use();
    // Uploading binds unit 0: the picture goes to unit 1 afterwards.
    this.data.bind(0);
    this.picture!.bind(1);
    program.setInt('uTrees', 0);
    program.setInt('uPicture', 1);
    program.setMat4('uViewProjection', view.camera.viewProjection as Float32Array);
    program.setFloat('uHalfWidth', treePictureHalfWidth);
    const lights = frame.lights;
    program.setVec3('uAmbient', lights?.ambient ?? [0.3, 0.3, 0.3]);
    const sun = [0, 0, 0];
    for (const light of lights?.directional ?? []) for (let c = 0; c < 3; c++) sun[c] += light.irradiance[c];
    program.setVec3('uSunIrradiance', sun);
    gl.enable(gl.SAMPLE_ALPHA_TO_COVERAGE);
    state.bindVertexArray(null);
    state.drawArrays(gl.TRIANGLES, 6 * count);
    gl.disable(gl.SAMPLE_ALPHA_TO_COVERAGE);
    this.impostorsDrawn = count;
  }

  /** The picture in the race's tree colours (made again when they change: the display-space look). */
  private ensurePicture(frame: Frame, crown: Parameters<typeof litBaseColor>[0], trunk: typeof crown): void {
    const display = frame.settings.displaySpace;
    const crownColour = litBaseColor(crown, display);
    const trunkColour = litBaseColor(trunk, display);
    const key = `${crownColour.join()}|${trunkColour.join()}`;
    if (this.picture && key === this.pictureKey) return;
    this.picture?.dispose();
    const picture = treePicture(crownColour, trunkColour);
    this.picture = new Texture(this.context, {
      width: picture.width,
      height: picture.height,
      data: picture.texels,
      filter: 'linear',
    });
    this.pictureKey = key;
  }
}
