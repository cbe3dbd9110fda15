import type { Material } from '@nvmc/scene';
import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import { Texture } from '../../gl/texture';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import { GpuMesh, type MeshArrays } from '../gpu-mesh';
import { lodViewer, treeLevel } from '../impostors/forest-lod';
import { treeCloud } from '../impostors/tree-cloud';
import treeFragment from '../shaders/billboard-tree.frag.glsl?raw';
import cloudVertex from '../shaders/cloud-tree.vert.glsl?raw';
import { treesViewName } from './billboard-tree-pass';
import { usePictureProgram } from './picture-program';

/**
 * Book client 9.3 (chapter 9, 9.2 Billboarding, "even better trees"): the race's trees as billboard
 * clouds, a few textured planes each cut from the tree's mesh (render/impostors/tree-cloud.ts), drawn
 * instanced into the lit scene after its opaque surfaces, alpha tested as the billboards are. With the
 * forest's level of detail (`treeImpostors=lod`) only the middle-distance trees of the `trees` view are
 * clouds; the far ones are the billboard pass's, the near ones meshes of the camera's view (counted here).
 */
export class CloudTreePass implements Pass<{ trees: ViewRef; camera: ViewRef }> {
  readonly name = 'cloud-trees';
  /** Clouds drawn in the last frame (state().render.impostors.clouds). */
  cloudsDrawn = 0;
  /** Trees drawn as meshes by the camera's view in the last frame (state().render.impostors.meshes). */
  meshesDrawn = 0;
  private readonly context: GLContext;
  private cloud: { mesh: GpuMesh; arrays: MeshArrays; atlas: Texture; key: string } | null = null;
  private readonly instances: Buffer;
  private capacity = 1;
  private matrices = new Float32Array(16);

  constructor(context: GLContext) {
    this.context = context;
    this.instances = new Buffer(context, { data: new Float32Array(16), usage: 'dynamic' });
  }

  setup(b: PassBuilder) {
    b.write('scene.color');
    b.write('scene.depth');
    return { trees: b.view(treesViewName), camera: b.view('camera') };
  }

  execute(frame: Frame, { trees, camera }: { trees: ViewRef; camera: ViewRef }): void {
    const meshes = camera.view.batches.find((batch) => batch.item.mesh.name === 'tree.crown');
    this.meshesDrawn = meshes?.count ?? 0;
    const view = trees.view;
    const crown = view.batches.find((batch) => batch.item.mesh.name === 'tree.crown');
    const trunk = view.batches.find((batch) => batch.item.mesh.name === 'tree.trunk');
    this.cloudsDrawn = 0;
    if (!crown || crown.count === 0) return;
    const viewer = lodViewer(view.camera.view);
    if (this.matrices.length < crown.count * 16) this.matrices = new Float32Array(crown.count * 16 * 2);
    let count = 0;
    for (let tree = 0; tree < crown.count; tree++) {
      const model = crown.matrices.subarray(tree * 16, tree * 16 + 16);
      if (treeLevel(frame.settings.treeImpostors, model, viewer) !== 'cloud') continue;
      this.matrices.set(model, 16 * count++);
    }
    if (count === 0) return;
    const cloud = this.ensureCloud(crown.item.material, trunk?.item.material ?? crown.item.material);
    if (count > this.capacity) {
      this.capacity = count;
      this.instances.update(this.matrices.slice(0, count * 16));
    } else this.instances.write(this.matrices.subarray(0, count * 16));
    const { state } = frame.context;
    const gl = state.gl;
    const srgb = !frame.settings.displaySpace && crown.item.material.baseColorSpace === 'srgb';
    usePictureProgram(frame, view.camera.viewProjection, cloud.atlas, {
      name: 'cloud-tree',
      vertex: cloudVertex,
      fragment: treeFragment,
      defines: { SRGB_PICTURE: srgb },
    });
    gl.enable(gl.SAMPLE_ALPHA_TO_COVERAGE);
    cloud.arrays.triangles.bind();
    state.drawElements(gl.TRIANGLES, cloud.mesh.triangleIndexCount, cloud.mesh.indexType, count);
    state.bindVertexArray(null);
    gl.disable(gl.SAMPLE_ALPHA_TO_COVERAGE);
    this.cloudsDrawn = count;
  }

  /** The cloud's quads and atlas in the race's tree colours (made again if they change). */
  private ensureCloud(crown: Material, trunk: Material) {
    const key = `${crown.baseColor.join()}|${trunk.baseColor.join()}`;
    if (this.cloud && this.cloud.key === key) return this.cloud;
    this.cloud?.atlas.dispose();
    const built = treeCloud(crown.baseColor, trunk.baseColor);
    const mesh =
      this.cloud?.mesh ??
      new GpuMesh(this.context, 'tree.cloud', {
        positions: built.positions,
        uvs: built.uvs,
        indices: built.indices,
      });
    const atlas = new Texture(this.context, {
      width: built.atlas.width,
      height: built.atlas.height,
      data: built.atlas.texels,
      filter: 'linear',
    });
    this.cloud = { mesh, arrays: this.cloud?.arrays ?? mesh.withInstances(this.instances), atlas, key };
    return this.cloud;
  }
}
