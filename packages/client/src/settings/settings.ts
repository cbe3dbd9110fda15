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

/**
 * The one settings object that holds every technique's switch and parameters: the renderer runs a pass only when its switch is on, the cameras take their
 * parameters from here, the settings panel shows it and the URL carries it.
 *
 * Each setting is described once — its kind, range or choices, default, label, the book chapter that
 * introduces it and the value it has before that chapter — and everything else (the `Settings` type,
 * chapter presets, URL parsing and writing, the panel) is derived from the description.
 */

/** The book's chapters that have a client, in order; 'full' is everything built so far. */
export const chapters = ['2', '3', '4', '5', 'full'] as const;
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
  scene: choice(['triangle', 'race'] as const, {
    label: 'Scene',
    help: 'Chapter 2 draws one triangle, the first WebGL program (book chapter 2); from chapter 3 on, the race.',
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
  logPanel: toggle({
    label: 'Log panel',
    help: "The book's NVMC.log under the canvas: what the client does, key by key (the ` key shows and hides it).",
    introducedIn: '2',
    // The game (full) opens without it; the chapter presets, which teach with it, show it.
    default: false,
  }),
  frameGraph: toggle({
    label: 'Frame graph',
    help: "List the frame's passes with what each reads and writes (not in the book).",
    introducedIn: 'full',
    default: false,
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
