import { linearBaseColor, type Material, srgbToLinear } from '@nvmc/scene';

export { srgbToLinear };

type Rgb = readonly [number, number, number];

/**
 * A material's base colour as lighting wants it: linear, decoded from sRGB when the material says it
 * was picked as a display colour — unless the frame keeps the book's display-space look, which lights
 * the colours as they are.
 */
export function litBaseColor(material: Material, displaySpace: boolean): Rgb {
  if (displaySpace) return material.baseColor;
  // Asked for on every draw of every frame: decoded once per material, again only if its colour changed.
  const c = material.baseColor;
  const known = decoded.get(material);
  if (
    known &&
    known.from[0] === c[0] &&
    known.from[1] === c[1] &&
    known.from[2] === c[2] &&
    known.space === material.baseColorSpace
  )
    return known.linear;
  const linear = linearBaseColor(material);
  decoded.set(material, { from: [c[0], c[1], c[2]], space: material.baseColorSpace, linear });
  return linear;
}

/** Each material's linear base colour with the colour and space it was decoded from. */
const decoded = new WeakMap<Material, { from: Rgb; space: Material['baseColorSpace']; linear: Rgb }>();
