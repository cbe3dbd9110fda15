import type { mat4 } from 'gl-matrix';
import type { DrawItem } from '../frame';

/**
 * The last frame's matrices for the velocity buffer (book chapter 10, "Motion blur": each object keeps
 * its previous transform, `previous_transform` in Listing 10.6, and the camera its previous
 * view-projection). The history moves on only when something moved since the frame before: a paused
 * race redrawn (a resize, the inspector) keeps the motion of its last step instead of losing it, while
 * a car standing still in a running race has no velocity.
 */
export class MotionHistory {
  private readonly last = new Map<DrawItem, Float32Array[]>();
  private readonly previous = new Map<DrawItem, Float32Array[]>();
  private lastViewProjection: Float32Array | null = null;
  private previousViewProjection = new Float32Array(16);
  /** `previousModels`' arrays by the number of copies (reused from frame to frame, none made per draw). */
  private readonly packedPrevious = new Map<number, Float32Array>();

  /**
   * Notes this frame's camera and moving items (their instances keep their order from frame to frame,
   * the cars of the race); call once per frame before asking `previousOf`.
   */
  advance(viewProjection: mat4, items: readonly DrawItem[]): void {
    const now = viewProjection as Float32Array;
    let moved = !this.lastViewProjection || !same(this.lastViewProjection, now, 0);
    for (const item of items) {
      const last = this.last.get(item);
      if (!last || last.length !== item.instances.length) moved = true;
      else if (item.instances.some((m, i) => !same(last[i], m, 0))) moved = true;
    }
    if (!moved) return;
    const first = !this.lastViewProjection;
    this.previousViewProjection.set(first ? now : this.lastViewProjection!);
    this.lastViewProjection ??= new Float32Array(16);
    this.lastViewProjection.set(now);
    for (const item of items) {
      const before = this.last.get(item);
      const older = this.previous.get(item);
      const n = item.instances.length;
      if (!before || before.length !== n || !older || older.length !== n) {
        // A new item, or cars joined or left: its lists made anew.
        this.previous.set(
          item,
          item.instances.map((m, i) => Float32Array.from(before?.[i] ?? m)),
        );
        this.last.set(
          item,
          item.instances.map((m) => Float32Array.from(m)),
        );
        continue;
      }
      // The two lists swap roles (last frame's matrices become the previous ones) and the older list's
      // arrays take this frame's: no array is made per frame.
      for (let i = 0; i < n; i++) older[i].set(item.instances[i]);
      this.previous.set(item, before);
      this.last.set(item, older);
    }
  }

  /** The camera's view-projection of the frame before (this frame's on the first). */
  get cameraBefore(): Float32Array {
    return this.previousViewProjection;
  }

  /**
   * The previous model matrix of the instance whose current matrix a batch packed at `offset` (the
   * culler copies the survivors back to back); the current matrix itself when it is not found.
   */
  previousOf(item: DrawItem, packed: Float32Array, offset: number): Float32Array {
    const last = this.last.get(item);
    const previous = this.previous.get(item);
    if (last && previous)
      for (let i = 0; i < last.length; i++) if (same(last[i], packed, offset)) return previous[i];
    return packed.subarray(offset, offset + 16);
  }

  /**
   * The previous model matrices of a batch's first `count` copies (packed as the culler packed their
   * current ones), back to back: what an instanced draw reads by gl_InstanceID (shaders/lit.vert.glsl,
   * `uPreviousModels`), so the moving items are drawn in one call per batch like the still ones. The
   * array is this history's and is overwritten by the next call with the same `count`.
   */
  previousModels(item: DrawItem, packed: Float32Array, count: number): Float32Array {
    let out = this.packedPrevious.get(count);
    if (!out) {
      out = new Float32Array(count * 16);
      this.packedPrevious.set(count, out);
    }
    for (let i = 0; i < count; i++) out.set(this.previousOf(item, packed, i * 16), i * 16);
    return out;
  }
}

/** Moving copies an instanced draw takes its previous matrices for from a uniform array (lit.vert.glsl's
 * MAX_PREVIOUS_MODELS; 64 of the vertex shader's ≥ 256 uniform vectors): a batch with more is drawn copy
 * by copy. A room holds 16 cars. */
export const maxPreviousModels = 16;

function same(a: Float32Array, b: ArrayLike<number>, offset: number): boolean {
  for (let k = 0; k < 16; k++) if (a[k] !== b[offset + k]) return false;
  return true;
}
