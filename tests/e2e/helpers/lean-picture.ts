/**
 * The game's picture less chapters 7–9 (textures, sky box, sun shadows, flares, billboard trees,
 * speedometer), for the browser tests whose subject is not the picture (the HUD's buttons, the race
 * screens, the network, the sound): on SwiftShader those chapters double a frame's time and add seconds
 * of shader compiling to every page, and such a test reads nothing they draw. Tests of the picture open
 * the presets as they are.
 */
export const leanPicture = {
  textures: 0,
  skybox: 'off',
  shadows: 'off',
  lensFlares: 0,
  treeImpostors: 'mesh',
  speedometer: 'off',
} as const;
