/**
 * When an on-the-fly impostor is drawn again (book chapter 9, 9.2 Billboarding, on-the-fly billboarding:
 * "render the real model to a texture from the current view and reuse it as a billboard until it becomes
 * obsolete", with a criterion to decide when): the picture is obsolete once the direction from the eye to
 * the object has turned by more than `impostorRefreshAngle` degrees since it was taken. A picture never
 * taken is taken now; a still camera takes none after its first frame.
 */

export type Vec3 = readonly [number, number, number];

/** The angle, degrees, between two directions (any length, not zero). */
export function angleBetweenDegrees(a: Vec3, b: Vec3): number {
  const la = Math.hypot(a[0], a[1], a[2]);
  const lb = Math.hypot(b[0], b[1], b[2]);
  if (la === 0 || lb === 0) throw new Error('impostor refresh: a direction of length 0');
  const cosine = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
  return (Math.acos(Math.min(1, Math.max(-1, cosine))) * 180) / Math.PI;
}

/** True when the picture taken along `captured` (null: none yet) is obsolete seen along `now`. */
export function needsRefresh(captured: Vec3 | null, now: Vec3, thresholdDegrees: number): boolean {
  if (!(thresholdDegrees > 0))
    throw new Error(`impostor refresh: the threshold must be > 0 degrees, got ${thresholdDegrees}`);
  return captured === null || angleBetweenDegrees(captured, now) > thresholdDegrees;
}

/** The capture direction of every impostor, and which of them a frame takes again. */
export class ImpostorRefresher {
  private readonly captured = new Map<string, Vec3>();

  /** The impostors of `seen` (each its id and the direction from the eye to it now) whose picture is
   * taken again this frame; their capture direction becomes the current one. */
  update(seen: readonly { id: string; direction: Vec3 }[], thresholdDegrees: number): string[] {
    const refreshed: string[] = [];
    for (const { id, direction } of seen)
      if (needsRefresh(this.captured.get(id) ?? null, direction, thresholdDegrees)) {
        this.captured.set(id, [direction[0], direction[1], direction[2]]);
        refreshed.push(id);
      }
    return refreshed;
  }

  /** Forgets every picture (the next frame takes them all). */
  clear(): void {
    this.captured.clear();
  }
}
