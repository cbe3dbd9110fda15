import {
  type Chapter,
  chapters,
  isIntroducedBy,
  type SettingName,
  type Settings,
  settingNames,
  settingProblem,
  specOf,
} from './settings';

/**
 * Chapter presets: named settings, so `?chapter=4` shows the book's chapter-4 client and a learner
 * can walk through the book in one client (docs/chapters.md). A preset is the
 * default of every setting its chapter has introduced, the `before` value of every later one, and
 * the few values below that make the chapter's client what the book shows.
 */

export interface Preset {
  /** What the chapter's client shows. */
  title: string;
  /** The book's clients the preset reproduces (or how near it comes to them). */
  bookClients: string;
  /**
   * The book's sections the preset's techniques come from: a number and title from the book's table of
   * contents or headings where we know it, else the chapter and the topic (never a made-up number).
   */
  sections: readonly string[];
  /** The files a learner reads for this chapter, from the repository's root. */
  sources: readonly string[];
  /** Values that differ from the settings' defaults (after `before` values of later chapters). */
  values: Partial<Settings>;
}

const client = 'packages/client/src';

const chapter2: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    'chapter 2: the first WebGL program (a context, a vertex buffer, a shader program, one draw call)',
  ],
  sources: [
    `${client}/gl/context.ts`,
    `${client}/gl/buffer.ts`,
    `${client}/gl/vertex-array.ts`,
    `${client}/gl/program.ts`,
    `${client}/render/passes/triangle-pass.ts`,
  ],
};

const chapter3: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    'chapter 3: the track from its curbs, the buildings extruded from their outlines',
    '3.9.2 Cone and 3.9.3 Cylinder: the trees and the lamps',
    'chapter 5, the depth buffer: polygon offset keeps the wireframe over the fill',
  ],
  sources: [
    'packages/scene/src/primitives/',
    'packages/scene/src/race/',
    `${client}/render/race-draw-items.ts`,
    `${client}/render/gpu-mesh.ts`,
    `${client}/render/passes/flat-pass.ts`,
    `${client}/render/passes/wireframe-pass.ts`,
    `${client}/render/draw-batch.ts`,
  ],
};

const chapter4: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    '4.4.2 Hierarchies of Frames: the car on the matrix stack',
    '4.6.1 Placing the View Reference Frame: lookAt',
    '4.6.2.1 Perspective Projection and 4.6.2.3 Orthographic Projection',
    '4.10.1 Upgrade Your Client: Add the View from above and behind (the chase camera)',
    'chapter 4: the photographer and the observer with its virtual trackball (client 4.2)',
  ],
  sources: [
    `${client}/render/math/matrix-stack.ts`,
    `${client}/render/car-hierarchy.ts`,
    `${client}/cameras/top-ortho-camera.ts`,
    `${client}/cameras/chase-camera.ts`,
    `${client}/cameras/photographer-camera.ts`,
    `${client}/cameras/observer-camera.ts`,
    `${client}/cameras/trackball.ts`,
    `${client}/cameras/camera-rig.ts`,
  ],
};

const chapter5: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    'chapter 5: hidden-surface removal with the depth buffer',
    '5.5 Culling: back faces, and objects outside the view volume',
    "chapter 5: the stencil buffer, the driver's cockpit (client 5.0)",
    '5.3.2 Blending: the tinted band of the windshield',
  ],
  sources: [
    `${client}/cameras/driver-camera.ts`,
    `${client}/render/cockpit-shape.ts`,
    `${client}/render/passes/cockpit-mask-pass.ts`,
    `${client}/render/passes/cockpit-pass.ts`,
    `${client}/render/scene-culler.ts`,
    `${client}/render/culling/`,
    `${client}/gl/gl-state.ts`,
  ],
};

const chapter6: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    'chapter 6: computing the surface normal (average, area- and angle-weighted, the crease angle) and the inverse transpose',
    'chapter 6, light sources: the sun (client 6.0), the street lamps as point lights (6.1), 6.7.5 Spotlights: the headlights, the area lights of the tunnels (6.2)',
    'chapter 6: the Phong illumination model, 6.9.2 shading techniques (flat, Gouraud, Phong; client 6.3)',
    'chapter 6, advanced reflection models: Cook–Torrance, Oren–Nayar, Minnaert',
  ],
  sources: [
    'packages/scene/src/normals.ts',
    'packages/scene/src/lights.ts',
    'packages/scene/src/brdf.ts',
    `${client}/render/lighting/time-of-day.ts`,
    `${client}/render/lighting/frame-lights.ts`,
    `${client}/render/lighting/light-tiles.ts`,
    `${client}/render/passes/lit-pass.ts`,
    `${client}/render/passes/tone-map-pass.ts`,
    `${client}/render/shaders/lighting.glsl`,
    `${client}/render/shaders/brdf.glsl`,
    `${client}/render/shaders/tone-map.frag.glsl`,
  ],
};

const chapter7: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    '7.3 Texture Filtering (7.3.1 Magnification, 7.3.2 Minification with Mipmapping)',
    '7.4 Perspective Correct Interpolation',
    '7.5 Upgrade Your Client: Add Textures to the Terrain, Street and Buildings (client 7.0)',
    '7.6 Upgrade Your Client: Add the Rear Mirror (client 7.1)',
    '7.7.1 Sphere Mapping',
    '7.7.3 Upgrade Your Client: Add a Skybox for the Horizon (client 7.3)',
    '7.7.4 Upgrade Your Client: Add Reflections to the Car (client 7.4)',
    '7.8.3 Upgrade Your Client: Add the Asphalt (client 7.2)',
    '7.8.4 Tangent Space Normal Mapping',
    'chapter 7 beyond the book: image-based lighting from the sky cube map (spherical harmonics, split sum)',
    '7.7.5 Projective Texture Mapping: the headlights (the exercise)',
    '7.11.2 Self-Exercises, Client: the running text over the car',
  ],
  sources: [
    'scripts/assets/make-textures.ts',
    `${client}/render/texturing/`,
    `${client}/render/sky/preetham.ts`,
    `${client}/render/shaders/texturing.frag.glsl`,
    `${client}/render/shaders/texturing.vert.glsl`,
    `${client}/render/mirror/`,
    `${client}/render/reflections/`,
    `${client}/render/ibl/`,
    `${client}/render/shaders/ibl-prefilter.frag.glsl`,
    `${client}/render/lighting/spot-projectors.ts`,
    `${client}/render/running-text/`,
  ],
};

const chapter10: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    'chapter 10: the fullscreen quad over the rendered scene (post-processing)',
    '10.1.1 Blurring: box and Gaussian filters, separable in two passes',
    '10.1.2 Upgrade Your Client: A Better Photographer with Depth of Field (client 10.0)',
    'chapter 10, sharpen: unsharp masking',
    'chapter 10, particle systems (text only): rain with splashes, tyre smoke, sparks, confetti, on the GPU',
    'chapter 10, beyond the book: bloom, FXAA, a before/after split of one effect (postCompare)',
    'chapter 10, edge detection and Upgrade Your Client: toon shading (client 10.1)',
    'chapter 10, motion blur and Upgrade Your Client: a better photographer with panning (client 10.2)',
    'chapter 10, ambient occlusion and screen-space AO (text only): horizon-based SSAO on the ambient light',
  ],
  sources: [
    `${client}/render/post/`,
    `${client}/render/passes/blur-pass.ts`,
    `${client}/render/passes/depth-of-field-pass.ts`,
    `${client}/render/passes/unsharp-pass.ts`,
    `${client}/render/shaders/blur.frag.glsl`,
    `${client}/render/shaders/depth-of-field.frag.glsl`,
    `${client}/render/shaders/unsharp.frag.glsl`,
    `${client}/render/particles/`,
    `${client}/render/passes/particle-pass.ts`,
    `${client}/render/shaders/particle-update.vert.glsl`,
    `${client}/render/shaders/particle.vert.glsl`,
    `${client}/render/shaders/particle.frag.glsl`,
    `${client}/render/passes/bloom-pass.ts`,
    `${client}/render/passes/fxaa-pass.ts`,
    `${client}/render/passes/post-compare-pass.ts`,
    `${client}/render/shaders/bloom.frag.glsl`,
    `${client}/render/shaders/fxaa.frag.glsl`,
    `${client}/render/passes/edge-mask-pass.ts`,
    `${client}/render/passes/edges-pass.ts`,
    `${client}/render/passes/motion-blur-pass.ts`,
    `${client}/render/shaders/edge-mask.frag.glsl`,
    `${client}/render/shaders/edges.frag.glsl`,
    `${client}/render/shaders/motion-blur.frag.glsl`,
    `${client}/render/passes/ssao-pass.ts`,
    `${client}/render/passes/ssao-blur-pass.ts`,
    `${client}/render/passes/ssao-apply-pass.ts`,
    `${client}/render/shaders/ssao.frag.glsl`,
    `${client}/render/shaders/ssao-blur.frag.glsl`,
    `${client}/render/shaders/ssao-apply.frag.glsl`,
  ],
};

const chapter8: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    "8.2 Shadow Mapping and 8.2.1.1 Directional Light: the sun's light camera, fitted to what the camera sees",
    '8.3 Upgrade Your Client: Add Shadows and 8.3.1 Encoding the Depth Value in an RGBA Texture (client 8.0)',
    '8.4.1 Limited Numerical Precision: Surface Acne (bias, slope bias, 8.4.1.1 front-face culling)',
    '8.4.2 Limited Shadow Map Resolution: Aliasing and 8.4.2.1 Percentage Closer Filtering (client 8.1)',
    '8.5 Shadow Volumes: 8.5.1 Constructing the Shadow Volumes, 8.5.2 The Algorithm (z-pass and z-fail)',
    '8.6.2 Client Related: the glass panel with a picture of binary alpha, its shadow alpha-tested (exercise 2)',
  ],
  sources: [
    `${client}/render/shadows/sun-cascades.ts`,
    `${client}/render/shadows/depth-packing.ts`,
    `${client}/render/shadows/shadow-map-pass.ts`,
    `${client}/render/shadows/shadow-source.ts`,
    `${client}/render/shaders/shadow-map.frag.glsl`,
    `${client}/render/shaders/shadow-receive.glsl`,
    `${client}/render/shadows/shadow-volume-mesh.ts`,
    `${client}/render/shadows/shadow-volume-pass.ts`,
    `${client}/render/shaders/shadow-volume.vert.glsl`,
    `${client}/render/shadows/local-lights.ts`,
    `${client}/render/shadows/local-shadow-pass.ts`,
    `${client}/render/shaders/local-shadow-receive.glsl`,
    `${client}/render/shadows/shadow-casters.ts`,
    `${client}/render/glass-panel/glass-panel-item.ts`,
  ],
};

const chapter9: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    '9.2 Billboarding: the speedometer (client 9.0), the trees (9.2), their frames (Figure 9.9)',
    'chapter 9, the lens flare (9.2.4): hidden by the depth of the scene (client 9.1)',
    'chapter 9, self-exercise 9.4.2 #2: the billboard cloud of the car, far cars drawn as it',
    'chapter 9, on-the-fly billboarding: far tree groups as pictures taken from the current view',
    'chapter 9, ray-traced impostors (Figure 9.12): relief mapping of the façades and the kerbs',
  ],
  sources: [`${client}/render/impostors/`, `${client}/render/passes/`, `${client}/render/shaders/`],
};

export const presets: Readonly<Record<Chapter, Preset>> = {
  '2': {
    title: 'The first client: a triangle',
    bookClients:
      "none exactly: chapter 2's first WebGL program, one triangle in clip space. The book's client 2.0 " +
      'drives a triangle-shaped car with W/A/S/D: open ?client=chapter3-top-view for that',
    ...chapter2,
    values: { logPanel: true },
  },
  '3': {
    title: 'Primitives: the race built from curbs, extrusions, cylinders and cones, seen from above',
    bookClients: "chapter 3's clients: the track from the curbs, buildings, trees and lamps from primitives",
    ...chapter3,
    values: { wireframe: true, logPanel: true },
  },
  '4': {
    title: 'Transformations and cameras: the car hierarchy and the book cameras',
    bookClients: '4.0 top orthographic view; 4.1 chase camera; 4.2 photographer and observer',
    ...chapter4,
    values: { wireframe: true, logPanel: true },
  },
  '5': {
    title: 'Turning vertices into pixels: depth, culling, the cockpit',
    bookClients: "5.0 the driver's view with the cockpit in the stencil buffer",
    ...chapter5,
    values: { camera: 'driver', wireframe: true, logPanel: true },
  },
  '6': {
    title: 'Lighting and shading: the sun over the day, street lamps, headlights, reflection models',
    bookClients:
      '6.0 the sun; 6.1 the street lamps (all of them); 6.2 headlights and tunnel lights; 6.3 Phong ' +
      'lighting; the Cook-Torrance client',
    ...chapter6,
    values: { wireframe: false, logPanel: true },
  },
  '7': {
    title: 'Texturing: a textured race under a procedural sky, a rear mirror, reflections',
    bookClients:
      '7.0 textures and filtering (filtering=nearest|linear|mipmap|anisotropic|levels, perspectiveCorrect=0 for ' +
      'the affine artefact); 7.1 the rear mirror (mirrorView=rear: a rear camera); 7.2 normal maps ' +
      '(normalMap=off|object|tangent); 7.3 the skybox (a Preetham sky); 7.4 reflections=static|dynamic|spheremap',
    ...chapter7,
    values: {
      wireframe: false,
      logPanel: true,
      mirror: true,
      reflections: 'dynamic',
      ibl: true,
      projectiveHeadlights: true,
      detailNoise: true,
    },
  },
  '10': {
    title: 'Screen-space effects: depth of field for the photographer, blur, sharpening',
    bookClients:
      '10.0 the photographer with depth of field (L locks onto the car and focuses on it); blur and ' +
      'unsharp masking of the picture; 10.1 toon shading with edges (toon=1&edges=sobel); 10.2 motion ' +
      'blur from the velocity buffer (motionBlur=1; L on the photographer pans with the car)',
    ...chapter10,
    values: {
      wireframe: false,
      camera: 'photographer',
      depthOfField: true,
      unsharp: 0.6,
      particles: true,
      occlusionMap: true,
      logPanel: true,
    },
  },
  '8': {
    title: 'Shadows: the sun casts soft shadows from cascaded shadow maps',
    bookClients:
      '8.0 shadow mapping with depth in RGBA8 (shadows=map&shadowPacking=rgba8-book&cascades=1); 8.1 PCF ' +
      '(shadows=pcf&pcfTaps=2); 8.5 shadow volumes (shadows=volumes, shadowVolumeMethod=zpass|zfail, ' +
      'shadowCompare=1 beside the maps); beyond the book: PCSS, Poisson-disc PCF, cascades, depth textures',
    ...chapter8,
    values: {
      wireframe: false,
      logPanel: true,
      shadows: 'pcss',
      headlightShadows: true,
      lampShadows: 4,
      glassPanel: true,
    },
  },
  '9': {
    title: 'Image-based impostors: speedometer, lens flares, billboard trees',
    bookClients: '9.0 the speedometer; 9.1 lens flares; 9.2 trees as billboards',
    ...chapter9,
    values: {
      wireframe: false,
      logPanel: true,
      carImpostor: 'on',
      impostorRefreshAngle: 4,
      reliefMapping: 'pom',
    },
  },
  full: {
    title: 'The game: everything of chapters 2–10 that a race wants on',
    bookClients: 'all of the above',
    sections: [
      ...chapter2.sections,
      ...chapter3.sections,
      ...chapter4.sections,
      ...chapter5.sections,
      ...chapter6.sections,
      ...chapter7.sections,
      ...chapter8.sections,
      ...chapter9.sections,
      ...chapter10.sections,
    ],
    sources: [`${client}/settings/presets.ts`, `${client}/render/frame-plan.ts`],
    values: {},
  },
};

/** The complete settings of a chapter's preset. */
export function presetSettings(chapter: Chapter): Settings {
  const settings = {} as Record<SettingName, unknown>;
  for (const name of settingNames) {
    const spec = specOf(name);
    settings[name] = isIntroducedBy(name, chapter) ? spec.default : (spec.before ?? spec.default);
  }
  Object.assign(settings, presets[chapter].values);
  settings.chapter = chapter;
  return settings as Settings;
}

/** Problems with the presets themselves (values out of range, a chapter set wrongly); empty when sound. */
export function presetProblems(): string[] {
  const problems: string[] = [];
  for (const chapter of chapters) {
    const settings = presetSettings(chapter);
    for (const name of settingNames) {
      const problem = settingProblem(name, settings[name]);
      if (problem) problems.push(`settings: preset ${chapter}: ${problem}`);
    }
    if ('chapter' in presets[chapter].values)
      problems.push(`settings: preset ${chapter}: sets its own chapter`);
  }
  return problems;
}
