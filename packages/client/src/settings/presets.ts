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

const chapter9: Omit<Preset, 'title' | 'bookClients' | 'values'> = {
  sections: [
    '9.2 Billboarding: the speedometer (client 9.0), the trees (9.2), their frames (Figure 9.9)',
    'chapter 9, the lens flare (9.2.4): hidden by the depth of the scene (client 9.1)',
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
  '9': {
    title: 'Image-based impostors: speedometer, lens flares, billboard trees',
    bookClients: '9.0 the speedometer; 9.1 lens flares; 9.2 trees as billboards',
    ...chapter9,
    values: { speedometer: 'both', lensFlares: true, treeImpostors: 'billboard', logPanel: true },
  },
  full: {
    title: 'Everything built so far',
    bookClients: 'all of the above',
    sections: [
      ...chapter2.sections,
      ...chapter3.sections,
      ...chapter4.sections,
      ...chapter5.sections,
      ...chapter6.sections,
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
