/**
 * The bookkeeping of the lamps' cached shadow maps (an engine's cache, not the book's: chapter 8's
 * 8.2.1.2 Point Light draws the cube's faces every frame). Lamps and buildings never move, only the
 * cars do: each chosen lamp keeps its row of the atlas, its faces' static casters are drawn once into a
 * cache when the lamp joins the chosen set, and each frame a face is touched only when a car reaches it
 * (the static depth copied back, the cars drawn over it) or when a car left it (the static depth copied
 * back). A face no car reached, then or now, costs nothing. Pure: no GL, so the tests drive it.
 */

/** What one face of a chosen lamp's cube needs this frame. */
export interface FaceWork {
  /** The cached static depth copied into the atlas tile (the cars drawn there last frame erased). */
  restore: boolean;
  /** The cars reaching the face drawn into the atlas tile, over the static depth. */
  drawCars: boolean;
}

/** Where the chosen lamps lie in the atlas this frame: the lamp of each row, and the rows drawn anew. */
export interface LampRows {
  /** Per row, the lamp's key (its index and where it stands). */
  keys: string[];
  /** Per row, true when its static casters must be drawn into the cache this frame. */
  fresh: boolean[];
}

export class LampShadowCache {
  /** Per atlas row, the lamp it holds (null: none yet). */
  private rows: (string | null)[] = [];
  /** Per row and face, true when the atlas tile holds cars' depth over the static one. */
  private carsIn: boolean[][] = [];
  /** Per row, true when its static casters are in the cache. */
  private cached: boolean[] = [];
  /** What the cache was drawn under (the casters, the settings that change them); another: all anew. */
  private drawnUnder: string | null = null;

  /** Forgets everything: the next frame draws every row anew (the storage was made again, or lost). */
  reset(): void {
    this.rows = [];
    this.carsIn = [];
    this.cached = [];
    this.drawnUnder = null;
  }

  /**
   * Places this frame's chosen lamps (`keys`, any order) in rows: a lamp chosen last frame keeps its row,
   * a new one takes a row a lamp left (and is drawn anew). `under` names what the static casters depend
   * on (the settings, the scene): when it differs from last frame's, or the number of lamps changes (the
   * atlas is made again), every row is drawn anew.
   */
  place(keys: readonly string[], faces: number, under: string): LampRows {
    if (new Set(keys).size !== keys.length)
      throw new Error(`render: lamp shadow cache: a lamp is chosen twice (${keys.join(', ')})`);
    if (under !== this.drawnUnder || keys.length !== this.rows.length) {
      this.rows = keys.map(() => null);
      this.cached = keys.map(() => false);
      this.drawnUnder = under;
    }
    const staying = new Set(keys.filter((key) => this.rows.includes(key)));
    const arriving = keys.filter((key) => !staying.has(key));
    this.rows = this.rows.map((key) => (key !== null && staying.has(key) ? key : (arriving.shift() ?? null)));
    const fresh = this.rows.map((key, row) => !this.cached[row] || key === null || !staying.has(key));
    // A row drawn anew has no cars in its tiles yet: the copy from the cache starts it.
    this.carsIn = this.rows.map((_, row) =>
      fresh[row] ? new Array<boolean>(faces).fill(false) : (this.carsIn[row] ?? new Array(faces).fill(false)),
    );
    this.cached = this.rows.map(() => true);
    return { keys: this.rows as string[], fresh };
  }

  /**
   * The work of face `face` of row `row` this frame, given whether a car reaches it (its bounds meet the
   * face's frustum) and whether the cars there stand as they did last frame (`carsStill`: the same cars,
   * the same model matrices); remembers whether the tile now holds cars. A fresh row copies every face
   * (its atlas tiles held another lamp, or nothing); a face whose cars stood still keeps its picture.
   */
  faceWork(row: number, face: number, fresh: boolean, carsReach: boolean, carsStill = false): FaceWork {
    const had = this.carsIn[row]?.[face];
    if (had === undefined) throw new Error(`render: lamp shadow cache: no row ${row} face ${face} placed`);
    this.carsIn[row][face] = carsReach;
    if (!fresh && carsStill && had === carsReach) return { restore: false, drawCars: false };
    return { restore: fresh || carsReach || had, drawCars: carsReach };
  }
}

/** A lamp's key in the cache: its index among the lamps and its place and reach (a new race: other keys). */
export function lampKey(index: number, lamp: { position: readonly number[]; range: number }): string {
  const [x, y, z] = lamp.position;
  return `${index}@${x},${y},${z}/${lamp.range}`;
}
