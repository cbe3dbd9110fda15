import type { RgbaImage } from '@nvmc/scene';
import { mixRgb, paintImage, type Rgb, reliefMapFromHeight, scaleRgb } from './canvas';
import { fractalNoise, hash2 } from './noise';

// Building façades (book 7.5, client 7.0 uses three: building i takes façade i mod 3). One tile is one
// storey high and four window bays wide (buildings.ts's wall uvs are in storeys and bays), v climbing
// the wall. The three share one window layout, so one normal map serves them all, and each has a night
// map of the windows lit from inside (its emissive texture).

export const facadeLayout = {
  bays: 4,
  /** A window within its bay and storey, as fractions: [u0, u1] across the bay, [v0, v1] up the storey. */
  window: { u: [0.28, 0.72], v: [0.3, 0.82] },
  /** The frame around the glass, as a fraction of the bay. */
  frame: 0.035,
} as const;

interface FacadeStyle {
  wall: Rgb;
  /** How the wall's surface varies: brick courses, plaster or panels. */
  surface: 'brick' | 'plaster' | 'panels';
  frameColor: Rgb;
  /** Colour of the light behind a lit window. */
  lamp: Rgb;
}

export const facadeStyles: readonly FacadeStyle[] = [
  { wall: [0.55, 0.27, 0.2], surface: 'brick', frameColor: [0.85, 0.83, 0.78], lamp: [1, 0.78, 0.45] },
  { wall: [0.82, 0.76, 0.64], surface: 'plaster', frameColor: [0.3, 0.28, 0.26], lamp: [1, 0.86, 0.62] },
  { wall: [0.55, 0.56, 0.57], surface: 'panels', frameColor: [0.18, 0.19, 0.2], lamp: [0.85, 0.9, 1] },
];

/** Where (u, v) of the tile falls: on the glass, on its frame or on the wall, and which bay it is in. */
function facadePart(u: number, v: number): { part: 'glass' | 'frame' | 'wall'; bay: number } {
  const { bays, window, frame } = facadeLayout;
  const bay = Math.floor(u * bays);
  const bu = u * bays - bay;
  const inU = (m: number) => bu >= window.u[0] - m && bu < window.u[1] + m;
  const inV = (m: number) => v >= window.v[0] - m * bays * 0.25 && v < window.v[1] + m * bays * 0.25;
  if (inU(0) && inV(0)) return { part: 'glass', bay };
  if (inU(frame) && inV(frame)) return { part: 'frame', bay };
  return { part: 'wall', bay };
}

function wallShade(style: FacadeStyle, seed: number, u: number, v: number): Rgb {
  const grain = fractalNoise(seed, u, v, 16, 3);
  if (style.surface === 'brick') {
    // Courses of bricks (12 per storey), every other course offset by half a brick, mortar between.
    const course = Math.floor(v * 12);
    const along = u * 32 + (course % 2) * 0.5;
    const brick = Math.floor(along);
    const mortar = (v * 12) % 1 < 0.12 || along % 1 < 0.06;
    if (mortar) return [0.62, 0.6, 0.56];
    return scaleRgb(style.wall, 0.8 + 0.3 * hash2(seed, brick % 32, course));
  }
  if (style.surface === 'panels') {
    const joint = (u * 8) % 1 < 0.02 || v < 0.02;
    return scaleRgb(style.wall, joint ? 0.6 : 0.9 + 0.15 * grain);
  }
  return scaleRgb(style.wall, 0.88 + 0.16 * grain);
}

export function facadeAlbedo(index: number, seed: number, width: number, height: number): RgbaImage {
  const style = facadeStyles[index];
  return paintImage(width, height, (u, v) => {
    const { part } = facadePart(u, v);
    if (part === 'frame') return style.frameColor;
    if (part === 'glass') {
      // Dark glass that catches a little sky towards its top.
      const sky = mixRgb([0.08, 0.1, 0.13], [0.3, 0.36, 0.44], (v - facadeLayout.window.v[0]) * 1.5);
      return sky;
    }
    return wallShade(style, seed + index * 17, u, v);
  });
}

/**
 * The façades' relief: the glass set back into the wall (0), the wall (1) and the frames standing out a
 * little (1.2). One layout for all three façades, so one map serves them.
 */
export function facadeHeight(u: number, v: number): number {
  const { part } = facadePart(u, v);
  return part === 'glass' ? 0 : part === 'frame' ? 1.2 : 1;
}

/**
 * The façades' shared normal map from facadeHeight (book 7.8.4), with the height itself in alpha for
 * chapter 9's relief mapping (reliefMapFromHeight): the normals and the marched depth come from one field.
 */
export function facadeNormal(width: number, height: number): RgbaImage {
  return reliefMapFromHeight(width, height, facadeHeight, 1.5, 1.2);
}

/**
 * The night map: lit windows glow in the lamp's colour (some brighter, some dimmer, about half of them
 * dark), everything else black; the lit pass adds it as emission after dusk.
 */
export function facadeEmissive(index: number, seed: number, width: number, height: number): RgbaImage {
  const style = facadeStyles[index];
  return paintImage(width, height, (u, v) => {
    const { part, bay } = facadePart(u, v);
    if (part !== 'glass') return [0, 0, 0];
    const lit = hash2(seed + index * 31, bay, 0);
    if (lit < 0.45) return [0, 0, 0];
    return scaleRgb(style.lamp, 0.55 + 0.45 * lit);
  });
}
