import { Buffer } from '../gl/buffer';
import type { GLContext } from '../gl/context';
import type { CameraMatrices, DrawBatch, DrawItem } from './frame';
import type { MeshArrays } from './gpu-mesh';
import type { CullingCounts, SceneCuller } from './scene-culler';

/** What a view needs to know beyond its camera; each view has its own (a mirror drawn in the driver's view
 * has no cockpit). */
export interface ViewOptions {
  /** The cockpit is in the stencil buffer: this view's scene draws only where the stencil is not set (book
   * client 5.0). */
  cockpitMask?: boolean;
  /** The rear mirror's corners in world space, x y z each, counter-clockwise from the eye (book 7.6): the
   * mirror's view carries them, so the pass showing its picture knows where the glass is. */
  mirrorCorners?: readonly (readonly number[])[];
}

/**
 * A view as the frame defines it (ARCHITECTURE.md, "The renderer"): the camera, later the sun (shadow
 * maps, §8.2), a spotlight, the rear mirror, one face of a cube map (§7.7.4.1) — a name, the
 * camera's matrices, how to cull, and its options.
 */
export interface ViewDefinition {
  name: string;
  camera: CameraMatrices;
  /** Test each copy against the view's frustum (else every copy is drawn). */
  frustumCulling: boolean;
  /** Upload the survivors' model matrices for instanced drawing. */
  instancing: boolean;
  /** Items this view draws (all by default). */
  include?: (item: DrawItem) => boolean;
  /** Copies of an included item this view draws, by model matrix (all by default; render/scene-culler.ts). */
  includeInstance?: (item: DrawItem, model: Float32Array) => boolean;
  options?: ViewOptions;
}

/** A view of this frame, culled: its own batches, instance data and counts. */
export interface View {
  readonly name: string;
  readonly camera: CameraMatrices;
  readonly batches: readonly DrawBatch[];
  readonly counts: CullingCounts;
  readonly options: ViewOptions;
}

/** A view's figures in `window.nvmc.state().render.views`. */
export interface ViewFigures {
  name: string;
  objectsDrawn: number;
  objectsCulled: number;
}

const identity = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/**
 * One item's instance data in one view: a buffer of model matrices and the mesh's vertex arrays
 * reading it. The buffer only grows, so a frame that culls more trees does not reallocate it.
 */
class InstanceSlot {
  readonly arrays: MeshArrays;
  private readonly buffer: Buffer;
  private capacity = 1;

  constructor(context: GLContext, item: DrawItem) {
    // One identity matrix until the first upload: a draw never reads past the buffer.
    this.buffer = new Buffer(context, { data: identity.slice(), usage: 'dynamic' });
    this.arrays = item.mesh.withInstances(this.buffer);
  }

  upload(matrices: Float32Array, count: number): void {
    if (count === 0) return;
    if (count > this.capacity) {
      this.capacity = count;
      this.buffer.update(matrices.slice(0, count * 16));
    } else this.buffer.write(matrices.subarray(0, count * 16));
  }
}

/**
 * The batches and instance data of one view, kept from frame to frame (its arrays are reused): culling
 * the sun's view after the camera's leaves the camera's batches as they were.
 */
export class ViewBatches {
  readonly batches: DrawBatch[];
  readonly counts: CullingCounts = { drawn: 0, culled: 0 };
  private readonly slots = new Map<DrawItem, InstanceSlot>();
  private readonly context: GLContext | null;

  /** Without a context the batches are culled on the CPU only (no instance upload): for tests. */
  constructor(items: readonly DrawItem[], context: GLContext | null) {
    this.context = context;
    this.batches = items.map((item) => ({
      item,
      matrices: new Float32Array(Math.max(1, item.instances.length) * 16),
      count: 0,
      arrays: null,
    }));
  }

  /** Uploads every batch's surviving matrices into this view's instance buffers (instanced drawing reads
   * them). */
  upload(): void {
    if (!this.context) return;
    for (const batch of this.batches) {
      if (batch.count === 0) continue;
      let slot = this.slots.get(batch.item);
      if (!slot) {
        slot = new InstanceSlot(this.context, batch.item);
        this.slots.set(batch.item, slot);
      }
      slot.upload(batch.matrices, batch.count);
      batch.arrays = slot.arrays;
    }
  }
}

/**
 * The views of a frame: defined by the frame plan, culled once each on first request by a pass, each
 * into its own `ViewBatches`. A view no pass asks for is not culled.
 */
export class ViewSet {
  private readonly context: GLContext | null;
  private culler: SceneCuller | null = null;
  private readonly kept = new Map<string, ViewBatches>();
  private definitions = new Map<string, ViewDefinition>();
  private readonly culled = new Map<string, View>();

  constructor(context: GLContext | null) {
    this.context = context;
  }

  /** Starts a frame with these views over the culler's items (a new culler, a new race: batches are made
   * anew). */
  begin(culler: SceneCuller | null, definitions: readonly ViewDefinition[]): void {
    if (culler !== this.culler) {
      this.kept.clear();
      this.culler = culler;
    }
    this.definitions = new Map(definitions.map((d) => [d.name, d]));
    this.culled.clear();
  }

  /** True when the frame defines a view of this name. */
  has(name: string): boolean {
    return this.definitions.has(name);
  }

  names(): string[] {
    return [...this.definitions.keys()];
  }

  /** The view `name`, culled now if no pass asked for it yet this frame. */
  get(name: string): View {
    const done = this.culled.get(name);
    if (done) return done;
    const definition = this.definitions.get(name);
    if (!definition)
      throw new Error(`render: no view "${name}" this frame (views: ${this.names().join(', ') || 'none'})`);
    let batches = this.kept.get(name);
    if (!batches) {
      batches = new ViewBatches(this.culler?.items ?? [], this.context);
      this.kept.set(name, batches);
    }
    if (this.culler) {
      this.culler.cull(definition.camera.viewProjection, batches, {
        frustumCulling: definition.frustumCulling,
        include: definition.include,
        includeInstance: definition.includeInstance,
      });
      if (definition.instancing) batches.upload();
    }
    const view: View = {
      name,
      camera: definition.camera,
      batches: this.culler ? batches.batches : [],
      counts: batches.counts,
      options: definition.options ?? {},
    };
    this.culled.set(name, view);
    return view;
  }

  /** The views culled this frame, with their counts. */
  figures(): ViewFigures[] {
    return [...this.culled.values()].map((v) => ({
      name: v.name,
      objectsDrawn: v.counts.drawn,
      objectsCulled: v.counts.culled,
    }));
  }
}
