import type { Vec3 } from '@nvmc/core';

/** The sky at one hour: where the sun is, how bright and what colour, and what the sky looks like. */
export interface SkyAtHour {
  /** Unit vector towards the sun (below the horizon at night). */
  sunDirection: Vec3;
  /** The sun's irradiance on a surface facing it, linear RGB (E_0 of book eq. 6.33): 0 at night. */
  sunIrradiance: Vec3;
  /** The moon at night (towards it, and its irradiance): the sun's opposite, dim and blue. */
  moonDirection: Vec3;
  moonIrradiance: Vec3;
  /** The sky's radiance behind the scene (the clear colour), linear RGB. */
  skyRadiance: Vec3;
  /**
   * The hemisphere light (the ambient term): irradiance a surface facing straight up gets from the sky,
   * linear RGB; `groundIrradiance` is what one facing straight down gets from the lit ground, and a
   * surface in between gets a mix by how much of each half it faces.
   */
  ambientIrradiance: Vec3;
  groundIrradiance: Vec3;
  /**
   * The camera's automatic exposure for the hour (1 by day): at night an eye or a camera opens up, so
   * the moonlit scene and the lamps' pools read instead of going black.
   */
  exposure: number;
  /** 0 by day … 1 at night (the lamps' and headlights' cue). */
  night: number;
}

/** Tilt of the sun's daily circle from the vertical: the noon sun stands this far from the zenith. */
const tiltRadians = (20 * Math.PI) / 180;
/** The noon sun's irradiance on a clear day, in the renderer's units (a white Lambertian surface facing it
 * reflects E/π). */
const clearNoonIrradiance = 3.2;

const mix = (a: Vec3, b: Vec3, t: number): Vec3 => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];
const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
const smoothstep = (e0: number, e1: number, x: number) => {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
};

const dayZenith: Vec3 = [0.2, 0.42, 0.85];
const duskSky: Vec3 = [0.55, 0.3, 0.22];
// A clear night under the moon: a deep blue (the colour the eye gives moonlight), not black.
const nightSky: Vec3 = [0.005, 0.009, 0.024];
/** The ground's albedo for the light it bounces up (the lower half of the hemisphere light). */
const groundAlbedo = 0.18;
/** How far the camera opens up at night (exposure ×4 = two stops). */
const nightExposure = 4;
const noonSun: Vec3 = [1, 0.96, 0.9];
const lowSun: Vec3 = [1, 0.5, 0.22];

/**
 * The sun over the day (book chapter 6, light sources: the book says the server moves the sun over time;
 * its client 6.0 keeps it fixed). The sun turns on a circle tilted `tiltRadians` from the vertical, rising
 * at 6, highest at 12, setting at 18, below the horizon by night; the race's own sun direction gives the
 * circle's azimuth (the side the noon sun stands on). Its colour warms near the horizon, the sky goes from
 * blue to dusk to night, and a dim moon stands opposite the sun at night so the scene is not black.
 */
export function skyAtHour(hours: number, raceSunDirection: Vec3, cloudDensity = 0): SkyAtHour {
  if (!Number.isFinite(hours) || hours < 0 || hours > 24)
    throw new Error(`lighting: timeOfDay ${hours} is not an hour in [0, 24]`);
  // Horizontal unit vectors: `toNoon` where the noon sun stands (the race's sun, flattened), `west`.
  let [nx, , nz] = raceSunDirection;
  let length = Math.hypot(nx, nz);
  if (length < 1e-6) [nx, nz, length] = [1, 0, 1];
  const toNoon: Vec3 = [nx / length, 0, nz / length];
  const west: Vec3 = [-toNoon[2], 0, toNoon[0]];
  const hourAngle = ((hours - 12) / 12) * Math.PI;
  const s = Math.sin(hourAngle);
  const c = Math.cos(hourAngle);
  const up = Math.cos(tiltRadians);
  const side = Math.sin(tiltRadians);
  const sunDirection: Vec3 = [s * west[0] + c * side * toNoon[0], c * up, s * west[2] + c * side * toNoon[2]];
  const elevation = sunDirection[1];
  const clear = 1 - 0.7 * cloudDensity;
  const day = smoothstep(-0.04, 0.12, elevation);
  const night = 1 - smoothstep(-0.12, 0.04, elevation);
  const sunColour = mix(lowSun, noonSun, smoothstep(0, 0.4, elevation));
  const sunIrradiance = scale(sunColour, clearNoonIrradiance * day * clear);
  const dusk = Math.exp(-((elevation / 0.12) ** 2));
  const daySky = mix(dayZenith, duskSky, dusk);
  const skyRadiance = mix(scale(daySky, day + (1 - day) * dusk * 0.6), nightSky, night);
  const ambientIrradiance = scale(skyRadiance, 1.1 * Math.PI * 0.35);
  const moonDirection: Vec3 = [-sunDirection[0], Math.abs(sunDirection[1]), -sunDirection[2]];
  const moonIrradiance = scale([0.55, 0.65, 1], 0.08 * night * clear);
  // The ground bounces what falls on it (sun, moon, sky) back up, evenly (a Lambertian ground).
  const onGround = [0, 1, 2].map(
    (c) =>
      sunIrradiance[c] * Math.max(0, sunDirection[1]) +
      moonIrradiance[c] * Math.max(0, moonDirection[1]) +
      ambientIrradiance[c],
  ) as Vec3;
  return {
    sunDirection,
    sunIrradiance,
    moonDirection,
    moonIrradiance,
    skyRadiance,
    ambientIrradiance,
    groundIrradiance: scale(onGround, groundAlbedo),
    exposure: 1 + (nightExposure - 1) * night,
    night,
  };
}
