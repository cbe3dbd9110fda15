import { mat4, vec3 } from 'gl-matrix';
import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import { Framebuffer } from '../../gl/framebuffer';
import type { DrawBatch, Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { MeshArrays } from '../gpu-mesh';
import { lodViewer } from '../impostors/forest-lod';
import { ImpostorRefresher } from '../impostors/impostor-refresh';
import { treeGroupOf } from '../impostors/tree-groups';
import pictureFragment from '../shaders/billboard-tree.frag.glsl?raw';
import captureFragment from '../shaders/tree-capture.frag.glsl?raw';
import captureVertex from '../shaders/tree-capture.vert.glsl?raw';
import groupVertex from '../shaders/tree-group.vert.glsl?raw';
import { usePictureProgram } from './picture-program';

/** The view of the trees in far groups (render/frame-plan.ts defines it). */
export const treeGroupViewName = 'treeGroups';

/** The atlas: 16 × 16 tiles of 128 texels, one tile a group. */
const tileSize = 128;
const tilesAcross = 16;
const atlasSize = tileSize * tilesAcross;

/** A group's picture: its tile, and the quad it goes on (centre and half axes). */
interface GroupPicture {
  tile: number;
  centre: vec3;
  axisX: vec3;
  axisY: vec3;
}

/** One group's trees this frame: their matrices and the sphere round them. */
interface GroupTrees {
  id: string;
  matrices: number[];
  centre: vec3;
  radius: number;
}

/**
 * On-the-fly impostors (book chapter 9, 9.2 Billboarding, on-the-fly billboarding): the trees of each
 * far group (render/impostors/tree-groups.ts) rendered into a tile of a texture atlas from the current
 * eye, through a camera that just holds the group's bounding sphere, then drawn as one quad through the
 * group's centre facing the direction the picture was taken from, instead of its trees. A picture is
 * taken again when that direction and the current one differ by more than `impostorRefreshAngle` degrees
 * (render/impostors/impostor-refresh.ts); `refreshedThisFrame` counts the pictures taken this frame.
 */
export class TreeGroupPass implements Pass<{ groups: ViewRef; scene: TargetRef }> {
  readonly name = 'tree-groups';
  /** Pictures taken in the last frame (state().render.impostors.refreshedThisFrame). */
  refreshedThisFrame = 0;
  /** Groups drawn as pictures in the last frame. */
  groupsDrawn = 0;
  private readonly context: GLContext;
  private readonly refresher = new ImpostorRefresher();
  private readonly pictures = new Map<string, GroupPicture>();
  private atlas: Framebuffer | null = null;
  private readonly instances: Buffer;
  private capacity = 1;
  private readonly arrays = new Map<string, MeshArrays>();
  private readonly view = mat4.create();
  private readonly projection = mat4.create();
  private readonly capture = mat4.create();

  constructor(context: GLContext) {
    this.context = context;
    this.instances = new Buffer(context, { data: new Float32Array(16), usage: 'dynamic' });
  }

  setup(b: PassBuilder) {
    const scene = b.write('scene.color');
    b.write('scene.depth');
    return { groups: b.view(treeGroupViewName), scene };
  }

  execute(frame: Frame, { groups, scene }: { groups: ViewRef; scene: TargetRef }): void {
    this.refreshedThisFrame = 0;
    this.groupsDrawn = 0;
    const view = groups.view;
    const crown = view.batches.find((batch) => batch.item.mesh.name === 'tree.crown');
    const trunk = view.batches.find((batch) => batch.item.mesh.name === 'tree.trunk');
    if (!crown || crown.count === 0) return;
    const eye = lodViewer(view.camera.view).eye;
    const found = groupTrees(crown);
    const refreshed = this.refresher.update(
      found.map((group) => ({
        id: group.id,
        direction: [group.centre[0] - eye[0], group.centre[1] - eye[1], group.centre[2] - eye[2]],
      })),
      frame.settings.impostorRefreshAngle,
    );
    const { state } = frame.context;
    const gl = state.gl;
    if (refreshed.length > 0) {
      const byId = new Map(found.map((group) => [group.id, group]));
      const atlas = this.ensureAtlas();
      atlas.bind();
      gl.enable(gl.SCISSOR_TEST);
      for (const id of refreshed)
        this.takePicture(frame, byId.get(id)!, eye, view.camera.view, [trunk, crown]);
      gl.disable(gl.SCISSOR_TEST);
      this.refreshedThisFrame = refreshed.length;
      scene.target.bind();
    }
    const srgb = !frame.settings.displaySpace && crown.item.material.baseColorSpace === 'srgb';
    const program = usePictureProgram(frame, view.camera.viewProjection, this.atlas!.color!, {
      name: 'tree-group',
      vertex: groupVertex,
      fragment: pictureFragment,
      defines: { SRGB_PICTURE: srgb },
    });
    state.bindVertexArray(null);
    for (const group of found) {
      const picture = this.pictures.get(group.id)!;
      const [x, y] = [picture.tile % tilesAcross, Math.floor(picture.tile / tilesAcross)];
      program.setVec3('uCentre', picture.centre as Float32Array);
      program.setVec3('uAxisX', picture.axisX as Float32Array);
      program.setVec3('uAxisY', picture.axisY as Float32Array);
      program.setVec4('uTile', [
        x / tilesAcross,
        y / tilesAcross,
        (x + 1) / tilesAcross,
        (y + 1) / tilesAcross,
      ]);
      state.drawArrays(gl.TRIANGLES, 6);
    }
    this.groupsDrawn = found.length;
  }

  /** Renders the group's trees into its tile from `eye`, and keeps the quad the picture goes on. */
  private takePicture(
    frame: Frame,
    group: GroupTrees,
    eye: readonly number[],
    cameraView: ArrayLike<number>,
    meshes: (DrawBatch | undefined)[],
  ) {
    const { state } = frame.context;
    const gl = state.gl;
    let picture = this.pictures.get(group.id);
    if (!picture) {
      if (this.pictures.size >= tilesAcross * tilesAcross)
        throw new Error(`tree groups: more than ${tilesAcross * tilesAcross} far groups (the atlas is full)`);
      picture = {
        tile: this.pictures.size,
        centre: vec3.create(),
        axisX: vec3.create(),
        axisY: vec3.create(),
      };
      this.pictures.set(group.id, picture);
    }
    const distance = vec3.distance(group.centre, eye as vec3);
    const radius = Math.min(group.radius, 0.95 * distance);
    const half = Math.asin(radius / distance);
    const direction = vec3.sub(vec3.create(), group.centre, eye as vec3);
    const up: vec3 = Math.abs(direction[1]) > 0.99 * distance ? [0, 0, -1] : [0, 1, 0];
    mat4.lookAt(this.view, eye as vec3, group.centre, up);
    mat4.perspective(this.projection, 2 * half, 1, Math.max(0.1, distance - radius), distance + radius);
    mat4.multiply(this.capture, this.projection, this.view);
    // The quad through the centre, across the view: half as wide as the frustum is there.
    const size = distance * Math.tan(half);
    vec3.copy(picture.centre, group.centre);
    vec3.set(picture.axisX, this.view[0] * size, this.view[4] * size, this.view[8] * size);
    vec3.set(picture.axisY, this.view[1] * size, this.view[5] * size, this.view[9] * size);
    const [x, y] = [picture.tile % tilesAcross, Math.floor(picture.tile / tilesAcross)];
    const tile = { x: x * tileSize, y: y * tileSize, width: tileSize, height: tileSize };
    state.setViewport(tile);
    gl.scissor(tile.x, tile.y, tile.width, tile.height);
    state.prepareClear();
    state.setClearColor(0, 0, 0, 0);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    state.applyPipeline({
      depthTest: true,
      depthWrite: true,
      depthFunc: 'less',
      cullFace: 'none',
      blend: null,
      stencil: null,
    });
    const matrices = new Float32Array(group.matrices);
    if (group.matrices.length / 16 > this.capacity) {
      this.capacity = group.matrices.length / 16;
      this.instances.update(matrices);
    } else this.instances.write(matrices);
    const program = frame.programs.get({
      name: 'tree-capture',
      vertex: captureVertex,
      fragment: captureFragment,
    });
    program.use();
    program.setMat4('uCapture', this.capture as Float32Array);
    // The sun's direction back in world space (the frame's lights are in the camera's view space).
    const towards = [0, 1, 0];
    const sun = frame.lights?.directional[0];
    if (sun) {
      const m = cameraView;
      for (let i = 0; i < 3; i++)
        towards[i] =
          m[4 * i] * sun.direction[0] + m[4 * i + 1] * sun.direction[1] + m[4 * i + 2] * sun.direction[2];
    }
    program.setVec3('uTowardsSun', towards);
    for (const batch of meshes) {
      if (!batch) continue;
      let arrays = this.arrays.get(batch.item.mesh.name);
      if (!arrays) {
        arrays = batch.item.mesh.withInstances(this.instances);
        this.arrays.set(batch.item.mesh.name, arrays);
      }
      program.setVec3('uColour', batch.item.material.baseColor);
      arrays.triangles.bind();
      state.drawElements(
        gl.TRIANGLES,
        batch.item.mesh.triangleIndexCount,
        batch.item.mesh.indexType,
        group.matrices.length / 16,
      );
    }
    state.bindVertexArray(null);
  }

  private ensureAtlas(): Framebuffer {
    if (!this.atlas) this.atlas = new Framebuffer(this.context, { width: atlasSize, height: atlasSize });
    return this.atlas;
  }
}

/** The trees of the view by group, with the sphere round each group's trees (their feet to their tops). */
function groupTrees(crown: DrawBatch): GroupTrees[] {
  const byId = new Map<string, GroupTrees & { tops: number[][] }>();
  const m = crown.matrices;
  for (let i = 0; i < crown.count; i++) {
    const o = 16 * i;
    const id = treeGroupOf(m[o + 12], m[o + 14]);
    let group = byId.get(id);
    if (!group) {
      group = { id, matrices: [], centre: vec3.create(), radius: 0, tops: [] };
      byId.set(id, group);
    }
    for (let k = 0; k < 16; k++) group.matrices.push(m[o + k]);
    // The instance's uniform scale is the tree's height (race/trees.ts).
    const height = Math.hypot(m[o], m[o + 1], m[o + 2]);
    group.tops.push([m[o + 12], m[o + 13], m[o + 14], height]);
  }
  const out: GroupTrees[] = [];
  for (const group of byId.values()) {
    const [lo, hi] = [
      [Infinity, Infinity, Infinity],
      [-Infinity, -Infinity, -Infinity],
    ];
    for (const [x, y, z, h] of group.tops)
      for (const [px, py, pz] of [
        [x - 0.5 * h, y, z - 0.5 * h],
        [x + 0.5 * h, y + h, z + 0.5 * h],
      ])
        [px, py, pz].forEach((p, k) => {
          lo[k] = Math.min(lo[k], p);
          hi[k] = Math.max(hi[k], p);
        });
    vec3.set(group.centre, (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    group.radius = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2;
    out.push({ id: group.id, matrices: group.matrices, centre: group.centre, radius: group.radius });
  }
  // In a fixed order (the cells' ids): the same frame draws the same way.
  return out.sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
}
