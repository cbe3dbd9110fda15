import type { Race } from '@nvmc/core';
import type { BrdfName } from './brdf';

type Rgb = readonly [number, number, number];

/**
 * A surface's look as plain data, shared by the renderer and the ray tracer (chapter 6, "Reflectance
 * and BRDF": a base colour, how rough and how metallic the surface is, its specular level; chapter 7:
 * textures by name). What the top view of chapters 3–5 draws is `baseColor`, flat.
 */
export interface Material {
  name: string;
  /** RGB in [0, 1], in `baseColorSpace`. */
  baseColor: Rgb;
  /**
   * `linear` (glTF's factors, the default) or `srgb`: a colour picked by eye to be shown as it is (the
   * race's and the built-in car's colours, which chapters 3–5 draw unlit), which lighting decodes first.
   */
  baseColorSpace?: 'linear' | 'srgb';
  /** 0 mirror-smooth … 1 fully rough. */
  roughness: number;
  /** 0 dielectric … 1 metal. */
  metalness: number;
  /** Specular reflectance at normal incidence for dielectrics (0.5 ≈ 4 %). */
  specular: number;
  /** Light the surface gives off itself, linear RGB (a lamp's head at night). */
  emission: Rgb;
  /** Texture names by role (`baseColor`, `normal`…), resolved by whoever draws. */
  textures: Readonly<Record<string, string>>;
  /** `opaque`; `mask` (cut out where alpha < 0.5, tree leaves); `blend` (glass, drawn back to front). */
  alphaMode: 'opaque' | 'mask' | 'blend';
  /** How much of what is behind a `blend` surface it hides, 0 … 1 (glTF's base colour alpha); 1 if absent. */
  opacity?: number;
  /**
   * The reflection model this material is always lit with, whatever the `brdf` setting says (the
   * material lab's samples; book chapter 6 lets each material have its own model); absent: the setting's.
   */
  brdf?: BrdfName;
}

function material(
  name: string,
  baseColor: Rgb,
  look: Partial<Omit<Material, 'name' | 'baseColor'>> = {},
): Material {
  return {
    name,
    baseColor,
    baseColorSpace: 'srgb',
    roughness: 0.8,
    metalness: 0,
    specular: 0.5,
    emission: [0, 0, 0],
    textures: {},
    alphaMode: 'opaque',
    ...look,
  };
}

/** The race scenery's materials by the name of the scenery part they cover (`race-meshes.ts`'s parts). */
export interface RaceMaterials {
  ground: Material;
  track: Material;
  curbs: Material;
  buildings: Material;
  tunnels: Material;
  tunnelLights: Material;
  treeTrunk: Material;
  treeCrown: Material;
  lampPole: Material;
  lampHead: Material;
}

/**
 * The race's materials: the ground, the track and the curbs take the colours of the race's surface
 * materials; buildings, tunnels, trees and lamps have fixed looks (the race format gives them none).
 */
export function raceMaterials(race: Race): RaceMaterials {
  const surface = (name: string, key: keyof Race['materials'], look: Partial<Material> = {}) =>
    material(name, race.materials[key].color as unknown as Rgb, look);
  return {
    ground: surface('ground', race.groundSurface, { roughness: 1 }),
    track: surface('track', race.track.surface, { roughness: 0.9 }),
    curbs: surface('curbs', 'curb', { roughness: 0.7 }),
    buildings: material('buildings', [0.78, 0.7, 0.58], { roughness: 0.9 }),
    tunnels: material('tunnels', [0.52, 0.48, 0.44], { roughness: 0.95 }),
    // The panels glow in the lights' warm white, bright enough to read as the source of the tunnels' light.
    tunnelLights: material('tunnel.lights', [0.9, 0.88, 0.82], { roughness: 0.5, emission: [3.6, 3.4, 2.8] }),
    treeTrunk: material('tree.trunk', [0.4, 0.26, 0.14], { roughness: 1 }),
    treeCrown: material('tree.crown', [0.12, 0.38, 0.16], { roughness: 0.9 }),
    lampPole: material('lamp.pole', [0.55, 0.56, 0.6], { roughness: 0.4, metalness: 1 }),
    lampHead: material('lamp.head', [0.95, 0.88, 0.45], { roughness: 0.3, emission: [1, 0.9, 0.6] }),
  };
}

/** The cars' materials: the player's body, the rivals' bodies (another paint), the tyres. */
export interface CarMaterials {
  body: Material;
  rivalBody: Material;
  wheel: Material;
}

export function carMaterials(): CarMaterials {
  return {
    body: material('car.body', [0.95, 0.75, 0.1], { roughness: 0.35, specular: 0.6 }),
    rivalBody: material('car.rivalBody', [0.25, 0.45, 0.85], { roughness: 0.35, specular: 0.6 }),
    wheel: material('car.wheel', [0.1, 0.1, 0.1], { roughness: 0.95 }),
  };
}

/** One sRGB-encoded channel in [0, 1] to linear (the sRGB standard's piecewise curve). */
export function srgbToLinear(value: number): number {
  return value <= 0.04045 ? value / 12.92 : ((value + 0.055) / 1.055) ** 2.4;
}

/**
 * A material's base colour as light reflects it: linear, decoded from sRGB when the material says it was
 * picked as a display colour (the race's scenery), as it is otherwise (glTF's factors).
 */
export function linearBaseColor(material: Pick<Material, 'baseColor' | 'baseColorSpace'>): Rgb {
  const c = material.baseColor;
  if (material.baseColorSpace !== 'srgb') return [c[0], c[1], c[2]];
  return [srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2])];
}
