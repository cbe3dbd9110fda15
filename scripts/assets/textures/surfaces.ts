import type { RgbaImage } from '@nvmc/scene';
import { heightField, horizonOcclusion } from './ambient-occlusion';
import { mixRgb, normalMapFromHeight, paintImage, type Rgb, reliefMapFromHeight, scaleRgb } from './canvas';
import { fractalNoise, hash2, valueNoise } from './noise';

// The ground's, the road's, the kerbs', the roofs' and the tunnels' textures (book 7.5, client 7.0:
// textures on ground, street and roofs), each a function of the seed. Sizes are powers of two, every
// pattern wraps at the borders so the texture tiles with REPEAT.

/** Aggregate: bright and dark stones on a cell grid, a few texels each (0 where there is none, else ±1). */
function aggregate(seed: number, u: number, v: number, cells: number): number {
  const x = u * cells;
  const y = v * cells;
  const cx = Math.floor(x);
  const cy = Math.floor(y);
  const pick = hash2(seed, cx % cells, cy % cells);
  if (pick > 0.35) return 0;
  const ox = 0.3 + 0.4 * hash2(seed + 1, cx % cells, cy % cells);
  const oy = 0.3 + 0.4 * hash2(seed + 2, cx % cells, cy % cells);
  const r = 0.18 + 0.22 * hash2(seed + 3, cx % cells, cy % cells);
  const d = Math.hypot(x - cx - ox, y - cy - oy);
  if (d > r) return 0;
  return (pick < 0.12 ? -1 : 1) * (1 - d / r);
}

/** The road's tile: u across the road (0 left curb, 1 right), v one dash period along it (8 m, track.ts's v/8). */
export const asphaltLayout = {
  edgeLines: [
    [0.035, 0.065],
    [0.935, 0.965],
  ],
  centreLine: [0.49, 0.51],
  /** The centre dash covers v ∈ [0, dash) of the tile. */
  dash: 0.5,
} as const;

function paintMark(seed: number, u: number, v: number): number {
  const inside = (a: number, b: number) => u >= a && u < b;
  const { edgeLines, centreLine, dash } = asphaltLayout;
  const on = edgeLines.some(([a, b]) => inside(a, b)) || (inside(centreLine[0], centreLine[1]) && v < dash);
  if (!on) return 0;
  // Worn paint: the asphalt shows through in patches.
  return fractalNoise(seed + 40, u, v, 16, 3) > 0.32 ? 1 : 0.35;
}

function asphaltHeight(seed: number, u: number, v: number): number {
  const stones = Math.max(0, aggregate(seed, u, v, 96));
  return 0.5 * fractalNoise(seed, u, v, 32, 3) + stones + 0.6 * paintMark(seed, u, v);
}

export function asphaltAlbedo(seed: number, size: number): RgbaImage {
  return paintImage(size, size, (u, v) => {
    const base = 0.2 + 0.08 * fractalNoise(seed, u, v, 8, 5);
    const stone = aggregate(seed, u, v, 96);
    const grey = base * (1 + 0.45 * stone);
    const asphalt: Rgb = [grey, grey * 0.99, grey * 0.97];
    return mixRgb(asphalt, [0.86, 0.86, 0.82], 0.95 * paintMark(seed, u, v));
  });
}

/** How high the road's relief stands: the normal map's strength (surface z = strength · height, in texels). */
const asphaltRelief = 1.2;

/**
 * The street's tangent-space normal map, with chapter 10's exercise in its alpha: the ambient occlusion
 * baked from the same heights (`horizonOcclusion`), so the client reads it with the normal and no texture
 * unit more (the lit pass has none free).
 */
export function asphaltNormal(seed: number, size: number): RgbaImage {
  const heightAt = (u: number, v: number) => asphaltHeight(seed, u, v);
  const image = normalMapFromHeight(size, size, heightAt, asphaltRelief);
  const relief = heightField(size, size, heightAt).map((h) => h * asphaltRelief);
  const occlusion = horizonOcclusion(relief, size, size);
  for (let i = 0; i < occlusion.length; i++)
    image.data[i * 4 + 3] = Math.round(Math.min(1, Math.max(0, occlusion[i])) * 255);
  return image;
}

/** Kerb stripes: v ∈ [0, 0.5) red, [0.5, 1) white (curbs.ts's v counts stripes, so the tile is two of them). */
export function kerbAlbedo(seed: number, size: number): RgbaImage {
  return paintImage(size, size, (u, v) => {
    const grime = 0.85 + 0.15 * fractalNoise(seed, u, v, 4, 3);
    const paint: Rgb = v < 0.5 ? [0.72, 0.1, 0.08] : [0.9, 0.9, 0.86];
    return scaleRgb(paint, grime);
  });
}

/**
 * The kerbs' relief (chapter 9, relief mapping), in the kerb's uvs (curbs.ts: u 0–⅓ the inner face, ⅓–⅔
 * the top, ⅔–1 the outer face; v two stripes): ribs across the top, six a stripe, a groove at each joint
 * between stripes, the faces flat at the surface.
 */
export function kerbHeight(u: number, v: number): number {
  if (u < 1 / 3 || u >= 2 / 3) return 1;
  const stripe = (v * 2) % 1;
  if (stripe < 0.04 || stripe > 0.96) return 0;
  const rib = 0.5 - 0.5 * Math.cos(2 * Math.PI * 6 * stripe);
  return 0.35 + 0.65 * Math.sqrt(rib);
}

/** The kerbs' relief map: kerbHeight's normals with the height in alpha (only relief mapping uses it). */
export function kerbRelief(size: number): RgbaImage {
  return reliefMapFromHeight(size, size, kerbHeight, 3, 1);
}

export function grassAlbedo(seed: number, size: number): RgbaImage {
  return paintImage(size, size, (u, v) => {
    const patches = fractalNoise(seed, u, v, 4, 4);
    const blades = valueNoise(seed + 7, u, v * 0.25 + u * 0.1, size / 2);
    const dry: Rgb = [0.36, 0.4, 0.16];
    const lush: Rgb = [0.16, 0.36, 0.1];
    return scaleRgb(mixRgb(lush, dry, patches * patches), 0.75 + 0.45 * blades);
  });
}

export function soilAlbedo(seed: number, size: number): RgbaImage {
  return paintImage(size, size, (u, v) => {
    const clods = fractalNoise(seed, u, v, 8, 5);
    const pebble = aggregate(seed + 9, u, v, 48);
    const earth = mixRgb([0.3, 0.2, 0.12], [0.45, 0.33, 0.2], clods);
    return pebble > 0 ? mixRgb(earth, [0.55, 0.52, 0.48], pebble) : earth;
  });
}

/** Roofs: gravel over a flat concrete roof, its texels a few centimetres. */
export function roofAlbedo(seed: number, size: number): RgbaImage {
  return paintImage(size, size, (u, v) => {
    const stains = fractalNoise(seed, u, v, 4, 4);
    const gravel = valueNoise(seed + 3, u, v, size / 2);
    const grey = 0.34 + 0.12 * stains + 0.1 * (gravel - 0.5);
    return [grey, grey * 0.98, grey * 0.95];
  });
}

/** The tunnels' walls: concrete panels (one tile of 4 m × 4 m, a joint every 2 m both ways). */
export function tunnelAlbedo(seed: number, size: number): RgbaImage {
  return paintImage(size, size, (u, v) => {
    const joint = (t: number) => {
      const f = (t * 2) % 1;
      return f < 0.015 || f > 0.985;
    };
    const grey = 0.42 + 0.1 * fractalNoise(seed, u, v, 8, 4);
    const concrete: Rgb = [grey, grey * 0.97, grey * 0.92];
    return joint(u) || joint(v) ? scaleRgb(concrete, 0.55) : concrete;
  });
}
