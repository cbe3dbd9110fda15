/**
 * The lit pass's texture units, all in one place: its fragment shader samples every one of them, and
 * WebGL2 promises only 16 (MAX_TEXTURE_IMAGE_UNITS ≥ 16), which chapters 6–8 fill. Two features on one
 * unit would read each other's texture without any error, so each unit is named here once.
 */
export const litTextureUnits = {
  /** Chapter 6: the point lights and the per-tile light lists (lighting/light-tiles.ts). */
  pointLights: 0,
  lightTiles: 1,
  /** Chapter 7: a surface's albedo, normal and emissive maps (texturing/surface-textures.ts). */
  albedo: 2,
  normal: 3,
  emissive: 4,
  /**
   * Chapter 8: the glass panel's picture (exercise 8.6.2 #2) shares the albedo's unit: the panel has no
   * albedo map, and every textured item binds its own albedo before it draws.
   */
  glassPanelPicture: 2,
  /** Chapter 8: the sun's shadow cascades, 5 to 8 (shadows/shadow-map-pass.ts, at most 4). */
  firstSunShadow: 5,
  /** Chapter 6: the area lights' LTC table (passes/ltc-table-pass.ts). */
  ltcTable: 9,
  /** Chapter 7: the environment the cars reflect (reflections/). */
  environment: 10,
  /** Chapter 7: the image-based light's pre-filtered sky and split-sum table (ibl/ibl-pass.ts). */
  iblSpecular: 11,
  iblBrdf: 12,
  /** Chapter 7: the headlights' projected pattern (§7.7.5). */
  headlightPattern: 13,
  /** Chapter 8: the headlights' and the street lamps' shadow atlases (shadows/local-shadow-pass.ts). */
  spotShadows: 14,
  lampShadows: 15,
} as const;
