import { linearBaseColor, type Material, srgbToLinear } from '@nvmc/scene';

export { srgbToLinear };

type Rgb = readonly [number, number, number];

/**
 * A material's base colour as lighting wants it: linear, decoded from sRGB when the material says it
 * was picked as a display colour — unless the frame keeps the book's display-space look, which lights
 * the colours as they are.
 */
export function litBaseColor(material: Material, displaySpace: boolean): Rgb {
  return displaySpace ? material.baseColor : linearBaseColor(material);
}
