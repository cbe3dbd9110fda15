import type { RgbaImage } from '@nvmc/scene';
import { srgbToLinear } from '@nvmc/scene';

type Rgb = [number, number, number];

/** The 256 sRGB byte values decoded to linear, as the GPU decodes an SRGB8_ALPHA8 texel. */
const linearOfByte = Float64Array.from({ length: 256 }, (_, b) => srgbToLinear(b / 255));

/**
 * A colour map's mean linear albedo: every texel of level 0 decoded from sRGB and then averaged,
 * (1/N) Σ decode(texel) — not decode of the mean byte, which the sRGB curve's bend would make darker
 * (a half-black, half-white map reflects 0.5, while decoding its mean byte 127.5 gives 0.21). The race's
 * uvs cover each map uniformly (whole tiles, repeated), so this is also the mean reflectance of the
 * surface it is drawn on, and the radiosity patches take it as their reflectance ρ (book chapter 11,
 * "Radiosity": one reflectance a patch) so the bake bounces the light the textured picture shows.
 */
export function meanLinearAlbedo(image: RgbaImage, what = 'texture'): Rgb {
  const texels = image.width * image.height;
  if (!(texels > 0) || image.data.length !== texels * 4)
    throw new Error(
      `radiosity: ${what} is ${image.width}×${image.height} with ${image.data.length} bytes, not 4 a texel`,
    );
  const sum = [0, 0, 0];
  for (let t = 0; t < texels; t++) for (let c = 0; c < 3; c++) sum[c] += linearOfByte[image.data[t * 4 + c]];
  return [sum[0] / texels, sum[1] / texels, sum[2] / texels];
}

/**
 * The reflectance of each textured surface (`raceSurfaceMaps`' names: `ground`, `buildings.facade0`, …):
 * the mean linear albedo of its colour map, `images` holding the decoded maps by texture name.
 */
export function surfaceAlbedos(
  maps: Record<string, Record<string, string>>,
  images: Record<string, RgbaImage>,
): Record<string, Rgb> {
  const out: Record<string, Rgb> = {};
  for (const [surface, roles] of Object.entries(maps)) {
    const name = roles.baseColor;
    if (name === undefined) continue;
    const image = images[name];
    if (!image)
      throw new Error(`radiosity: surface "${surface}" takes texture "${name}", which was not loaded`);
    out[surface] = meanLinearAlbedo(image, `texture "${name}"`);
  }
  return out;
}
