type Rgb = readonly [number, number, number];

/**
 * The paints the cars of a race are sprayed in, linear RGB: each car wears the one of its id
 * (`paintIndex`), so the player and every bot look apart and keep their colour in every view. The
 * first is the model's own paint (the built-in car's red; a loaded model's colour).
 */
export const carPaints: readonly (Rgb | 'model')[] = [
  'model',
  [0.95, 0.72, 0.06],
  [0.12, 0.32, 0.85],
  [0.08, 0.5, 0.22],
  [0.88, 0.88, 0.86],
  [0.95, 0.36, 0.04],
  [0.42, 0.16, 0.68],
  [0.1, 0.1, 0.12],
];

/** The paint of a car by its id. */
export function paintIndex(carId: number): number {
  return ((carId % carPaints.length) + carPaints.length) % carPaints.length;
}

/** A material is the body's paint (what each car wears in its own colour) when its name says paint or body. */
export function isPaint(materialName: string): boolean {
  return /paint|body/i.test(materialName);
}
