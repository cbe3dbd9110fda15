import type { Material } from '@nvmc/scene';
import type { GLContext } from '../../gl/context';
import { Texture } from '../../gl/texture';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import { billboardCamera, billboardFrame } from '../impostors/billboard-frame';
import { lodViewer, treeLevel } from '../impostors/forest-lod';
import { treePicture, treePictureHalfWidth } from '../impostors/tree-picture';
import treeFragment from '../shaders/billboard-tree.frag.glsl?raw';
import treeVertex from '../shaders/billboard-tree.vert.glsl?raw';
import { usePictureProgram } from './picture-program';

/** Trees per draw call: three vec4s each, 192 of the 256 vertex uniform vectors WebGL2 guarantees. */
const treesPerDraw = 64;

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
  private picture: Texture | null = null;
  private pictureKey = '';
  private floats = new Float32Array(0);

  constructor(context: GLContext) {
    this.context = context;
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
    this.ensurePicture(crown.item.material, trunk?.item.material ?? crown.item.material);
    const camera = billboardCamera(view.camera.view);
    if (this.floats.length < crown.count * 12) this.floats = new Float32Array(crown.count * 12 * 2);
    const m = crown.matrices;
    // With the forest's level of detail (`lod`) the view holds the middle trees too: those are clouds.
    const viewer = lodViewer(view.camera.view);
    let count = 0;
    for (let tree = 0; tree < crown.count; tree++) {
      const o = tree * 16;
      const model = m.subarray(o, o + 16);
      if (treeLevel(frame.settings.treeImpostors, model, viewer) !== 'billboard') continue;
      const i = count++;
      const origin = [m[o + 12], m[o + 13], m[o + 14]];
      // The instance's uniform scale is the tree's height (race/trees.ts).
      const height = Math.hypot(m[o], m[o + 1], m[o + 2]);
      const b = billboardFrame(frame.settings.billboardMode, origin, camera);
      this.floats.set([origin[0], origin[1], origin[2], height, ...b.x, 0, ...b.y, 0], i * 12);
    }
    if (count === 0) return;
    const { state } = frame.context;
    const gl = state.gl;
    // The race's colours are sRGB (the picture keeps them so, 8 bits where the eye sees steps); the shader
    // decodes them to linear as the lit pass does, unless the book's display-space look is on.
    const srgb = !frame.settings.displaySpace && crown.item.material.baseColorSpace === 'srgb';
    const program = usePictureProgram(frame, view.camera.viewProjection, this.picture!, {
      name: 'billboard-tree',
      vertex: treeVertex,
      fragment: treeFragment,
      defines: { SRGB_PICTURE: srgb },
    });
    program.setFloat('uHalfWidth', treePictureHalfWidth);
    gl.enable(gl.SAMPLE_ALPHA_TO_COVERAGE);
    state.bindVertexArray(null);
    // At most `treesPerDraw` trees' frames fit the vertex shader's uniforms: one draw per group.
    for (let first = 0; first < count; first += treesPerDraw) {
      const group = Math.min(treesPerDraw, count - first);
      program.setFloatArray('uTrees', this.floats.subarray(first * 12, (first + group) * 12), 4);
      state.drawArrays(gl.TRIANGLES, 6 * group);
    }
    gl.disable(gl.SAMPLE_ALPHA_TO_COVERAGE);
    this.impostorsDrawn = count;
  }

  /** The picture in the race's tree colours (made again if they change). */
  private ensurePicture(crown: Material, trunk: Material): void {
    const key = `${crown.baseColor.join()}|${trunk.baseColor.join()}`;
    if (this.picture && key === this.pictureKey) return;
    this.picture?.dispose();
    const picture = treePicture(crown.baseColor, trunk.baseColor);
    this.picture = new Texture(this.context, {
      width: picture.width,
      height: picture.height,
      data: picture.texels,
      filter: 'linear',
    });
    this.pictureKey = key;
  }
}
