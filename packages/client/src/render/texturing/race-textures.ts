import type { RgbaImage } from '@nvmc/scene';
import asphaltNormalUrl from '../../../../../assets/textures/asphalt.normal.png?url';
import asphaltUrl from '../../../../../assets/textures/asphalt.png?url';
import facadeNormalUrl from '../../../../../assets/textures/facade.normal.png?url';
import facade0NightUrl from '../../../../../assets/textures/facade0.night.png?url';
import facade0Url from '../../../../../assets/textures/facade0.png?url';
import facade1NightUrl from '../../../../../assets/textures/facade1.night.png?url';
import facade1Url from '../../../../../assets/textures/facade1.png?url';
import facade2NightUrl from '../../../../../assets/textures/facade2.night.png?url';
import facade2Url from '../../../../../assets/textures/facade2.png?url';
import grassUrl from '../../../../../assets/textures/grass.png?url';
import kerbUrl from '../../../../../assets/textures/kerb.png?url';
import kerbReliefUrl from '../../../../../assets/textures/kerb.relief.png?url';
import roofUrl from '../../../../../assets/textures/roof.png?url';
import soilUrl from '../../../../../assets/textures/soil.png?url';
import tunnelUrl from '../../../../../assets/textures/tunnel.png?url';

/**
 * Chapter 7's textures (assets/textures/, made by npm run assets; assets/README.md) as the client loads
 * them: the file, whether its texels are sRGB colour or linear data, and for a colour map how many tiles
 * one unit of the mesh's texture coordinates covers (the meshes' uvs are in metres, stripes or façade
 * tiles: @nvmc/scene's track, curbs, ground, buildings and tunnels).
 */
export interface RaceTexture {
  url: string;
  colorSpace: 'srgb' | 'linear';
  /** Multiplies the mesh's uvs (a colour map's tile size; its normal and night maps share it). */
  uvScale: readonly [number, number];
}

const colour = (url: string, uvScale: readonly [number, number]): RaceTexture => ({
  url,
  colorSpace: 'srgb',
  uvScale,
});
const data = (url: string): RaceTexture => ({ url, colorSpace: 'linear', uvScale: [1, 1] });

export const raceTextures = {
  // The road: u 0…1 across, v metres along; one tile is 8 m of road (a dash and a gap).
  asphalt: colour(asphaltUrl, [1, 1 / 8]),
  'asphalt.normal': data(asphaltNormalUrl),
  // The kerbs' v counts stripes; one tile holds a red and a white one.
  kerb: colour(kerbUrl, [1, 1 / 2]),
  // The kerbs' relief map (chapter 9): normals with the height in alpha, bound only for relief mapping.
  'kerb.relief': data(kerbReliefUrl),
  grass: colour(grassUrl, [1 / 8, 1 / 8]),
  soil: colour(soilUrl, [1 / 8, 1 / 8]),
  roof: colour(roofUrl, [1 / 8, 1 / 8]),
  tunnel: colour(tunnelUrl, [1 / 4, 1 / 4]),
  // The walls' uvs are in façade tiles already (facadeTile of @nvmc/scene).
  facade0: colour(facade0Url, [1, 1]),
  facade1: colour(facade1Url, [1, 1]),
  facade2: colour(facade2Url, [1, 1]),
  'facade0.night': colour(facade0NightUrl, [1, 1]),
  'facade1.night': colour(facade1NightUrl, [1, 1]),
  'facade2.night': colour(facade2NightUrl, [1, 1]),
  'facade.normal': data(facadeNormalUrl),
} as const satisfies Record<string, RaceTexture>;

export type RaceTextureName = keyof typeof raceTextures;

/**
 * The relief maps (chapter 9, relief mapping: normal maps with the height in alpha, made by
 * scripts/assets/textures/) and the size of their relief: `depth` metres from the surface (height 1) to
 * the bottom (0), `tile` the metres one texture unit spans along u and v, so the ray march moves in
 * texture units at the true slope (a façade tile is 16 m × 3 m, the kerb's top ⅓ of u across 0.5 m).
 */
export const reliefMaps = {
  'facade.normal': { depth: 0.3, tile: [16, 3] },
  'kerb.relief': { depth: 0.04, tile: [1.5, 4] },
} as const satisfies Partial<Record<RaceTextureName, { depth: number; tile: readonly [number, number] }>>;

/** Decoded texels of every race texture, by name. */
export type RaceTextureImages = Record<RaceTextureName, RgbaImage>;

/**
 * Fetches and decodes every race texture into its RGBA bytes, exactly as stored: no colour-space
 * conversion and no premultiplied alpha (a normal map's bytes are vectors, not colours).
 */
export async function loadRaceTextureImages(): Promise<RaceTextureImages> {
  const names = Object.keys(raceTextures) as RaceTextureName[];
  const images = await Promise.all(names.map((name) => decodePng(name, raceTextures[name].url)));
  return Object.fromEntries(names.map((name, i) => [name, images[i]])) as RaceTextureImages;
}

/** One race texture's RGBA bytes, decoded as `loadRaceTextureImages` decodes them (the radiosity bake's albedos). */
export function loadRaceTextureImage(name: RaceTextureName): Promise<RgbaImage> {
  return decodePng(name, raceTextures[name].url);
}

/** One PNG fetched and decoded into its RGBA bytes as stored (rows top to bottom of the file). */
export async function decodePng(name: string, url: string): Promise<RgbaImage> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`render: texture "${name}" (${url}): HTTP ${response.status}`);
  const bitmap = await createImageBitmap(await response.blob(), {
    colorSpaceConversion: 'none',
    premultiplyAlpha: 'none',
  });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const context2d = canvas.getContext('2d', { colorSpace: 'srgb' });
  if (!context2d) throw new Error(`render: texture "${name}": no 2D canvas to decode it`);
  context2d.drawImage(bitmap, 0, 0);
  const pixels = context2d.getImageData(0, 0, bitmap.width, bitmap.height);
  bitmap.close();
  return { width: pixels.width, height: pixels.height, data: new Uint8Array(pixels.data.buffer) };
}
