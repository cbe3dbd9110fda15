import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { FloatType } from 'three';
import { EXRLoader } from 'three/examples/jsm/loaders/EXRLoader.js';
import { equirectDirection, type Panorama } from '../../../packages/client/src/render/sky/equirect';
import type { HdriSource } from './hdri-sources';

export const pmndrsHdriDirectory = 'node_modules/@pmndrs/assets/hdri';

/** What the client's light builder takes from a panorama (render/sky/hdri-skies.ts): renderer units. */
export interface HdriSun {
  /** Unit vector towards the panorama's brightest region (the sun, or at night the brightest light). */
  sunDirection: [number, number, number];
  /** That region's irradiance on a surface facing it, taken out of the panorama into the light. */
  sunIrradiance: [number, number, number];
  /** The mean radiance of the upper half (the clear colour, the sky's colour). */
  skyRadiance: [number, number, number];
  /** The irradiance the upper half gives a surface facing up (the hemisphere light's sky term). */
  ambientIrradiance: [number, number, number];
  night: number;
}

const luminance = (rgb: ArrayLike<number>, k: number) =>
  0.2126 * rgb[k] + 0.7152 * rgb[k + 1] + 0.0722 * rgb[k + 2];
/** Texels within this angle of the brightest are the sun's disc and its glow. */
const sunRadius = (6 * Math.PI) / 180;
/**
 * …when brighter than this many times the upper half's median luminance (and a small fraction of the
 * brightest texel): what is left of the sun is a soft glow, so the pre-filtered cube of the image-based
 * light has no single hot texel to alias on.
 */
const sunOverSky = 8;
const sunOverPeak = 0.002;

/** Decodes one of `@pmndrs/assets`' HDRIs (three's EXRLoader reads DWAB) into a panorama, row 0 at the top. */
export function readPmndrsHdri(source: string, directory = pmndrsHdriDirectory): Panorama {
  const module = readFileSync(join(directory, source), 'utf8');
  const start = module.indexOf('base64,');
  if (start < 0) throw new Error(`make-hdri: ${source} has no base64 data: URL`);
  const exr = Buffer.from(module.slice(start + 7, module.lastIndexOf("'")), 'base64');
  const loader = new EXRLoader();
  loader.setDataType(FloatType);
  const decoded = loader.parse(exr.buffer.slice(exr.byteOffset, exr.byteOffset + exr.length) as ArrayBuffer);
  const { width, height } = decoded as { width: number; height: number };
  if (!width || !height) throw new Error(`make-hdri: ${source} decoded to no picture`);
  const data = decoded.data as Float32Array;
  const channels = data.length / (width * height);
  const rgb = new Float32Array(width * height * 3);
  // three's loader puts row 0 at the bottom (GL's texture order); the panorama's row 0 is the zenith.
  for (let row = 0; row < height; row++)
    for (let x = 0; x < width; x++)
      for (let c = 0; c < 3; c++)
        rgb[(row * width + x) * 3 + c] = Math.max(0, data[((height - 1 - row) * width + x) * channels + c]);
  return { width, height, rgb };
}

/** The solid angle of row `row`'s texels (they shrink towards the poles as sin θ). */
const texelSolidAngle = (p: Panorama, row: number) =>
  ((2 * Math.PI) / p.width) * (Math.PI / p.height) * Math.sin(((row + 0.5) / p.height) * Math.PI);

/**
 * The panorama in the renderer's units with its sun taken out into a directional light: the brightest
 * region (texels within `sunRadius` of the brightest and over `sunOverSky` times the sky's median) gives the light's
 * direction (luminance-weighted) and irradiance (its radiance over its solid angle above the level it is
 * clamped to), then the whole is scaled so the upper half's mean luminance is the source's `skyLuminance`.
 */
export function hdriSky(source: HdriSource, p: Panorama): { panorama: Panorama; sun: HdriSun } {
  const rgb = new Float32Array(p.rgb);
  let peak = 0;
  let peakIndex = 0;
  for (let k = 0; k < p.width * p.height; k++) {
    const y = luminance(rgb, k * 3);
    if (y > peak) [peak, peakIndex] = [y, k];
  }
  const toPeak = equirectDirection(
    ((peakIndex % p.width) + 0.5) / p.width,
    (Math.floor(peakIndex / p.width) + 0.5) / p.height,
  );
  const upper: number[] = [];
  for (let k = 0; k < (p.width * p.height) / 2; k++) upper.push(luminance(rgb, k * 3));
  upper.sort((a, b) => a - b);
  const level = Math.max(peak * sunOverPeak, sunOverSky * upper[upper.length >> 1]);
  const direction = [0, 0, 0];
  const irradiance = [0, 0, 0];
  for (let row = 0; row < p.height; row++)
    for (let x = 0; x < p.width; x++) {
      const d = equirectDirection((x + 0.5) / p.width, (row + 0.5) / p.height);
      if (d[0] * toPeak[0] + d[1] * toPeak[1] + d[2] * toPeak[2] < Math.cos(sunRadius)) continue;
      const k = (row * p.width + x) * 3;
      const y = luminance(rgb, k);
      if (y <= level) continue;
      const w = texelSolidAngle(p, row);
      // The part over the level goes into the light; the texel keeps its colour at the level.
      const keep = level / y;
      for (let c = 0; c < 3; c++) {
        irradiance[c] += rgb[k + c] * (1 - keep) * w;
        direction[c] += d[c] * (y - level) * w;
        rgb[k + c] *= keep;
      }
    }
  const length = Math.hypot(direction[0], direction[1], direction[2]);
  const sky = [0, 0, 0];
  const ambient = [0, 0, 0];
  let solidAngle = 0;
  for (let row = 0; row < p.height / 2; row++) {
    const w = texelSolidAngle(p, row);
    const cos = Math.cos(((row + 0.5) / p.height) * Math.PI);
    for (let x = 0; x < p.width; x++)
      for (let c = 0; c < 3; c++) {
        sky[c] += rgb[(row * p.width + x) * 3 + c] * w;
        ambient[c] += rgb[(row * p.width + x) * 3 + c] * w * cos;
      }
    solidAngle += w * p.width;
  }
  const scale =
    source.skyLuminance /
    luminance(
      sky.map((v) => v / solidAngle),
      0,
    );
  for (let k = 0; k < rgb.length; k++) rgb[k] *= scale;
  const round = (v: number[]) => v.map((x) => Number(x.toPrecision(5))) as [number, number, number];
  return {
    panorama: { width: p.width, height: p.height, rgb },
    sun: {
      sunDirection: round(direction.map((v) => v / length)),
      sunIrradiance: round(irradiance.map((v) => v * scale)),
      skyRadiance: round(sky.map((v) => (v / solidAngle) * scale)),
      ambientIrradiance: round(ambient.map((v) => v * scale)),
      night: source.night,
    },
  };
}
