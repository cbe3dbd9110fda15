import type { Settings } from '../../settings/settings';

/** The BRDF define of `shaders/brdf.glsl` for each `brdf` setting. */
export const brdfDefine: Readonly<Record<Settings['brdf'], number>> = {
  lambert: 0,
  phong: 1,
  'blinn-phong': 2,
  'cook-torrance': 3,
  'oren-nayar': 4,
  minnaert: 5,
};

/** The TONE_MAPPING define of `shaders/tone-map.frag.glsl` for each `toneMapping` setting. */
export const toneMappingDefine: Readonly<Record<Settings['toneMapping'], number>> = {
  none: 0,
  reinhard: 1,
  aces: 2,
  agx: 3,
};
