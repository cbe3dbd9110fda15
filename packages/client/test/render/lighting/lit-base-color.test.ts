import { carMaterials, srgbToLinear } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { litBaseColor } from '../../../src/render/lighting/colour-space';

describe('a material’s base colour for lighting, decoded once', () => {
  it('decodes an sRGB colour, hands back the same decoding, and decodes again when the colour changes', () => {
    const material = { ...carMaterials().body, baseColor: [0.5, 0.25, 1] as [number, number, number] };
    material.baseColorSpace = 'srgb';
    const first = litBaseColor(material, false);
    expect(first).toEqual([srgbToLinear(0.5), srgbToLinear(0.25), 1]);
    expect(litBaseColor(material, false)).toBe(first);
    material.baseColor[1] = 0.75;
    expect(litBaseColor(material, false)).toEqual([srgbToLinear(0.5), srgbToLinear(0.75), 1]);
    material.baseColorSpace = 'linear';
    expect(litBaseColor(material, false)).toEqual([0.5, 0.75, 1]);
    // The book's display-space look lights the colour as it is.
    expect(litBaseColor(material, true)).toBe(material.baseColor);
  });
});
