import { vec3 } from 'gl-matrix';
import type { SunCascade } from './sun-cascades';

/**
 * Amortised cascades (an engine's economy, not the book's: chapter 8 draws its one map every frame).
 * The far cascades cover wide slices far from the eye, where a frame's movement shifts the picture by
 * less than a texel: cascade 0 is drawn every frame, the farther ones one per frame in turn. A cascade
 * not drawn this frame keeps the light camera it was drawn with, and the receiver samples it with that
 * camera's matrix (never the new fit: no mismatched lookups). It is drawn out of turn when its map no
 * longer covers its slice as the new fit would, when the sun moves, or when what it was drawn under
 * changes. Pure: no GL, so the tests drive it.
 */

/** `cascadeUpdate`: every cascade every frame, or the far ones in turn. */
export type CascadeUpdate = 'every' | 'amortised';

/** True when cascade `cascade` of `count` is due on frame `frame`: 0 always, the others one per frame. */
export function cascadeDue(frame: number, cascade: number, count: number, mode: CascadeUpdate): boolean {
  if (!Number.isInteger(frame) || frame < 0)
    throw new Error(`shadows: cascade schedule: frame ${frame} is not a whole number ≥ 0`);
  if (!Number.isInteger(cascade) || cascade < 0 || cascade >= count)
    throw new Error(`shadows: cascade schedule: cascade ${cascade} is not one of 0…${count - 1}`);
  if (mode === 'every' || cascade === 0) return true;
  return 1 + (frame % (count - 1)) === cascade;
}

/** A point's light clip coordinates under a cascade's camera (x, y, z; orthographic: w is 1). */
function lightClip(cascade: SunCascade, p: vec3): vec3 {
  return vec3.transformMat4(vec3.create(), p, cascade.camera.viewProjection);
}

/**
 * True when the `kept` cascade's map covers the points (the world corners of what its slice must shade:
 * the slice and the previous slice's blend into it) as well as the `fresh` fit would: each point within
 * the map's box, or no farther out than under the fresh fit.
 */
export function keptCovers(kept: SunCascade, fresh: SunCascade, corners: readonly vec3[]): boolean {
  for (const p of corners) {
    const a = lightClip(kept, p);
    const b = lightClip(fresh, p);
    for (let axis = 0; axis < 3; axis++) if (Math.abs(a[axis]) > Math.max(1, Math.abs(b[axis]))) return false;
  }
  return true;
}

/** This frame's cascades: per cascade the one the receiver samples, and whether its map is drawn now. */
export interface CascadePlan {
  cascades: SunCascade[];
  redraw: boolean[];
}

/**
 * Keeps each cascade's light camera from the frame its map was drawn, and says which maps to draw.
 */
export class CascadeKeeper {
  private kept: SunCascade[] = [];
  private drawnUnder: string | null = null;
  private frame = 0;

  /** Forgets every map (their storage was made again, or the context lost): all drawn next frame. */
  reset(): void {
    this.kept = [];
    this.drawnUnder = null;
  }

  /**
   * The plan for this frame, from the fresh fits of every cascade, `corners(k)` (the world points
   * cascade k must cover now), and `under` (the sun's direction, the settings and the scene the maps
   * depend on: another than last frame's, every map is drawn).
   */
  plan(
    fresh: readonly SunCascade[],
    corners: (cascade: number) => readonly vec3[],
    under: string,
    mode: CascadeUpdate,
  ): CascadePlan {
    if (under !== this.drawnUnder || fresh.length !== this.kept.length) {
      this.kept = [];
      this.drawnUnder = under;
    }
    const frame = this.frame++;
    const redraw = fresh.map((now, k) => {
      const kept = this.kept[k];
      if (!kept || cascadeDue(frame, k, fresh.length, mode)) return true;
      return !keptCovers(kept, now, corners(k));
    });
    const cascades = fresh.map((now, k) => {
      if (redraw[k]) return now;
      // The slice is today's (the receiver picks its cascade by distance); the map, its camera and its
      // texel are those it was drawn with.
      const kept = this.kept[k];
      return { ...now, camera: kept.camera, texelWorld: kept.texelWorld, depthRange: kept.depthRange };
    });
    this.kept = cascades;
    return { cascades, redraw };
  }
}
