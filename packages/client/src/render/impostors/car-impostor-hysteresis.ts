/**
 * The car impostor's switch with hysteresis (book chapter 9, self-exercise 9.4.2 #2: "a threshold on
 * diag_ss to switch"). With one threshold a car at the switch distance flips between its mesh and its
 * impostor whenever its projected diagonal wobbles about it (the car bouncing on its springs, the chase
 * camera's lag): a pop every frame. So the switch has a band: a car becomes its impostor when its
 * distance ratio ρ (the threshold over its projected diagonal, car-impostor-rule.ts's `projectedPixels`;
 * for a perspective camera its distance over the switch distance) reaches 1, and becomes its mesh again
 * only when ρ falls below 1 − band. Each car's state is kept by its id, from frame to frame.
 */

/** The band's width as a fraction of the switch ratio: back to the mesh below 85 % of it. */
export const carImpostorBand = 0.15;

export class CarImpostorHysteresis {
  private readonly impostor = new Map<number, boolean>();
  readonly band: number;

  constructor(band = carImpostorBand) {
    if (!(band >= 0 && band < 1))
      throw new Error(`car impostor: the hysteresis band must be in [0, 1), got ${band}`);
    this.band = band;
  }

  /**
   * Whether each car of this frame (`ids`, with its box's diagonal `projected` on the screen, pixels) is
   * its impostor, under a threshold of `pixels`. A car seen for the first time takes the plain rule;
   * cars no longer in the frame are forgotten.
   */
  update(ids: readonly number[], projected: readonly number[], pixels: number): boolean[] {
    if (ids.length !== projected.length)
      throw new Error(`car impostor: ${ids.length} car ids for ${projected.length} projected sizes`);
    if (!(pixels > 0)) throw new Error(`car impostor: the threshold must be > 0 pixels, got ${pixels}`);
    const now = ids.map((id, i) => {
      const ratio = pixels / Math.max(projected[i], 1e-9);
      const was = this.impostor.get(id);
      // From the mesh: car-impostor-rule.ts's drawsCarImpostor (projected < pixels).
      return was === true ? ratio >= 1 - this.band : ratio > 1;
    });
    this.impostor.clear();
    for (let i = 0; i < ids.length; i++) this.impostor.set(ids[i], now[i]);
    return now;
  }
}
