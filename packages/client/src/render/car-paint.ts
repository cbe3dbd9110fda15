export type Rgb = readonly [number, number, number];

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

/**
 * The paint of a colour a player picked (`#rrggbb`, the start screen's colour input): its sRGB channels
 * in [0, 1], a display colour, so the car's material says `baseColorSpace: 'srgb'` and lighting decodes
 * it while the unlit chapters show it as picked. Throws on anything else.
 */
export function pickedPaint(colour: string): Rgb {
  const match = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(colour);
  if (!match) throw new Error(`car paint: "${colour}" is not a colour of the form #rrggbb`);
  return [
    Number.parseInt(match[1], 16) / 255,
    Number.parseInt(match[2], 16) / 255,
    Number.parseInt(match[3], 16) / 255,
  ];
}
