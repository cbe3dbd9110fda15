import type { Race, Vec3 } from '@nvmc/core';
import {
  type AreaLight,
  type DirectionalLight,
  type PointLight,
  raceLights,
  type SpotLight,
} from '@nvmc/scene';
import type { Settings } from '../../settings/settings';
import { isHdriName } from '../sky/hdri-names';
import { skyFromHdri } from '../sky/hdri-skies';
import { skyAtHour } from './time-of-day';

/** Floats per point light in the light texture: 3 RGBA texels (see `lighting.glsl`). */
export const floatsPerPointLight = 12;
/** Spotlights evaluated per frame (uniform arrays): two per car, the player's first. */
export const maxSpotLights = 16;
/** Rectangle lights evaluated per frame with `areaLights=ltc` (uniform arrays; the races have 7–9). */
export const maxAreaLights = 16;
/** How far an area light reaches beyond its half-diagonal (its samples' range as point lights). */
const areaReach = 14;

/**
 * The book clients' light colours and distance factors (../shared/book/chapters-6-11.md 6.E–6.G), for
 * the display-space look: `lc = colour / (k · 3.14² · r²)` with k per kind. Our Lambert divides by π
 * where the book's does not, so the display-space look multiplies every book colour by π.
 */
const book = {
  sun: [0.6, 0.6, 0.4] as Vec3,
  lamp: [0.3, 0.3, 0.2] as Vec3,
  headlight: [0.4, 0.3, 0] as Vec3,
  area: [0.5, 0.5, 0.5] as Vec3,
  lampFactor: 0.03,
  spotFactor: 0.009,
  // Each of the six samples of an area light: 0.005 · 3 · 2.
  areaSampleFactor: 0.005 * 6,
};

/** A street lamp gives off this intensity (its irradiance 1 m below is this many units). */
const lampIntensity = 26;
/** An area light's whole intensity, shared by its samples. */
const areaIntensity = 22;

/** The lights of one frame: world-space lists (the figures) and view-space arrays for the shaders. */
export interface FrameLights {
  /** The lights as the frame lists them, world space, before any culling. */
  list: {
    directional: DirectionalLight[];
    point: PointLight[];
    spot: SpotLight[];
    area: AreaLight[];
  };
  /** Up to two directional lights (the sun, the moon) in view space: towards the light, irradiance. */
  directional: { direction: Vec3; irradiance: Vec3 }[];
  /** The hemisphere light: from the sky above (`ambient`) and from the ground below, and up in view space. */
  ambient: Vec3;
  ambientGround: Vec3;
  up: Vec3;
  sky: Vec3;
  /** The hour's automatic exposure (1 by day, more at night; 1 in the book's look), times `exposure`. */
  exposure: number;
  night: number;
  /** View-space point lights (lamps, area-light samples), `floatsPerPointLight` floats each. */
  points: Float32Array;
  pointCount: number;
  /** View-space centre and range of each point light, 4 floats each (for binning). */
  spheres: Float32Array;
  /** View-space spotlights: position + range, axis + cos cut-off, colour·intensity + exponent. */
  spots: { position: Float32Array; axis: Float32Array; color: Float32Array; count: number };
  /** View-space rectangle lights (`areaLights=ltc`, area-lights.glsl): 4 corners, side + range, radiance. */
  areas: AreaLightArrays;
  /** True when `attenuation=book`. */
  bookAttenuation: boolean;
}

/** The uniform arrays of the rectangle lights: 4 corners (3 floats each), emitting side + range, radiance. */
export interface AreaLightArrays {
  corners: Float32Array;
  side: Float32Array;
  radiance: Float32Array;
  count: number;
}

export function emptyAreaLights(): AreaLightArrays {
  return {
    corners: new Float32Array(12 * maxAreaLights),
    side: new Float32Array(4 * maxAreaLights),
    radiance: new Float32Array(3 * maxAreaLights),
    count: 0,
  };
}

/**
 * An area light's radiance as a rectangle (`areaLights=ltc`): its whole intensity I (that of its six
 * samples together, `areaIntensity` · intensity) over its area, L = I / A, so that far from it the
 * rectangle lights as its samples do (a Lambertian emitter's intensity along its normal is L · A).
 */
export function areaLightRadiance(light: AreaLight, bookLook = false): Vec3 {
  const area = 4 * light.size[0] * light.size[1];
  // The book look: the six samples' colour/(0.005 · 6 · π² r²) each, as one intensity.
  const intensity = bookLook
    ? scale(book.area, (Math.PI * 6) / (book.areaSampleFactor * Math.PI * Math.PI))
    : scale(light.color, areaIntensity * light.intensity);
  return scale(intensity, 1 / area);
}

/** The rectangle's corners in the world, in order round it: (∓w, 0, ∓h) of its frame. */
export function areaLightCorners(light: AreaLight): Vec3[] {
  const [w, h] = light.size;
  return [
    [-w, 0, -h],
    [w, 0, -h],
    [w, 0, h],
    [-w, 0, h],
  ].map((c) => transformPoint(light.frame, c));
}

/** The area light of a rectangle of radiance `radiance` (white): the inverse of `areaLightRadiance`. */
export function areaLightOfRadiance(
  name: string,
  frame: readonly number[],
  size: readonly [number, number],
  radiance: number,
): AreaLight {
  const intensity = (radiance * 4 * size[0] * size[1]) / areaIntensity;
  return { kind: 'area', name, frame: [...frame], size: [size[0], size[1]], color: [1, 1, 1], intensity };
}

/**
 * Writes the rectangles (at most `maxAreaLights`) into `out` in view space, each reaching `reach` metres
 * beyond its half-diagonal.
 */
export function putAreaLights(
  out: AreaLightArrays,
  areas: readonly AreaLight[],
  view: ArrayLike<number>,
  bookLook: boolean,
  reach = areaReach,
): void {
  out.count = Math.min(areas.length, maxAreaLights);
  for (let i = 0; i < out.count; i++) {
    const light = areas[i];
    areaLightCorners(light).forEach((corner, k) => {
      out.corners.set(transformPoint(view, corner), 12 * i + 3 * k);
    });
    const normal = transformDirection(view, transformDirection(light.frame, [0, -1, 0]));
    out.side.set([...normal, reach + Math.hypot(light.size[0], light.size[1])], 4 * i);
    out.radiance.set(areaLightRadiance(light, bookLook), 3 * i);
  }
}

/** Where each car's headlights are: the body's model matrix (world, model facing +z) per car. */
export interface CarLightsInput {
  bodies: readonly Float32Array[];
  /** The two headlights in the body's model space (`carHeadlights`). */
  headlights: readonly SpotLight[];
}

function transformPoint(m: ArrayLike<number>, [x, y, z]: readonly number[]): Vec3 {
  return [
    m[0] * x + m[4] * y + m[8] * z + m[12],
    m[1] * x + m[5] * y + m[9] * z + m[13],
    m[2] * x + m[6] * y + m[10] * z + m[14],
  ];
}

function transformDirection(m: ArrayLike<number>, [x, y, z]: readonly number[]): Vec3 {
  const d: Vec3 = [
    m[0] * x + m[4] * y + m[8] * z,
    m[1] * x + m[5] * y + m[9] * z,
    m[2] * x + m[6] * y + m[10] * z,
  ];
  const l = Math.hypot(...d) || 1;
  return [d[0] / l, d[1] / l, d[2] / l];
}

const scale = (v: readonly number[], k: number): Vec3 => [v[0] * k, v[1] * k, v[2] * k];

/** True when the headlights shine this frame: `on`, or `auto` after dusk. */
export function headlightsOn(settings: Pick<Settings, 'headlights'>, night: number): boolean {
  return settings.headlights === 'on' || (settings.headlights === 'auto' && night > 0.5);
}

/**
 * The samples standing in for an area light (book client 6.2): a 3 × 2 grid in the rectangle's plane —
 * three along its z (−h, 0, +h), two along its x (−w, +w) — each shining towards the frame's −y.
 */
export function areaLightSamples(light: AreaLight): { position: Vec3; normal: Vec3 }[] {
  const [w, h] = light.size;
  const f = light.frame;
  const normal = transformDirection(f, [0, -1, 0]);
  const samples: { position: Vec3; normal: Vec3 }[] = [];
  for (let iz = 0; iz < 3; iz++)
    for (let ix = 0; ix < 2; ix++)
      samples.push({ position: transformPoint(f, [ix === 0 ? -w : w, 0, (iz - 1) * h]), normal });
  return samples;
}

/**
 * Builds each frame's lights from the race's (the sun moved to the hour, every lamp, the area lights),
 * the cars' headlights and the settings, in view space as the book's clients evaluate them (every light
 * position and direction multiplied by the view matrix before upload).
 */
export class FrameLightBuilder {
  private readonly lamps: PointLight[];
  private readonly areas: AreaLight[];
  private readonly raceSun: DirectionalLight;
  private readonly cloudDensity: number;
  private points = new Float32Array(floatsPerPointLight * 64);
  private spheres = new Float32Array(4 * 64);
  private readonly spotPosition = new Float32Array(4 * maxSpotLights);
  private readonly spotAxis = new Float32Array(4 * maxSpotLights);
  private readonly spotColor = new Float32Array(4 * maxSpotLights);
  private readonly bbox: readonly number[];
  private sweep: PointLight[] = [];
  private readonly rectangles = emptyAreaLights();

  constructor(race: Race) {
    const lights = raceLights(race);
    this.raceSun = lights.find((l): l is DirectionalLight => l.kind === 'directional')!;
    // Each lamp at the renderer's lamp intensity (the race's lights are of intensity 1).
    this.lamps = lights
      .filter((l): l is PointLight => l.kind === 'point')
      .map((lamp) => ({ ...lamp, intensity: lampIntensity * lamp.intensity }));
    this.areas = lights.filter((l): l is AreaLight => l.kind === 'area');
    this.cloudDensity = race.environment.weather.cloudDensity;
    this.bbox = race.bbox;
  }

  /**
   * `count` lamps spread evenly over the race's box (a sunflower spiral, 4 m up, lighting 16 m round),
   * made once per count: the `lightSweep` setting's lights in place of the race's lamps.
   */
  private sweepLights(count: number): PointLight[] {
    if (this.sweep.length === count) return this.sweep;
    const [x0, , z0, x1, , z1] = this.bbox;
    const golden = Math.PI * (3 - Math.sqrt(5));
    this.sweep = Array.from({ length: count }, (_, i) => {
      const r = Math.sqrt((i + 0.5) / count) / 2;
      const a = i * golden;
      return {
        kind: 'point',
        name: `sweep.${i}`,
        position: [
          (x0 + x1) / 2 + r * Math.cos(a) * (x1 - x0),
          4,
          (z0 + z1) / 2 + r * Math.sin(a) * (z1 - z0),
        ],
        color: [1, 0.9, 0.6],
        intensity: lampIntensity,
        range: 16,
      };
    });
    return this.sweep;
  }

  build(settings: Settings, view: ArrayLike<number>, cars: CarLightsInput): FrameLights {
    // An HDR sky (chapter 7's skybox from a panorama) lights the race with its own sun, not the hour's.
    const sky = isHdriName(settings.skybox)
      ? skyFromHdri(settings.skybox)
      : skyAtHour(settings.timeOfDay, this.raceSun.direction, this.cloudDensity);
    const bookLook = settings.displaySpace;
    const directional: FrameLights['directional'] = [];
    const listDirectional: DirectionalLight[] = [];
    const sunIrradiance = bookLook ? scale(book.sun, Math.PI * (1 - sky.night)) : sky.sunIrradiance;
    for (const [name, direction, irradiance] of [
      ['sun', sky.sunDirection, sunIrradiance],
      ['moon', sky.moonDirection, bookLook ? [0, 0, 0] : sky.moonIrradiance],
    ] as const) {
      if (Math.max(...irradiance) <= 0) continue;
      const peak = Math.max(...irradiance);
      listDirectional.push({
        kind: 'directional',
        name,
        direction: [...direction],
        color: scale(irradiance, 1 / peak),
        intensity: peak,
      });
      directional.push({
        direction: transformDirection(view, direction),
        irradiance: [irradiance[0], irradiance[1], irradiance[2]],
      });
    }

    // POINT LIGHTS: every lamp, then the samples of every area light.
    // The street lamps come on at dusk (a real lamp is off by day; the book's clients light them always).
    const lampsOn = settings.streetLamps && (sky.night > 0 || bookLook);
    const lamps = settings.lightSweep > 0 ? this.sweepLights(settings.lightSweep) : lampsOn ? this.lamps : [];
    const lampLevel = bookLook || settings.lightSweep > 0 ? 1 : Math.min(1, 4 * sky.night);
    const areas = settings.areaLights === 'off' ? [] : this.areas;
    // `points`: each area light sampled by six point lights (the book's); `ltc`: a rectangle light.
    const sampled = settings.areaLights === 'points' ? areas : [];
    putAreaLights(this.rectangles, settings.areaLights === 'ltc' ? areas : [], view, bookLook);
    const count = lamps.length + sampled.length * 6;
    if (this.points.length < count * floatsPerPointLight) {
      this.points = new Float32Array(count * floatsPerPointLight * 2);
      this.spheres = new Float32Array(count * 4 * 2);
    }
    const down = transformDirection(view, [0, -1, 0]);
    let n = 0;
    const put = (
      position: Vec3,
      range: number,
      color: Vec3,
      oneSided: boolean,
      normal: Vec3,
      factor: number,
    ) => {
      const [x, y, z] = position;
      const m = view;
      const vx = m[0] * x + m[4] * y + m[8] * z + m[12];
      const vy = m[1] * x + m[5] * y + m[9] * z + m[13];
      const vz = m[2] * x + m[6] * y + m[10] * z + m[14];
      const o = n * floatsPerPointLight;
      const t = this.points;
      t[o] = vx;
      t[o + 1] = vy;
      t[o + 2] = vz;
      t[o + 3] = range;
      t[o + 4] = color[0];
      t[o + 5] = color[1];
      t[o + 6] = color[2];
      t[o + 7] = oneSided ? 1 : 0;
      t[o + 8] = normal[0];
      t[o + 9] = normal[1];
      t[o + 10] = normal[2];
      t[o + 11] = factor;
      this.spheres[n * 4] = vx;
      this.spheres[n * 4 + 1] = vy;
      this.spheres[n * 4 + 2] = vz;
      this.spheres[n * 4 + 3] = range;
      n++;
    };
    const listPoints: PointLight[] = [];
    for (const lamp of lamps) {
      const color = bookLook ? scale(book.lamp, Math.PI) : scale(lamp.color, lamp.intensity * lampLevel);
      // The book's lamps light only the half space below them (Listing 6.12).
      put(lamp.position, lamp.range, color, true, down, book.lampFactor);
      // The list is for state() and the figures; the shader reads the texture.
      listPoints.push(lampLevel === 1 ? lamp : { ...lamp, intensity: lamp.intensity * lampLevel });
    }
    for (const area of sampled) {
      const color = bookLook
        ? scale(book.area, Math.PI)
        : scale(area.color, (areaIntensity * area.intensity) / 6);
      for (const sample of areaLightSamples(area))
        put(sample.position, 14, color, true, transformDirection(view, sample.normal), book.areaSampleFactor);
    }

    // SPOTLIGHTS: two per car while they are on, the player's car first (the app lists it first).
    const listSpots: SpotLight[] = [];
    let spots = 0;
    if (headlightsOn(settings, sky.night)) {
      for (const body of cars.bodies) {
        for (const light of cars.headlights) {
          if (spots >= maxSpotLights) break;
          const position = transformPoint(body, light.position);
          const direction = transformDirection(body, light.direction);
          listSpots.push({ ...light, position, direction });
          const color = bookLook ? scale(book.headlight, Math.PI) : scale(light.color, light.intensity);
          this.spotPosition.set([...transformPoint(view, position), light.range], spots * 4);
          this.spotAxis.set([...transformDirection(view, direction), Math.cos(light.cutoff)], spots * 4);
          this.spotColor.set([...color, light.exponent], spots * 4);
          spots++;
        }
      }
    }

    return {
      list: { directional: listDirectional, point: listPoints, spot: listSpots, area: [...areas] },
      directional,
      ambient: bookLook ? [0, 0, 0] : sky.ambientIrradiance,
      ambientGround: bookLook ? [0, 0, 0] : sky.groundIrradiance,
      up: transformDirection(view, [0, 1, 0]),
      sky: sky.skyRadiance,
      exposure: bookLook ? 1 : sky.exposure,
      night: sky.night,
      points: this.points,
      pointCount: n,
      spheres: this.spheres,
      spots: { position: this.spotPosition, axis: this.spotAxis, color: this.spotColor, count: spots },
      areas: this.rectangles,
      bookAttenuation: settings.attenuation === 'book' || bookLook,
    };
  }
}
