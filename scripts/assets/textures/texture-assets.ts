import { mipChain, packMipChain, type RgbaImage, type TexelKind } from '@nvmc/scene';
import { PNG } from 'pngjs';
import { facadeAlbedo, facadeEmissive, facadeNormal } from './facades';
import {
  asphaltAlbedo,
  asphaltNormal,
  grassAlbedo,
  kerbAlbedo,
  kerbRelief,
  roofAlbedo,
  soilAlbedo,
  tunnelAlbedo,
} from './surfaces';

/** The one seed every texture is drawn from (each texture offsets it, so they differ). */
export const textureSeed = 7;

export interface TextureAsset {
  /** File name under assets/textures/ without `.png`. */
  name: string;
  /** How its mip levels average (and how the client uploads it: sRGB colour or linear data). */
  kind: TexelKind;
  make: () => RgbaImage;
}

const s = textureSeed;

/** Every texture of chapter 7, in the order the script writes them. */
export const textureAssets: readonly TextureAsset[] = [
  { name: 'asphalt', kind: 'srgb', make: () => asphaltAlbedo(s + 1, 256) },
  { name: 'asphalt.normal', kind: 'normal', make: () => asphaltNormal(s + 1, 256) },
  { name: 'kerb', kind: 'srgb', make: () => kerbAlbedo(s + 2, 32) },
  { name: 'kerb.relief', kind: 'normal', make: () => kerbRelief(64) },
  { name: 'grass', kind: 'srgb', make: () => grassAlbedo(s + 3, 256) },
  { name: 'soil', kind: 'srgb', make: () => soilAlbedo(s + 4, 256) },
  { name: 'roof', kind: 'srgb', make: () => roofAlbedo(s + 5, 128) },
  { name: 'tunnel', kind: 'srgb', make: () => tunnelAlbedo(s + 6, 128) },
  ...[0, 1, 2].flatMap((i) => [
    { name: `facade${i}`, kind: 'srgb' as const, make: () => facadeAlbedo(i, s + 10, 256, 64) },
    { name: `facade${i}.night`, kind: 'srgb' as const, make: () => facadeEmissive(i, s + 10, 256, 64) },
  ]),
  { name: 'facade.normal', kind: 'normal', make: () => facadeNormal(256, 64) },
];

/** A texture's file: its pre-filtered mip chain packed into one PNG (`packMipChain`). */
export function textureFile(asset: TextureAsset): Uint8Array {
  const packed = packMipChain(mipChain(asset.make(), asset.kind));
  const png = new PNG({ width: packed.width, height: packed.height, colorType: 6, inputHasAlpha: true });
  png.data = Buffer.from(packed.data);
  return new Uint8Array(PNG.sync.write(png, { colorType: 6, deflateLevel: 9 }));
}
