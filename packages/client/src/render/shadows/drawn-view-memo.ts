import type { DrawBatch, DrawItem } from '../frame';

/**
 * What a shadow map was last drawn from, to leave it as it is when a frame would draw it again the same
 * (an engine's economy, not the book's): the light camera, and per item the copies its view kept — the
 * moving ones (cars) by their model matrices, the static ones by their count (from the same camera the
 * same culling keeps the same copies) — and what else the picture depends on (`under`). A headlight of
 * a car standing on the grid, a lamp's face with a parked car, a cascade under a still camera: drawn
 * once, kept until something in them moves. Pure: no GL, so the tests drive it.
 */
export class DrawnViewMemo {
  private items: readonly DrawItem[] = [];
  private figures = new Float32Array(0);
  private length = 0;
  private under: string | null = null;

  /** Forgets the last drawing (its storage was made again, or lost): the next `unchanged` is false. */
  reset(): void {
    this.under = null;
  }

  /**
   * True when drawing `batches` through `viewProjection` under `under` would give what was drawn last;
   * false otherwise, and then remembers this drawing as the last (the caller draws it).
   */
  unchanged(viewProjection: ArrayLike<number>, batches: readonly DrawBatch[], under: string): boolean {
    let floats = 16 + batches.length;
    for (const batch of batches) if (batch.item.dynamic) floats += batch.count * 16;
    const same =
      under === this.under &&
      floats === this.length &&
      batches.length === this.items.length &&
      batches.every((batch, i) => batch.item === this.items[i]) &&
      this.matches(viewProjection, batches);
    if (same) return true;
    if (this.figures.length < floats) this.figures = new Float32Array(floats * 2);
    this.length = floats;
    this.items = batches.map((batch) => batch.item);
    this.under = under;
    this.write(viewProjection, batches);
    return false;
  }

  private matches(viewProjection: ArrayLike<number>, batches: readonly DrawBatch[]): boolean {
    const f = this.figures;
    for (let i = 0; i < 16; i++) if (f[i] !== Math.fround(viewProjection[i])) return false;
    let at = 16;
    for (const batch of batches) {
      if (f[at++] !== batch.count) return false;
      if (!batch.item.dynamic) continue;
      const m = batch.matrices;
      for (let i = 0; i < batch.count * 16; i++) if (f[at++] !== m[i]) return false;
    }
    return true;
  }

  private write(viewProjection: ArrayLike<number>, batches: readonly DrawBatch[]): void {
    const f = this.figures;
    for (let i = 0; i < 16; i++) f[i] = viewProjection[i];
    let at = 16;
    for (const batch of batches) {
      f[at++] = batch.count;
      if (!batch.item.dynamic) continue;
      f.set(batch.matrices.subarray(0, batch.count * 16), at);
      at += batch.count * 16;
    }
  }
}
