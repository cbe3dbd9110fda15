import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import type { StencilFaces } from '../../gl/gl-state';
import { VertexArray } from '../../gl/vertex-array';
import type { Settings } from '../../settings/settings';
import type { Box6, CameraMatrices, DrawItem, Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import type { GpuMesh } from '../gpu-mesh';
import shadowVolumeVertex from '../shaders/shadow-volume.vert.glsl?raw';
import shadowVolumeReceiver from '../shaders/shadow-volume-receive.glsl?raw';
import solidColorFragment from '../shaders/solid-color.frag.glsl?raw';
import type { ViewDefinition } from '../views';
import type { ShadowSource } from './shadow-source';
import { shadowVolumeMesh } from './shadow-volume-mesh';

/** The view of the casters whose volumes are drawn, as `state().render.views` names it. */
export const shadowCastersViewName = 'shadowCasters';

/** How far below the scene's lowest point the volumes reach (their far caps lie under the ground). */
const floorMargin = 0.5;
/** The longest a volume reaches from its caster, metres (a low sun). */
const maxVolumeLength = 300;
/** How far the volume's near cap sits behind the caster's unlit side, metres (its bias, as a shadow map's). */
const nearOffset = 0.1;

/**
 * The cars' and the buildings' volumes (and the tunnels'): the casters the issue names. Not the trees.
 * And the glass panel (exercise 8.6.2 #2): a volume is extruded from the quad's silhouette, its four
 * edges, so its shadow is solid — the stencil count knows nothing of the picture's holes.
 */
export function castsVolume(item: DrawItem): boolean {
  if (item.castsShadow === false) return false;
  const name = item.mesh.name;
  return item.group === 'cars' || name === 'buildings' || name === 'tunnels' || name === 'glassPanel';
}

/** A caster mesh's volume on the GPU: its extrusion geometry, built and uploaded once (`shadow-volume-mesh.ts`). */
interface GpuVolume {
  vertexArray: VertexArray;
  indexCount: number;
}

/**
 * The stencil operations of the count (8.5): z-pass adds the volume faces in front of a pixel's surface
 * (front faces +1, back faces −1), z-fail those behind it (back faces +1, front faces −1; the caps close
 * the volume so the count is right even when the eye is inside one). Wrapping, so a count never sticks
 * at 0 or 255; a pixel with count ≠ 0 is in shadow.
 */
export function volumeStencil(method: Settings['shadowVolumeMethod']): StencilFaces {
  if (method === 'zpass')
    return {
      front: { func: 'always', ref: 0, pass: 'incrWrap' },
      back: { func: 'always', ref: 0, pass: 'decrWrap' },
    };
  return {
    front: { func: 'always', ref: 0, depthFail: 'decrWrap' },
    back: { func: 'always', ref: 0, depthFail: 'incrWrap' },
  };
}

/**
 * Shadow volumes for the sun (8.5 Shadow Volumes), an alternative to its shadow maps for the same scene.
 * Before the frame: the casters' view (`shadowCasters`, not culled by the camera's frustum: a car behind
 * the camera still shades the road in front of it). In the lit pass, which hands it the scene's depth and
 * stencil (`drawVolumes`): the scene is drawn without the sun (`receiverShader`), the volumes counted in
 * the stencil, then the lit pass adds the sun where the count is 0.
 */
export class ShadowVolumePass implements Pass<{ casters: ViewRef | null }>, ShadowSource {
  readonly name = 'shadowVolumes';
  readonly receiverShader = shadowVolumeReceiver;
  private towardsSun: [number, number, number] | null = null;
  private floor = -floorMargin;
  private casters: ViewRef | null = null;
  private readonly volumes = new WeakMap<GpuMesh, GpuVolume>();
  /** Triangles of the volumes drawn last frame (sides and caps, degenerate ones included). */
  lastVolumeTriangles = 0;

  get active(): boolean {
    return this.towardsSun !== null;
  }

  views(
    settings: Settings,
    camera: CameraMatrices,
    towardsSun: readonly [number, number, number] | null,
    sceneBox: Box6,
  ): ViewDefinition[] {
    this.towardsSun = towardsSun && towardsSun[1] > 0 ? [towardsSun[0], towardsSun[1], towardsSun[2]] : null;
    this.floor = sceneBox[1] - floorMargin;
    if (!this.towardsSun) return [];
    return [
      {
        name: shadowCastersViewName,
        camera,
        frustumCulling: false,
        instancing: false,
        include: settings.treesAndLamps
          ? castsVolume
          : (item) => castsVolume(item) && item.group !== 'treesAndLamps',
      },
    ];
  }

  setup(b: PassBuilder): { casters: ViewRef | null } {
    return { casters: this.active ? b.view(shadowCastersViewName) : null };
  }

  execute(_frame: Frame, { casters }: { casters: ViewRef | null }): void {
    // Nothing to draw yet: the volumes need the lit scene's depth (`drawVolumes`, from the lit pass).
    this.casters = casters;
  }

  // THE LIT PASS'S HALF (ShadowSource): the scene without the sun.

  declareReads(): null {
    return null;
  }

  defines(_frame: FrameSetup): Record<string, boolean | number> {
    return { SHADOWS: true };
  }

  bind(): void {}

  release(): void {}

  /**
   * Counts the volumes in the stencil of the target bound (the lit scene, its depth drawn): cleared to 0,
   * every caster's volume drawn without colour or depth writes. The lit pass then adds the sun where the
   * stencil holds 0 (`sunStencil`).
   */
  drawVolumes(frame: Frame, camera: CameraMatrices): void {
    const towardsSun = this.towardsSun;
    const casters = this.casters;
    if (!towardsSun || !casters) return;
    const { context, settings } = frame;
    const { state, gl } = context;
    state.prepareClear();
    gl.clearStencil(0);
    gl.clear(gl.STENCIL_BUFFER_BIT);
    const program = frame.programs.get({
      name: 'shadowVolume',
      vertex: shadowVolumeVertex,
      fragment: solidColorFragment,
    });
    program.use();
    program.setMat4('uViewProjectionMatrix', camera.viewProjection as Float32Array);
    program.setVec3('uTowardsSun', towardsSun);
    program.setFloat('uFloor', this.floor);
    program.setFloat('uMaxLength', maxVolumeLength);
    program.setFloat('uNearOffset', nearOffset);
    program.setVec3('uColor', [0, 0, 0]);
    state.applyPipeline({
      depthTest: true,
      depthWrite: false,
      depthFunc: 'less',
      cullFace: 'none',
      colorWrite: false,
      polygonOffset: null,
      blend: null,
      stencil: volumeStencil(settings.shadowVolumeMethod),
    });
    let triangles = 0;
    const matrix = new Float32Array(16);
    for (const batch of casters.view.batches) {
      if (batch.count === 0) continue;
      const volume = this.volumeOf(context, batch.item.mesh);
      volume.vertexArray.bind();
      for (let i = 0; i < batch.count; i++) {
        matrix.set(batch.matrices.subarray(i * 16, i * 16 + 16));
        program.setMat4('uModelMatrix', matrix);
        state.drawElements(gl.TRIANGLES, volume.indexCount, gl.UNSIGNED_INT);
        triangles += volume.indexCount / 3;
      }
    }
    this.lastVolumeTriangles = triangles;
  }

  private volumeOf(context: GLContext, mesh: GpuMesh): GpuVolume {
    let volume = this.volumes.get(mesh);
    if (!volume) {
      const built = shadowVolumeMesh(mesh.triangles.positions, mesh.triangles.indices);
      volume = {
        vertexArray: new VertexArray(context, {
          attributes: [
            { location: 0, size: 3, buffer: new Buffer(context, { data: built.positions }) },
            { location: 1, size: 3, buffer: new Buffer(context, { data: built.faceNormals }) },
          ],
          indices: new Buffer(context, { kind: 'indices', data: built.indices }),
        }),
        indexCount: built.indices.length,
      };
      this.volumes.set(mesh, volume);
    }
    return volume;
  }
}

/** The stencil test of the sun's pass after the count: only where no volume covers the pixel. */
export const sunStencil = { mode: 'equal', ref: 0 } as const;
