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

/** Where one item's copies lie in its view's instance buffer, and the vertex arrays reading them there. */
interface InstanceRegion {
  /** The first float of the item's region (16 per copy). */
  offset: number;
  /** Floats the region holds. */
  capacity: number;
  /** Made the first time the item is drawn in this view. */
  arrays: MeshArrays | null;
}

/**
 * The batches and instance data of one view, kept from frame to frame (its arrays are reused): culling
 * the sun's view after the camera's leaves the camera's batches as they were. All the view's model
 * matrices live in one buffer, each item in a region of its own as large as its batch's matrices
 * (every copy it has), so the frame's instances go up in one `bufferSubData` for the view rather than one
 * per item (the GL calls of a frame, bench/RESULTS.md); the regions are laid out again, and the buffer
 * made anew, only when an item has more copies than its region holds (a car joins).
 */
export class ViewBatches {
  readonly batches: DrawBatch[];
  readonly counts: CullingCounts = { drawn: 0, culled: 0 };
  private readonly regions = new Map<DrawItem, InstanceRegion>();
  private readonly context: GLContext | null;
  private instances: Buffer | null = null;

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

  /** The floats of the view's instance buffer (the tests read it); 0 before the first upload. */
  get instanceFloats(): number {
    return this.instances?.length ?? 0;
  }

  /** Uploads every batch's surviving matrices into this view's instance buffer (instanced drawing reads
   * them): copied into each item's region, then sent in one call up to the last copy drawn. */
  upload(): void {
    const context = this.context;
    if (!context) return;
    if (this.needsLayout()) this.layOut(context);
    const instances = this.instances!;
    const data = instances.data as Float32Array;
    let end = 0;
    for (const batch of this.batches) {
      if (batch.count === 0) continue;
      const region = this.regions.get(batch.item)!;
      const floats = batch.count * 16;
      data.set(batch.matrices.subarray(0, floats), region.offset);
      end = Math.max(end, region.offset + floats);
      region.arrays ??= batch.item.mesh.withInstances(instances, region.offset / 16);
      batch.arrays = region.arrays;
    }
    instances.flush(end);
  }

  /** True before the first upload and when a batch holds more copies than its item's region. */
  private needsLayout(): boolean {
    if (this.instances === null) return true;
    for (const batch of this.batches) {
      const region = this.regions.get(batch.item);
      if (!region || batch.matrices.length > region.capacity) return true;
    }
    return false;
  }

  /** One region per item, as large as its batch's matrices, in a buffer made for them all. */
  private layOut(context: GLContext): void {
    for (const region of this.regions.values()) {
      region.arrays?.triangles?.dispose();
      region.arrays?.edges?.dispose();
    }
    this.instances?.dispose();
    this.regions.clear();
    let offset = 0;
    for (const batch of this.batches) {
      this.regions.set(batch.item, { offset, capacity: batch.matrices.length, arrays: null });
      offset += batch.matrices.length;
    }
    this.instances = new Buffer(context, { data: new Float32Array(Math.max(16, offset)), usage: 'dynamic' });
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
