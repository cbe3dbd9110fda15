import type { Rgb } from './materials';

/**
 * The sun: a distant disc (book ch. 6, the directional light) of angular radius `angularRadius`
 * towards `direction` (unit, from the scene to the sun), giving `irradiance` on a surface facing it.
 * A non-zero radius gives soft shadow edges; the sun is only reached by light sampling (the sky seen
 * by other rays does not include its disc), so it is never counted twice.
 */
export interface SunLight {
  direction: Rgb;
  irradiance: Rgb;
  angularRadius: number;
}

/**
 * A point lamp (book ch. 6, the point light): `intensity` in W/sr, falling off as 1/r². With `spot`
 * it is a spotlight (book ch. 6, the spotlight): full intensity within `cosInner` of `direction`
 * (unit, the way it shines), none past `cosOuter`, and between them KHR_lights_punctual's smooth
 * fade (the square of a linear ramp in the cosine).
 */
export interface PointLight {
  position: Rgb;
  intensity: Rgb;
  spot?: { direction: Rgb; cosInner: number; cosOuter: number };
}

/**
 * The share of a lamp's intensity sent along the unit direction (x, y, z) from the lamp: 1 for a
 * point light, the spot's cone fade otherwise.
 */
export function lampEmission(lamp: PointLight, x: number, y: number, z: number): number {
  const spot = lamp.spot;
  if (!spot) return 1;
  const d = spot.direction;
  const cos = x * d[0] + y * d[1] + z * d[2];
  if (cos <= spot.cosOuter) return 0;
  if (cos >= spot.cosInner) return 1;
  const ramp = (cos - spot.cosOuter) / Math.max(1e-3, spot.cosInner - spot.cosOuter);
  return ramp * ramp;
}

/**
 * The light of every direction no geometry covers. `uniform`: the same radiance everywhere (the
 * furnace tests). `gradient`: chapter 7's sky, blending the horizon colour into the zenith colour with
 * the elevation, and a constant ground colour below the horizon.
 */
export type Sky =
  | { kind: 'uniform'; radiance: Rgb }
  | { kind: 'gradient'; zenith: Rgb; horizon: Rgb; ground: Rgb };

/** Radiance of the sky seen along the unit direction (x, y, z), y up. */
export function skyRadiance(sky: Sky, x: number, y: number, z: number, out: Rgb): Rgb {
  void x;
  void z;
  if (sky.kind === 'uniform') {
    out[0] = sky.radiance[0];
    out[1] = sky.radiance[1];
    out[2] = sky.radiance[2];
    return out;
  }
  if (y < 0) {
    out[0] = sky.ground[0];
    out[1] = sky.ground[1];
    out[2] = sky.ground[2];
    return out;
  }
  // Elevation-based blend: quickly away from the horizon colour, as the eye sees a clear sky.
  const s = Math.sqrt(y);
  for (let c = 0; c < 3; c++) out[c] = sky.horizon[c] + (sky.zenith[c] - sky.horizon[c]) * s;
  return out;
}
