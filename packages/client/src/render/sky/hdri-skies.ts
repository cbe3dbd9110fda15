import type { Vec3 } from '@nvmc/core';
import skies from '../../../../../assets/hdri/skies.json';
import type { SkyAtHour } from '../lighting/time-of-day';
import { type HdriName, hdriNames } from './hdri-names';

/**
 * Chapter 7's HDR skies (`skybox=` a name; book 7.7.3, the skybox, from a photographed panorama): the
 * CC0 panoramas of @pmndrs/assets (Poly Haven's), made into assets/hdri/*.hdr by
 * scripts/assets/make-hdri.ts, which also writes this table: each panorama's brightest region taken out
 * into a directional light (its direction and irradiance) and the sky's mean colour, in the renderer's
 * units. While an HDRI is the sky, it lights the race instead of the hour (`timeOfDay` is not used).
 */
export interface HdriSunEntry {
  sunDirection: Vec3;
  sunIrradiance: Vec3;
  skyRadiance: Vec3;
  ambientIrradiance: Vec3;
  night: number;
}

const table = skies as Record<HdriName, HdriSunEntry>;

/** The ground's albedo for the light it bounces up (chapter 6's, lighting/time-of-day.ts). */
const groundAlbedo = 0.18;
/** How far the camera opens up at night (chapter 6's night exposure). */
const nightExposure = 4;

/**
 * The sky an HDRI gives chapter 6's lighting, as `skyAtHour` does for an hour: the panorama's sun (or,
 * at night, its brightest light as the moon), its sky colour and hemisphere light, the ground's bounce.
 */
export function skyFromHdri(name: HdriName): SkyAtHour {
  const entry = table[name];
  if (!entry) throw new Error(`lighting: no HDR sky named "${name}" (have ${hdriNames.join(', ')})`);
  const { sunDirection, sunIrradiance, skyRadiance, ambientIrradiance, night } = entry;
  const zero: Vec3 = [0, 0, 0];
  const atNight = night >= 1;
  const onGround = [0, 1, 2].map(
    (c) => sunIrradiance[c] * Math.max(0, sunDirection[1]) + ambientIrradiance[c],
  ) as Vec3;
  return {
    sunDirection: atNight ? ([-sunDirection[0], -sunDirection[1], -sunDirection[2]] as Vec3) : sunDirection,
    sunIrradiance: atNight ? zero : sunIrradiance,
    moonDirection: sunDirection,
    moonIrradiance: atNight ? sunIrradiance : zero,
    skyRadiance,
    ambientIrradiance,
    groundIrradiance: onGround.map((e) => e * groundAlbedo) as Vec3,
    exposure: 1 + (nightExposure - 1) * night,
    night,
  };
}
