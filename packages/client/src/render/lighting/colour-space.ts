import type { Material } from '@nvmc/scene';

type Rgb = readonly [number, number, number];

/** One sRGB-encoded channel in [0, 1] to linear (the sRGB standard's piecewise curve). */
export function srgbToLinear(value: number): number {
  return value <= 0.04045 ? value / 12.92 : ((value + 0.055) / 1.055) ** 2.4;
}

/**
 * A material's base colour as lighting wants it: linear, decoded from sRGB when the material says it
 * was picked as a display colour — unless the frame keeps the book's display-space look, which lights
 * the colours as they are.
 */
export function litBaseColor(material: Material, displaySpace: boolean): Rgb {
  const c = material.baseColor;
  if (displaySpace || material.baseColorSpace !== 'srgb') return c;
  return [srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2])];
}
