/*
 * Wiring (main):
 *   const read = readSettings(new URLSearchParams(location.search));   // url-settings.ts
 *   if (!read.ok) show read.errors on the page (nothing was applied);
 *   let settings = read.settings;                       // chapter preset + URL overrides, validated
 *   renderer: run a pass only when its switch is on (settings.wireframe, settings.cockpit, …);
 *   cameras: rig.select(settings.camera); fovY = settings.fovDegrees · π/180;
 *   panel: new SettingsPanel(settings, { onChange: (next) => { settings = next;
 *            history.replaceState(null, '', '?' + writeSettingsTo(new URLSearchParams(location.search), next)); } });
 */
import { cameraNames } from '../cameras/book-cameras';
import { hdriNames } from '../render/sky/hdri-names';

/**
 * The one settings object that holds every technique's switch and parameters: the renderer runs a pass only when its switch is on, the cameras take their
 * parameters from here, the settings panel shows it and the URL carries it.
 *
 * Each setting is described once — its kind, range or choices, default, label, the book chapter that
 * introduces it and the value it has before that chapter — and everything else (the `Settings` type,
 * chapter presets, URL parsing and writing, the panel) is derived from the description.
 */

/** The book's chapters that have a client, in order; 'full' is everything built so far. */
export const chapters = ['2', '3', '4', '5', '6', '7', '8', '9', '10', 'full'] as const;
export type Chapter = (typeof chapters)[number];

interface SettingCommon {
  /** Name in the settings panel. */
  label: string;
  /**
   * One sentence on what it does, with the book section: a number and title from the book's table of
   * contents or headings where we know it, else the chapter and the topic (never a made-up number).
   */
  help: string;
  /** The chapter whose client first has this switch; earlier chapters use `before`. */
  introducedIn: Chapter;
  /** A folder of the settings panel to put it in (the book chapters past the clients': "Chapter 11"). */
  group?: string;
}

export interface BooleanSpec extends SettingCommon {
  kind: 'boolean';
  default: boolean;
  before?: boolean;
}

export interface NumberSpec extends SettingCommon {
  kind: 'number';
  default: number;
  before?: number;
  min: number;
  max: number;
  step: number;
}

export interface ChoiceSpec<V extends string = string> extends SettingCommon {
  kind: 'choice';
  values: readonly V[];
  default: V;
  before?: V;
}

export type SettingSpec = BooleanSpec | NumberSpec | ChoiceSpec;

function choice<const V extends string>(
  values: readonly V[],
  spec: Omit<ChoiceSpec<NoInfer<V>>, 'kind' | 'values'>,
): ChoiceSpec<V> {
  return { kind: 'choice', values, ...spec };
}

function toggle(spec: Omit<BooleanSpec, 'kind'>): BooleanSpec {
  return { kind: 'boolean', ...spec };
}

function range(spec: Omit<NumberSpec, 'kind'>): NumberSpec {
  return { kind: 'number', ...spec };
}

/** Every setting, in the order the panel and the URL list them. Defaults are the 'full' client. */
export const settingsSpec = {
  chapter: choice(chapters, {
    label: 'Book chapter',
    help: "Which chapter's client to show (a preset of every other setting).",
    introducedIn: '2',
    default: 'full',
  }),
  devicePixelRatioCap: range({
    label: 'Pixel ratio cap',
    help: 'Largest device pixel ratio the canvas is drawn at (sharpness against fill rate).',
    introducedIn: '2',
    default: 2,
    min: 0.5,
    max: 4,
    step: 0.25,
  }),
  scene: choice(['triangle', 'race', 'lab'] as const, {
    label: 'Scene',
    help: 'Chapter 2 draws one triangle, the first WebGL program (book chapter 2); from chapter 3 on, the race; lab: the material lab (chapter 6).',
    introducedIn: '3',
    default: 'race',
    before: 'triangle',
  }),
  wireframe: toggle({
    label: 'Wireframe',
    help: 'Edges over the filled triangles, which polygon offset pushes back so the edges win the depth test (book chapter 5, the depth buffer).',
    introducedIn: '3',
    // The game (full) draws no edges; the chapter 3–5 presets, which teach the triangles, turn them on.
    default: false,
  }),
  directionalLight: toggle({
    label: 'Directional shade',
    help: 'Each face shaded by one fixed light so 3D views read (Phong lighting comes with chapter 6); off, one flat colour per object.',
    introducedIn: '4',
    default: true,
    before: false,
  }),
  treesAndLamps: toggle({
    label: 'Trees and lamps',
    help: 'Trees and lamps built from primitives, cylinders and cones (book 3.9.2 Cone, 3.9.3 Cylinder).',
    introducedIn: '3',
    default: true,
    before: false,
  }),
  carHierarchy: toggle({
    label: 'Car hierarchy',
    help: 'The car as a hierarchy on the matrix stack: body, wheels spinning, front wheels steering (book 4.4.2 Hierarchies of Frames).',
    introducedIn: '4',
    default: true,
    before: false,
  }),
  camera: choice(cameraNames, {
    label: 'Camera',
    help: 'Book clients: top (4.0, 4.6.2.3 Orthographic Projection), chase (4.1, 4.10.1), photographer and observer (4.2), driver (5.0), front (a chapter 4 exercise); keys 1–6.',
    introducedIn: '4',
    default: 'chase',
    before: 'top',
  }),
  fovDegrees: range({
    label: 'Field of view (°)',
    help: 'Vertical field of view of the perspective cameras (book 4.6.2.1 Perspective Projection).',
    introducedIn: '4',
    default: 60,
    min: 20,
    max: 120,
    step: 1,
  }),
  cameraTransitionSeconds: range({
    label: 'Camera glide (s)',
    help: 'How long switching cameras glides from one view to the next; 0 cuts.',
    introducedIn: '4',
    default: 0.5,
    min: 0,
    max: 3,
    step: 0.05,
  }),
  hud: toggle({
    label: 'HUD',
    help: 'Camera menu, speed, and the counts of objects drawn and culled.',
    introducedIn: '4',
    default: true,
    before: false,
  }),
  depthTest: toggle({
    label: 'Depth test',
    help: 'Hidden surfaces removed with the depth buffer (book chapter 5, hidden-surface removal); off, later triangles win.',
    introducedIn: '5',
    default: true,
    before: true,
  }),
  backFaceCulling: toggle({
    label: 'Back-face culling',
    help: 'Triangles facing away from the eye are not rasterised (book 5.5 Culling).',
    introducedIn: '5',
    default: true,
    before: false,
  }),
  frustumCulling: toggle({
    label: 'Frustum culling',
    help: 'Objects outside the view volume skipped with a hierarchy of bounding volumes (book 5.5 Culling).',
    introducedIn: '5',
    default: true,
    before: false,
  }),
  cockpit: toggle({
    label: 'Cockpit',
    help: "The driver's cockpit masked with the stencil buffer, its windshield band blended (book chapter 5, client 5.0; 5.3.2 Blending).",
    introducedIn: '5',
    default: true,
    before: false,
  }),
  inspector: choice(['none', 'depth', 'stencil', 'color'] as const, {
    label: 'Inspector',
    help: 'Show an intermediate buffer picture-in-picture (depth, stencil or colour; not in the book).',
    introducedIn: '5',
    default: 'none',
  }),
  instancing: toggle({
    label: 'Instancing',
    help: 'Each repeated mesh (trees, lamps, wheels, car bodies) drawn with one instanced call instead of one call per copy (not in the book).',
    introducedIn: '3',
    default: true,
    before: true,
  }),
  lighting: toggle({
    label: 'Lighting',
    help: 'The sun, the street lamps, the headlights and the tunnel lights, linear into a half-float target, then tone mapped (book chapter 6, Lighting and Shading).',
    introducedIn: '6',
    default: true,
    before: false,
  }),
  normals: choice(['built', 'average', 'area', 'angle'] as const, {
    label: 'Vertex normals',
    help: "built: each part's normals as @nvmc/scene makes them; else every race mesh's normals recomputed, each vertex's the average, area- or angle-weighted sum of its faces' normals (book chapter 6, computing the surface normal, eqs. 6.26–6.28).",
    introducedIn: '6',
    default: 'built',
  }),
  creaseAngle: range({
    label: 'Crease angle (°)',
    help: 'With recomputed normals: where two faces meet at more than this angle the vertices are split, so the edge stays sharp (book chapter 6, the crease angle); 180 smooths everything.',
    introducedIn: '6',
    default: 180,
    min: 1,
    max: 180,
    step: 1,
  }),
  brdf: choice(['lambert', 'phong', 'blinn-phong', 'cook-torrance', 'oren-nayar', 'minnaert'] as const, {
    label: 'Reflection model',
    help: 'The BRDF every material is lit with, its parameters from the material (book chapter 6: the Phong model, Cook–Torrance, Oren–Nayar, Minnaert).',
    introducedIn: '6',
    default: 'cook-torrance',
  }),
  // Each material class its own model (issue 12: "each selectable per material class"); `same`: `brdf`'s.
  brdfPaint: choice(
    ['same', 'lambert', 'phong', 'blinn-phong', 'cook-torrance', 'oren-nayar', 'minnaert'] as const,
    {
      label: 'Model: car paint',
      help: "The reflection model of the cars' paint (same: the Reflection model's; book chapter 6, each material its model).",
      introducedIn: '6',
      default: 'same',
    },
  ),
  brdfRoad: choice(
    ['same', 'lambert', 'phong', 'blinn-phong', 'cook-torrance', 'oren-nayar', 'minnaert'] as const,
    {
      label: 'Model: road',
      help: 'The reflection model of the track, the curbs and the ground (same: the Reflection model’s).',
      introducedIn: '6',
      default: 'same',
    },
  ),
  brdfBuildings: choice(
    ['same', 'lambert', 'phong', 'blinn-phong', 'cook-torrance', 'oren-nayar', 'minnaert'] as const,
    {
      label: 'Model: buildings',
      help: 'The reflection model of the buildings and the tunnels (same: the Reflection model’s).',
      introducedIn: '6',
      default: 'same',
    },
  ),
  shading: choice(['flat', 'gouraud', 'phong'] as const, {
    label: 'Shading',
    help: 'One normal per face, lighting per vertex interpolated, or normals interpolated and lighting per pixel (book 6.9.2, shading techniques).',
    introducedIn: '6',
    default: 'phong',
  }),
  timeOfDay: range({
    label: 'Time of day (h)',
    help: "Moves the sun along its arc over the race, with its colour and the sky's; 21 is night (book chapter 6, light sources: the sun).",
    introducedIn: '6',
    default: 15,
    min: 0,
    max: 24,
    step: 0.25,
  }),
  headlights: choice(['auto', 'on', 'off'] as const, {
    label: 'Headlights',
    help: "Two spotlights per car at the book's positions, cut-off and fall-off (book 6.7.5 Spotlights); auto turns them on at night, H switches.",
    introducedIn: '6',
    default: 'auto',
  }),
  streetLamps: toggle({
    label: 'Street lamps',
    help: 'Every lamp of the race a point light at its head, lighting the half space below it (book chapter 6, point lights; client 6.1).',
    introducedIn: '6',
    default: true,
    before: false,
  }),
  attenuation: choice(['inverse-square', 'book'] as const, {
    label: 'Attenuation',
    help: "How a point light fades: 1/r² faded to zero at its range (6.37), or the book clients' colour/(0.03·π²·r²).",
    introducedIn: '6',
    default: 'inverse-square',
  }),
  areaLights: choice(['off', 'points', 'ltc'] as const, {
    label: 'Area lights',
    help: "The tunnels' area lights: points samples each by a 3×2 grid of point lights as the book's client 6.2 does (book chapter 6, area lights); ltc lights with true rectangles, linearly transformed cosines (Heitz et al. 2016, not in the book).",
    introducedIn: '6',
    default: 'points',
  }),
  lightCulling: choice(['tiles', 'none'] as const, {
    label: 'Light culling',
    help: 'Point lights binned per 16×16-pixel screen tile, each pixel looping over its tile only (tiled forward shading, not in the book); none loops over every light.',
    introducedIn: '6',
    default: 'tiles',
  }),
  lightSweep: range({
    label: 'Light sweep',
    help: "0: the race's own lights; N > 0: N point lights spread over the race instead of the lamps, to watch what the light count costs (the book's client 6.1 exercise; bench:render's sweep).",
    introducedIn: '6',
    default: 0,
    min: 0,
    max: 1024,
    step: 1,
  }),
  toneMapping: choice(['none', 'reinhard', 'aces', 'agx'] as const, {
    label: 'Tone mapping',
    help: 'How the linear radiance is squeezed into the display range before sRGB encoding (not in the book).',
    introducedIn: '6',
    default: 'aces',
  }),
  exposure: range({
    label: 'Exposure',
    help: 'Scales the linear radiance before tone mapping (not in the book).',
    introducedIn: '6',
    default: 1,
    min: 0.05,
    max: 8,
    step: 0.05,
  }),
  displaySpace: toggle({
    label: "Book's display-space look",
    help: "Lights and colours taken as display values with the book clients' light colours, no tone mapping and no sRGB encoding, as the book's clients draw.",
    introducedIn: '6',
    default: false,
  }),
  // Chapter 8, shadows. The game casts PCF shadows (the chapter 8 preset shows PCSS); earlier chapters none.
  shadows: choice(['off', 'map', 'pcf', 'pcss', 'volumes'] as const, {
    label: 'Shadows',
    help: "The sun's shadow map (8.2 Shadow Mapping, client 8.0): one test per pixel, PCF (8.4.2.1, client 8.1) or PCSS, whose penumbra grows with the blocker's distance (not in the book); or the cars' and buildings' shadow volumes counted in the stencil buffer (8.5 Shadow Volumes).",
    introducedIn: '8',
    default: 'pcf',
    before: 'off',
  }),
  shadowPacking: choice(['depth', 'rgba8', 'rgba8-book', '1bit'] as const, {
    label: 'Shadow depth',
    help: "A depth texture compared in hardware (sampler2DShadow), or depth packed into RGBA8 (8.3.1) with base 255, or with the book's base 256 (about 9 bits survive); or no depth at all, one bit per texel, 'covered by a car or not' (exercise 8.6.2 #1: casters always nearer the sun than anything else).",
    introducedIn: '8',
    default: 'depth',
  }),
  shadowMapSize: choice(['256', '512', '1024', '2048', '4096'] as const, {
    label: 'Shadow map size',
    help: "Texels per side of each shadow map: aliasing at the map's resolution (8.4.2 Limited Shadow Map Resolution: Aliasing).",
    introducedIn: '8',
    default: '1024',
  }),
  shadowBias: range({
    label: 'Shadow bias',
    help: 'Constant depth bias, in texels of the map (8.4.1 Limited Numerical Precision: Surface Acne); too much detaches shadows (peter-panning).',
    introducedIn: '8',
    default: 0.5,
    min: 0,
    max: 20,
    step: 0.05,
  }),
  slopeBias: range({
    label: 'Slope bias',
    help: 'Bias added per unit of tan θ (θ between normal and sun), in texels: surfaces grazed by the light need more (8.4.1).',
    introducedIn: '8',
    default: 1,
    min: 0,
    max: 20,
    step: 0.05,
  }),
  normalOffset: range({
    label: 'Normal offset',
    help: 'The lookup point moved along the normal by this many texels before projecting it on the map (not in the book).',
    introducedIn: '8',
    default: 1,
    min: 0,
    max: 10,
    step: 0.05,
  }),
  shadowCullFront: toggle({
    label: 'Cull front faces',
    help: 'The map stores back faces (8.4.1.1 Avoid Acne in Closed Objects); surfaces facing away from the sun count as unlit.',
    introducedIn: '8',
    default: false,
  }),
  pcfTaps: range({
    label: 'PCF taps',
    help: "N: PCF tests N×N texels (N=2: the book's four taps) and averages the results (8.4.2.1 Percentage Closer Filtering).",
    introducedIn: '8',
    default: 3,
    min: 1,
    max: 7,
    step: 1,
  }),
  pcfPattern: choice(['grid', 'poisson'] as const, {
    label: 'PCF pattern',
    help: 'PCF taps on the N×N grid, or N² taps of a Poisson disc rotated per pixel (noise instead of banding; not in the book).',
    introducedIn: '8',
    default: 'grid',
  }),
  cascades: range({
    label: 'Cascades',
    help: "The sun's view split along the camera's depth, one map per slice, blended at the seams (cascaded shadow maps, not in the book).",
    introducedIn: '8',
    // Two: each cascade draws the casters once more, and past the second the city is mostly too far to matter.
    default: 2,
    min: 1,
    max: 4,
    step: 1,
  }),
  cascadeUpdate: choice(['amortised', 'every'] as const, {
    label: 'Cascade updates',
    help: 'Every cascade drawn each frame, or the nearest each frame and the far ones in turn, each read with the camera that drew it (not in the book).',
    introducedIn: '8',
    default: 'amortised',
  }),
  shadowVolumeMethod: choice(['zpass', 'zfail'] as const, {
    label: 'Shadow volume count',
    help: 'Count the volumes in front of each pixel (z-pass: wrong when the eye is inside a volume) or behind it, with the volumes capped (z-fail) (8.5 Shadow Volumes).',
    introducedIn: '8',
    default: 'zfail',
  }),
  shadowCompare: toggle({
    label: 'Compare shadow techniques',
    help: 'Split screen: the left half shaded with the shadow maps (the mode set, PCF with volumes), the right with the shadow volumes, the same frame (8.5 Shadow Volumes).',
    introducedIn: '8',
    default: false,
  }),
  shadowDebug: choice(['none', 'cascades', 'depthError'] as const, {
    label: 'Shadow debug',
    help: "Tint each cascade's pixels, or show the map's depth error (|stored − own light depth|, log scale 0.1 mm–1 m) as a heat map (8.3.1, 8.4.1).",
    introducedIn: '8',
    default: 'none',
  }),
  // Chapter 8's spot and point lights' shadows (the chapter 8 preset turns them on; the game, not yet).
  headlightShadows: toggle({
    label: 'Headlight shadows',
    help: 'Each headlight casts shadows from a perspective shadow map along its axis (8.2 Shadow Mapping for a spotlight), while the headlights are on.',
    introducedIn: '8',
    default: false,
  }),
  lampShadows: range({
    label: 'Lamp shadows',
    help: 'The N street lamps nearest the camera each cast shadows from a cube shadow map (five faces drawn: a lamp lights only below it) while they are on (8.2 Shadow Mapping for a point light).',
    introducedIn: '8',
    default: 0,
    min: 0,
    max: 8,
    step: 1,
  }),
  // Chapter 8's exercise 8.6.2 #2 (the chapter 8 preset turns the panel on; the game, not yet).
  glassPanel: toggle({
    label: 'Glass panel',
    help: "A 2 × 2 m glass panel with a picture of binary alpha stands beside the first building along the track; its shadow has the picture's holes (8.6.2 Client Related, exercise 2).",
    introducedIn: '8',
    default: false,
  }),
  shadowAlphaTest: toggle({
    label: 'Alpha-tested shadows',
    help: 'The shadow maps leave out the texels of a cut-out picture whose alpha is under ½ (the glass panel: light passes its holes); off, the whole quad casts (8.6.2 Client Related, exercise 2).',
    introducedIn: '8',
    default: true,
  }),
  // Chapter 7, texturing: on in the game and from chapter 7; earlier chapters are flat colours.
  textures: toggle({
    label: 'Textures',
    help: 'Asphalt, kerbs, grass, façades and roofs from the asset script (7.5 Upgrade Your Client: Add Textures to the Terrain, Street and Buildings, client 7.0).',
    introducedIn: '7',
    default: true,
    before: false,
  }),
  // `levels`: trilinear, each pixel coloured by its mip level (book Figure 7.9).
  filtering: choice(['nearest', 'linear', 'mipmap', 'anisotropic', 'levels'] as const, {
    label: 'Filtering',
    help: 'Nearest texel, bilinear, trilinear through the mipmaps, anisotropic, or each mip level in its own colour (7.3 Texture Filtering).',
    introducedIn: '7',
    default: 'mipmap',
  }),
  perspectiveCorrect: toggle({
    label: 'Perspective',
    help: 'Texture coordinates interpolated in perspective, or affinely in screen space: the road bends at the triangle seams (7.4 Perspective Correct Interpolation).',
    introducedIn: '7',
    default: true,
  }),
  // `day`, `sunset`, `night`: the HDR panoramas of render/sky/hdri-skies.ts (they light the race too).
  skybox: choice(['off', 'procedural', ...hdriNames] as const, {
    label: 'Skybox',
    help: 'A Preetham sky for the hour, or a photographed HDR panorama (day, sunset, night: its sun lights the race instead of the hour), in a cube map behind everything (7.7.3 Upgrade Your Client: Add a Skybox for the Horizon, client 7.3).',
    introducedIn: '7',
    default: 'procedural',
    before: 'off',
  }),
  // Chapter 7, the rear mirror, reflections and normal maps (issue 13): off in the game until wired in.
  mirror: toggle({
    label: 'Rear mirror',
    help: "The scene rendered to a texture from the mirrored view and shown on the cockpit's mirror; a rear-view inset in the other cameras (7.6 Upgrade Your Client: Add the Rear Mirror, client 7.1).",
    introducedIn: '7',
    default: false,
  }),
  mirrorView: choice(['reflected', 'rear'] as const, {
    label: 'Mirror view',
    help: "reflected: the view mirrored through the glass (7.6, V′ = V·R); rear: a plain camera looking back, as the book's later clients use (the picture flipped left to right).",
    introducedIn: '7',
    default: 'reflected',
  }),
  normalMap: choice(['off', 'object', 'tangent'] as const, {
    label: 'Normal map',
    help: "The street's and façades' normal maps: none; the book's object-space map on the street (7.8.2.1, 7.8.3 Upgrade Your Client: Add the Asphalt, client 7.2); tangent space with @nvmc/scene's tangents (7.8.4).",
    introducedIn: '7',
    default: 'tangent',
  }),
  reflections: choice(['off', 'static', 'dynamic', 'spheremap'] as const, {
    label: 'Reflections',
    help: "Environment mapping on the cars' paint and windows: the sky's cube map, a cube map rendered round the player's car, or the book's sphere map (7.7.4 Upgrade Your Client: Add Reflections to the Car, 7.7.4.1, 7.7.1).",
    introducedIn: '7',
    default: 'off',
  }),
  reflectionFacesPerFrame: range({
    label: 'Cube faces / frame',
    help: "How many of the dynamic cube map's six faces are drawn each frame (the book's client draws all six every frame).",
    introducedIn: '7',
    default: 2,
    min: 1,
    max: 6,
    step: 1,
  }),
  ibl: toggle({
    label: 'Image-based light',
    help: "The ambient light of the Cook–Torrance materials from the sky's cube map instead of the hemisphere term: irradiance from nine spherical harmonics, specular from a pre-filtered cube map and the split-sum table (chapter 7 beyond the book 7.7.4, environment mapping).",
    introducedIn: '7',
    default: false,
  }),
  detailNoise: toggle({
    label: 'Ground detail noise',
    help: "A tileable 3D noise texture sampled at the ground's position in space (a solid texture) darkens and lightens the grass and soil in patches, so their 8 m tiles no longer repeat visibly (7.10 3D Textures and Their Use, the chapter's exercise).",
    introducedIn: '7',
    default: false,
  }),
  projectiveHeadlights: toggle({
    label: 'Projected headlights',
    help: "The headlights project a low beam's picture onto what they light, through each spotlight's view-projection (7.7.5 Projective Texture Mapping, the chapter's exercise).",
    introducedIn: '7',
    default: false,
  }),
  runningText: toggle({
    label: 'Running text',
    help: "A sign floating over the player's car with a text scrolling on it, drawn with the canvas's 2D text into a texture (a self-exercise of 7.11.2 Client).",
    introducedIn: '7',
    default: false,
  }),
  logPanel: toggle({
    label: 'Log panel',
    help: "The book's NVMC.log under the canvas: what the client does, key by key (the ` key shows and hides it).",
    introducedIn: '2',
    // The game (full) opens without it; the chapter presets, which teach with it, show it.
    default: false,
  }),
  // Chapter 10, screen-space effects: off in the game (depth of field blurs whatever camera is on); the
  // chapter 10 preset shows them with the photographer.
  depthOfField: toggle({
    label: 'Depth of field',
    help: "The photographer's thin lens, blur from each pixel's depth (book 10.1.2, client 10.0).",
    introducedIn: '10',
    default: false,
  }),
  focusDistance: range({
    label: 'Focus distance (m)',
    help: "Where the lens is sharp when the player's car is not in front of the camera (the driver's seat); otherwise every camera focuses on the car.",
    introducedIn: '10',
    default: 20,
    min: 1,
    max: 500,
    step: 0.5,
  }),
  aperture: range({
    label: 'Aperture (px)',
    help: 'Blur circle of a point at infinity, pixels (at most 8).',
    introducedIn: '10',
    default: 6,
    min: 0,
    max: 40,
    step: 0.5,
  }),
  blur: choice(['off', 'box', 'gaussian'] as const, {
    label: 'Blur',
    help: 'Box or Gaussian, separable in two passes (book 10.1.1 Blurring).',
    introducedIn: '10',
    default: 'off',
  }),
  blurSigma: range({
    label: 'Blur σ (px)',
    help: 'σ of the blur and of unsharp masking.',
    introducedIn: '10',
    default: 2,
    min: 0.5,
    max: 8,
    step: 0.1,
  }),
  unsharp: range({
    label: 'Unsharp amount',
    help: 'Unsharp masking, I + λ(I − blurred I); 0 off (book chapter 10, sharpen).',
    introducedIn: '10',
    default: 0,
    min: 0,
    max: 3,
    step: 0.05,
  }),
  // Chapter 10, particle systems (text only in the book): off in the game until it is wired in.
  particles: toggle({
    label: 'Particles',
    help: 'Rain with splashes, tyre smoke, sparks at the walls, confetti at the finish, moved on the GPU by transform feedback (book chapter 10, particle systems).',
    introducedIn: '10',
    default: false,
  }),
  rain: range({
    label: 'Rain',
    help: "How hard it rains, 0–1 (10 000 drops at 1); −1: as the race's weather.rainStrength says (book chapter 10, particle systems).",
    introducedIn: '10',
    default: -1,
    min: -1,
    max: 1,
    step: 0.05,
  }),
  // Chapter 10, ambient occlusion (text only in the book): off in the game until it is wired in.
  ssao: toggle({
    label: 'Ambient occlusion',
    help: 'Screen-space AO: the horizon round each pixel in the depth buffer darkens the ambient light in corners and at the foot of walls, blurred without crossing edges (book chapter 10, HBAO).',
    introducedIn: '10',
    default: false,
  }),
  ssaoRadius: range({
    label: 'AO radius (m)',
    help: 'How far round a point occluders count (R; they fade out as 1 − r²/R²).',
    introducedIn: '10',
    default: 1.5,
    min: 0.1,
    max: 5,
    step: 0.1,
  }),
  ssaoIntensity: range({
    label: 'AO intensity',
    help: 'The ambient factor is 1 − intensity · A (A: the occluded share of the hemisphere).',
    introducedIn: '10',
    default: 1,
    min: 0,
    max: 3,
    step: 0.05,
  }),
  // Beyond the book (chapter 10's post-processing): off in the game until it is wired in.
  bloom: toggle({
    label: 'Bloom',
    help: 'The glow of light brighter than white: thresholded, halved down a chain of small targets and added back before tone mapping (chapter 10, post-processing; not in the book).',
    introducedIn: '10',
    default: false,
  }),
  bloomThreshold: range({
    label: 'Bloom threshold',
    help: 'Radiance (after the exposure) above which light glows; 1 is white.',
    introducedIn: '10',
    default: 1,
    min: 0,
    max: 8,
    step: 0.05,
  }),
  bloomIntensity: range({
    label: 'Bloom intensity',
    help: 'How much of the glow is added to the picture.',
    introducedIn: '10',
    default: 0.6,
    min: 0,
    max: 3,
    step: 0.05,
  }),
  antialiasing: choice(['off', 'fxaa', 'taa'] as const, {
    label: 'Antialiasing',
    help: "FXAA on the finished picture, or TAA: the projection jittered by a Halton sequence and the frames averaged along the velocity buffer; the off-screen scene has no MSAA (chapter 5's aliasing; not in the book).",
    introducedIn: '10',
    default: 'off',
  }),
  postCompare: choice(['off', 'particles', 'depthOfField', 'blur', 'unsharp', 'bloom', 'fxaa'] as const, {
    label: 'Compare',
    help: 'Split screen: the picture without one effect on the left, with it on the right (chapter 10; not in the book).',
    introducedIn: '10',
    default: 'off',
  }),
  // Chapter 10, toon shading, edges and motion blur (book clients 10.1 and 10.2): off by default.
  toon: toggle({
    label: 'Toon shading',
    help: "The lighting in three levels, dark, normal, light (chapter 10's toon shading, client 10.1).",
    introducedIn: '10',
    default: false,
  }),
  edges: choice(['off', 'sobel', 'prewitt'] as const, {
    label: 'Edges',
    help: 'Black outlines where the depth or the normal jumps, by the Sobel or Prewitt masks (chapter 10).',
    introducedIn: '10',
    default: 'off',
  }),
  edgeWidth: range({
    label: 'Edge width (px)',
    help: "1: the book's thin outline; each more widens it one pixel on every side (exercise 10.5.2 #5).",
    introducedIn: '10',
    default: 1,
    min: 1,
    max: 4,
    step: 1,
  }),
  motionBlur: toggle({
    label: 'Motion blur',
    help: 'Each pixel blurred along its velocity since the last frame (chapter 10, client 10.2).',
    introducedIn: '10',
    default: false,
  }),
  shutter: range({
    label: 'Shutter (frames)',
    help: "How long the shutter stays open, in frames: the blur's length is the velocity times this.",
    introducedIn: '10',
    default: 1,
    min: 0.25,
    max: 4,
    step: 0.25,
  }),
  // Chapter 10's exercise: the ambient-occlusion map baked from the street's height (its normal map's alpha).
  occlusionMap: toggle({
    label: 'AO map (street)',
    help: "The street's ambient occlusion baked from its height by the texture script (the normal map's alpha) darkens its ambient light in the hollows (chapter 10, the AO map exercise; textures on).",
    introducedIn: '10',
    default: false,
  }),
  // Chapter 10, deferred shading (text only in the book): the forward lit pass stays the default.
  deferred: toggle({
    label: 'Deferred shading',
    help: "The opaque scene's surfaces into a G-buffer (albedo and metalness, normal and roughness, emission, depth), then every light in one full-screen pass reading the tiles' light lists; glass stays forward (chapter 10, deferred shading).",
    introducedIn: '10',
    default: false,
  }),
  frameGraph: toggle({
    label: 'Frame graph',
    help: "List the frame's passes with what each reads and writes (not in the book).",
    introducedIn: 'full',
    default: false,
  }),
  // Chapter 9, image-based impostors: in the game and from chapter 9.
  speedometer: choice(['off', 'analog', 'digital', 'both'] as const, {
    label: 'Speedometer',
    help: 'Dial, needle and digits as screen-aligned billboards (9.2 Billboarding, client 9.0).',
    introducedIn: '9',
    default: 'both',
    before: 'off',
  }),
  lensFlares: toggle({
    label: 'Lens flares',
    help: 'Sprites on the line from the sun through the centre, hidden by the depth (chapter 9, client 9.1).',
    introducedIn: '9',
    default: true,
    before: false,
  }),
  treeImpostors: choice(['mesh', 'billboard', 'cloud', 'lod'] as const, {
    label: 'Tree impostors',
    help: 'Each tree its mesh, a picture on a billboard (client 9.2), a billboard cloud (9.3), or by distance: mesh, cloud, billboard.',
    introducedIn: '9',
    default: 'billboard',
    before: 'mesh',
  }),
  billboardMode: choice(['axis', 'viewplane', 'spherical'] as const, {
    label: 'Billboard frame',
    help: 'Turned about the vertical, parallel to the screen, or facing the eye (9.2 Billboarding).',
    introducedIn: '9',
    default: 'axis',
  }),
  // Chapter 11, global illumination: the radiosity of the race's static scene, baked in a Web Worker and
  // drawn as vertex colours (radiosity/radiosity-bake.ts). Off in the game: the bake takes seconds.
  radiosity: toggle({
    label: 'Radiosity (baked light)',
    help: "The static scene's radiosity, baked in a worker, as the ambient light (chapter 11, radiosity).",
    introducedIn: 'full',
    group: 'Chapter 11',
    default: false,
  }),
  radiosityPatchArea: range({
    label: 'Patch area (m²)',
    help: 'The largest radiosity patch (chapter 11, radiosity).',
    introducedIn: 'full',
    group: 'Chapter 11',
    default: 16,
    min: 1,
    max: 1024,
    step: 1,
  }),
  radiosityView: toggle({
    label: 'Radiosity view',
    help: 'The baked surfaces show their radiosity B/π alone (chapter 11, radiosity).',
    introducedIn: 'full',
    group: 'Chapter 11',
    default: false,
  }),
  // Chapter 9's exercise 9.4.2 #2: the car's billboard cloud far away.
  carImpostor: choice(['off', 'on', 'debug'] as const, {
    label: 'Car impostor',
    help: 'A far car as the five faces of its box, each a picture of the car (9.4.2 #2); debug tints them.',
    introducedIn: '9',
    // Off in the game until the lead wires it in (the chapter 9 preset turns it on).
    default: 'off',
  }),
  carImpostorPixels: range({
    label: 'Car impostor below (px)',
    help: "The car is its impostor when its box's diagonal spans fewer pixels on the screen (9.4.2 #2).",
    introducedIn: '9',
    default: 40,
    min: 4,
    max: 400,
    step: 1,
  }),
  // Chapter 9's on-the-fly billboarding: far tree groups as pictures taken from the current view.
  impostorRefreshAngle: range({
    label: 'Impostor refresh angle (°)',
    help: 'Far tree groups as pictures taken on the fly, taken again past this angle; 0: off (chapter 9, on-the-fly billboarding).',
    introducedIn: '9',
    // Off in the game until the lead wires it in (the chapter 9 preset turns it on).
    default: 0,
    min: 0,
    max: 45,
    step: 0.5,
  }),
  // Chapter 9's relief mapping: the façades' and kerbs' height fields (in their relief maps' alpha).
  reliefMapping: choice(['off', 'parallax', 'pom'] as const, {
    label: 'Relief mapping',
    help: "The façades' windows and the kerbs' ribs in depth: parallax mapping, or parallax occlusion mapping (a ray march with a binary-search refinement; chapter 9, relief mapping, Figure 9.12).",
    introducedIn: '9',
    // Off in the game until the lead wires it in (the chapter 9 preset turns it on).
    default: 'off',
  }),
} satisfies Record<string, SettingSpec>;

export type SettingName = keyof typeof settingsSpec;

type ValueOfSpec<S> = S extends BooleanSpec
  ? boolean
  : S extends NumberSpec
    ? number
    : S extends ChoiceSpec<infer V>
      ? V
      : never;

/** Every technique's switch and parameters. */
export type Settings = { -readonly [K in SettingName]: ValueOfSpec<(typeof settingsSpec)[K]> };

/** The settings' names in description order. */
export const settingNames = Object.keys(settingsSpec) as SettingName[];

/** The description of one setting. */
export function specOf(name: SettingName): SettingSpec {
  return settingsSpec[name] as SettingSpec;
}

/** Position of a chapter in the book's order ('full' last). */
export function chapterIndex(chapter: Chapter): number {
  return chapters.indexOf(chapter);
}

/** True when this chapter's client has the setting (it was introduced in this chapter or before). */
export function isIntroducedBy(name: SettingName, chapter: Chapter): boolean {
  return chapterIndex(specOf(name).introducedIn) <= chapterIndex(chapter);
}

/** The settings the panel shows in this chapter: those introduced by it. */
export function settingsShownIn(chapter: Chapter): SettingName[] {
  return settingNames.filter((name) => isIntroducedBy(name, chapter));
}

/**
 * Why `value` is not a valid value of setting `name`, or null when it is: wrong type, outside the
 * range, off the step, or not one of the choices.
 */
export function settingProblem(name: SettingName, value: unknown): string | null {
  const spec = specOf(name);
  switch (spec.kind) {
    case 'boolean':
      return typeof value === 'boolean' ? null : `${name}: ${String(value)} is not true or false`;
    case 'number': {
      if (typeof value !== 'number' || !Number.isFinite(value))
        return `${name}: ${String(value)} is not a number`;
      if (value < spec.min || value > spec.max)
        return `${name}: ${value} is not in [${spec.min}, ${spec.max}]`;
      return null;
    }
    case 'choice':
      return typeof value === 'string' && spec.values.includes(value)
        ? null
        : `${name}: ${JSON.stringify(value)} is not one of ${spec.values.join(', ')}`;
  }
}
