import type { mat4 } from 'gl-matrix';
import { Bvh } from './culling/bvh';
import { Frustum } from './culling/frustum';
import type { Box6, DrawItem } from './frame';
import type { ViewBatches } from './views';

/** One copy of an item in the BVH: which item, which instance, and its world box. */
interface InstanceObject {
  item: number;
  instance: number;
  bounds: Box6;
}

export interface CullOptions {
  /** Test against the frustum (default); off, every copy is drawn. */
  frustumCulling?: boolean;
  /** Items to draw this frame (default all): the others get no copies and are not counted. */
  include?: (item: DrawItem) => boolean;
  /** Copies of an included item to draw (default all), by its model matrix: the forest's level of detail
   * (chapter 9) gives a tree's near copies to one view and its far ones to another. A copy left out is
   * neither drawn nor counted as culled. */
  includeInstance?: (item: DrawItem, model: Float32Array) => boolean;
}

/** Objects drawn and culled in the last frame (the HUD shows them). */
export interface CullingCounts {
  drawn: number;
  culled: number;
}

/** The world box of a local box carried by a model matrix: the box around its eight moved corners. */
export function transformBox(local: Box6, model: ArrayLike<number>, out: Box6 = [0, 0, 0, 0, 0, 0]): Box6 {
  out[0] = out[1] = out[2] = Number.POSITIVE_INFINITY;
  out[3] = out[4] = out[5] = Number.NEGATIVE_INFINITY;
  for (let corner = 0; corner < 8; corner++) {
    const x = local[corner & 1 ? 3 : 0];
    const y = local[corner & 2 ? 4 : 1];
    const z = local[corner & 4 ? 5 : 2];
    for (let axis = 0; axis < 3; axis++) {
      const v = model[axis] * x + model[4 + axis] * y + model[8 + axis] * z + model[12 + axis];
      if (v < out[axis]) out[axis] = v;
      if (v > out[axis + 3]) out[axis + 3] = v;
    }
  }
  return out;
}

/**
 * Frustum culling of the scene's objects (§5.5 "Culling": the view frustum test): every copy of
 * every static item (each tree, each lamp, the buildings, the track) goes into a BVH once; for each
 * view the BVH hands back the copies that may be in its frustum, and moving items (the cars' bodies
 * and wheels) are tested copy by copy. The survivors are packed per item into the view's batches,
 * ready for one instanced draw call each.
 *
 * Ownership: the culler keeps the items and the BVH; each view owns its batches (render/views.ts), so
 * two views culled in one frame never share them.
 */
export class SceneCuller {
  readonly items: readonly DrawItem[];
  private readonly bvh: Bvh<InstanceObject>;
  private readonly scratchBox: Box6 = [0, 0, 0, 0, 0, 0];

  /** The box around every static object: near and far planes are chosen to hold it. */
  get sceneBounds(): Box6 {
    return this.bvh.root ? ([...this.bvh.root.bounds] as Box6) : [0, 0, 0, 0, 0, 0];
  }

  constructor(items: readonly DrawItem[]) {
    this.items = items;
    const objects: InstanceObject[] = [];
    items.forEach((item, i) => {
      if (item.dynamic) return;
      item.instances.forEach((model, k) => {
        objects.push({ item: i, instance: k, bounds: transformBox(item.localBounds, model) });
      });
    });
    this.bvh = new Bvh(objects);
  }

  /**
   * Fills `into` (one view's batches, made over this culler's items) with the copies seen through
   * `viewProjection`: every copy when `frustumCulling` is off, else only those whose box is not wholly
   * outside the frustum. Sets the view's counts of objects drawn and culled.
   */
  cull(viewProjection: mat4, into: ViewBatches, options: CullOptions = {}): void {
    const { frustumCulling = true, include = () => true, includeInstance } = options;
    const batches = into.batches;
    if (batches.length !== this.items.length || batches.some((b, i) => b.item !== this.items[i]))
      throw new Error('render: cull: the view batches were made for other items');
    for (const batch of batches) {
      batch.count = 0;
      batch.arrays = null;
      // Cars join and leave a session: make room for every copy the item has now.
      if (batch.matrices.length < batch.item.instances.length * 16)
        batch.matrices = new Float32Array(batch.item.instances.length * 16);
    }
    const included = this.items.map((item) => include(item));
    const leftOut = new Array<number>(this.items.length).fill(0);
    // True when the copy is drawn; a copy the view's instance filter leaves out is counted apart.
    const add = (item: number, instance: number): boolean => {
      const batch = batches[item];
      if (!included[item]) return false;
      const model = batch.item.instances[instance];
      if (includeInstance && !includeInstance(batch.item, model)) {
        leftOut[item]++;
        return false;
      }
      batch.matrices.set(model, batch.count * 16);
      batch.count++;
      return true;
    };
    const counts = into.counts;
    counts.drawn = 0;
    counts.culled = 0;
    if (!frustumCulling) {
      this.items.forEach((item, i) => {
        if (!included[i]) return;
        for (let k = 0; k < item.instances.length; k++) if (add(i, k)) counts.drawn++;
      });
      return;
    }
    const frustum = Frustum.fromViewProjection(viewProjection);
    // A view of moving items only (the cars over a lamp's cached shadow face) skips the BVH's walk.
    if (this.items.some((item, i) => included[i] && !item.dynamic))
      this.bvh.cull(frustum, (object) => {
        if (add(object.item, object.instance)) counts.drawn++;
      });
    // Every included copy not handed back was culled (a switched-off item is neither).
    batches.forEach((batch, i) => {
      if (!batch.item.dynamic && included[i])
        counts.culled += batch.item.instances.length - batch.count - leftOut[i];
    });
    this.items.forEach((item, i) => {
      if (!item.dynamic || !included[i]) return;
      item.instances.forEach((model, k) => {
        if (frustum.testBox(transformBox(item.localBounds, model, this.scratchBox)) === 'outside') {
          counts.culled++;
        } else if (add(i, k)) counts.drawn++;
      });
    });
  }
}
