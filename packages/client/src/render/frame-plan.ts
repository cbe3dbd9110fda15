import type { GLContext } from '../gl/context';
import type { Settings } from '../settings/settings';
import type { Box6, CameraMatrices, DrawItem, Pass } from './frame';
import type { IblPass } from './ibl/ibl-pass';
import type { CarImpostorHysteresis } from './impostors/car-impostor-hysteresis';
import { drawsCarImpostor, projectedPixels } from './impostors/car-impostor-rule';
import { lodViewer, treeLevel } from './impostors/forest-lod';
import { isFarTreeGroup } from './impostors/tree-groups';
import type { FrameLights } from './lighting/frame-lights';
import type { MirrorPass } from './mirror/mirror-pass';
import type { MirrorViews } from './mirror/rear-mirror';
import type { DeferredPass } from './passes/deferred-pass';
import type { LitPass } from './passes/lit-pass';
import type { LtcTablePass } from './passes/ltc-table-pass';
import type { MotionBlurPass } from './passes/motion-blur-pass';
import type { SkyPass } from './passes/sky-pass';
import type { TaaPass } from './passes/taa-pass';
import { withComparison } from './post/post-compare';
import { cubeFaceCamera, cubeFaceViewNames } from './reflections/cube-faces';
import type { EnvironmentPass } from './reflections/environment-pass';
import type { LocalShadowPass } from './shadows/local-shadow-pass';
import type { ShadowMapPass } from './shadows/shadow-map-pass';
import type { ShadowVolumePass } from './shadows/shadow-volume-pass';
import { type HdriName, isHdriName } from './sky/hdri-names';
import type { ViewDefinition } from './views';

const impostorPasses = () => import('./passes/impostor-passes');

/** An HDR sky's pass (chapter 7, `skybox=day|sunset|night`): the sky pass with its panorama, fetched with it. */
const hdriSkyPass = async (name: HdriName) => {
  const [{ SkyPass }, { loadHdriSky }] = await Promise.all([
    import('./passes/sky-pass'),
    import('./sky/hdri-loader'),
  ]);
  const panorama = await loadHdriSky(name);
  return (context: GLContext) => new SkyPass(context, panorama);
};

/**
 * How each pass of the client is made. Each pass (with its shaders) is a chunk of its own, loaded the
 * first time a frame needs it: a chapter's techniques are not in the start bundle, and `?chapter=2`
 * downloads the triangle alone (issue 11, the bundle item).
 */
const passModules = {
  triangle: async () => {
    const { TrianglePass } = await import('./passes/triangle-pass');
    return (context: GLContext) => new TrianglePass(context);
  },
  cockpitMask: async () => {
    const { CockpitMaskPass } = await import('./passes/cockpit-mask-pass');
    return (context: GLContext) => new CockpitMaskPass(context);
  },
  flat: async () => {
    const { FlatPass } = await import('./passes/flat-pass');
    return () => new FlatPass();
  },
  // The table of the rectangle lights (`areaLights=ltc`), fetched with its pass's chunk.
  ltcTable: async () => {
    const { LtcTablePass, loadLtcTable } = await import('./passes/ltc-table-pass');
    const table = await loadLtcTable();
    return (context: GLContext) => new LtcTablePass(context, table);
  },
  lit: async () => {
    const { LitPass } = await import('./passes/lit-pass');
    return (context: GLContext) => new LitPass(context);
  },
  // Chapter 10's deferred shading: its G-buffer and light pass, which the lit pass draws with.
  deferred: async () => {
    const { DeferredPass } = await import('./passes/deferred-pass');
    return () => new DeferredPass();
  },
  litTextured: async () => (await import('./texturing/textured-lit-pass')).texturedLitPass(),
  sky: async () => {
    const { SkyPass } = await import('./passes/sky-pass');
    return (context: GLContext) => new SkyPass(context);
  },
  'sky:day': () => hdriSkyPass('day'),
  'sky:sunset': () => hdriSkyPass('sunset'),
  'sky:night': () => hdriSkyPass('night'),
  // Chapter 7's rear mirror (book 7.6): its picture rendered to a texture, then shown on the glass.
  mirror: async () => {
    const { MirrorPass } = await import('./mirror/mirror-pass');
    return () => new MirrorPass();
  },
  // Chapter 7's reflections on the cars (book 7.7.4): the environment they reflect, before the lit scene.
  environment: async () => {
    const { EnvironmentPass } = await import('./reflections/environment-pass');
    return (context: GLContext) => new EnvironmentPass(context);
  },
  // Chapter 7's image-based light (`ibl`): the sky's irradiance and pre-filtered cube, before the lit scene.
  ibl: async () => {
    const { IblPass } = await import('./ibl/ibl-pass');
    return (context: GLContext) => new IblPass(context);
  },
  // Chapter 7's running text (a self-exercise of 7.11.2 Client): a sign floating over the player's car.
  runningText: async () => {
    const { RunningTextPass } = await import('./running-text/running-text-pass');
    return (context: GLContext) => new RunningTextPass(context);
  },
  rearMirror: async () => {
    const { RearMirrorPass } = await import('./mirror/rear-mirror-pass');
    return (context: GLContext) => new RearMirrorPass(context);
  },
  toneMap: async () => {
    const { ToneMapPass } = await import('./passes/tone-map-pass');
    return () => new ToneMapPass();
  },
  wireframe: async () => {
    const { WireframePass } = await import('./passes/wireframe-pass');
    return () => new WireframePass();
  },
  cockpit: async () => {
    const { CockpitPass } = await import('./passes/cockpit-pass');
    return (context: GLContext) => new CockpitPass(context);
  },
  // Chapter 10's post-processing steps, between the lit scene and tone mapping (render/post/post-chain.ts).
  depthOfFieldX: async () => {
    const { DepthOfFieldPass } = await import('./passes/depth-of-field-pass');
    return () => new DepthOfFieldPass('x');
  },
  depthOfFieldY: async () => {
    const { DepthOfFieldPass } = await import('./passes/depth-of-field-pass');
    return () => new DepthOfFieldPass('y');
  },
  blurX: async () => {
    const { BlurPass } = await import('./passes/blur-pass');
    return () => new BlurPass('blur', 'x');
  },
  blurY: async () => {
    const { BlurPass } = await import('./passes/blur-pass');
    return () => new BlurPass('blur', 'y');
  },
  unsharpX: async () => {
    const { BlurPass } = await import('./passes/blur-pass');
    return () => new BlurPass('unsharp', 'x');
  },
  unsharpY: async () => {
    const { BlurPass } = await import('./passes/blur-pass');
    return () => new BlurPass('unsharp', 'y');
  },
  unsharp: async () => {
    const { UnsharpPass } = await import('./passes/unsharp-pass');
    return () => new UnsharpPass();
  },
  particles: async () => {
    const { ParticlePass } = await import('./passes/particle-pass');
    return (context: GLContext) => new ParticlePass(context);
  },
  bloom: async () => {
    const { BloomPass } = await import('./passes/bloom-pass');
    return () => new BloomPass();
  },
  fxaa: async () => {
    const { FxaaPass } = await import('./passes/fxaa-pass');
    return () => new FxaaPass();
  },
  postCompare: async () => {
    const { PostComparePass } = await import('./passes/post-compare-pass');
    return () => new PostComparePass();
  },
  // Chapter 10's screen-space ambient occlusion: the horizon in the depth, its bilateral blur, applied.
  ssao: async () => {
    const { SsaoPass } = await import('./passes/ssao-pass');
    return () => new SsaoPass();
  },
  ssaoBlurX: async () => {
    const { SsaoBlurPass } = await import('./passes/ssao-blur-pass');
    return () => new SsaoBlurPass('x');
  },
  ssaoBlurY: async () => {
    const { SsaoBlurPass } = await import('./passes/ssao-blur-pass');
    return () => new SsaoBlurPass('y');
  },
  ssaoApply: async () => {
    const { SsaoApplyPass } = await import('./passes/ssao-apply-pass');
    return () => new SsaoApplyPass();
  },
  // Temporal antialiasing (beyond the book): the jittered frames averaged along the velocity buffer.
  taa: async () => {
    const { TaaPass } = await import('./passes/taa-pass');
    return () => new TaaPass();
  },
  // Chapter 10's toon edges (client 10.1) and motion blur (client 10.2).
  edgeMask: async () => {
    const { EdgeMaskPass } = await import('./passes/edge-mask-pass');
    return () => new EdgeMaskPass();
  },
  edges: async () => {
    const { EdgesPass } = await import('./passes/edges-pass');
    return () => new EdgesPass();
  },
  motionBlur: async () => {
    const { MotionBlurPass } = await import('./passes/motion-blur-pass');
    return () => new MotionBlurPass();
  },
  shadowMap: async () => {
    const { ShadowMapPass } = await import('./shadows/shadow-map-pass');
    return () => new ShadowMapPass();
  },
  shadowVolumes: async () => {
    const { ShadowVolumePass } = await import('./shadows/shadow-volume-pass');
    return () => new ShadowVolumePass();
  },
  // The headlights' and the nearest lamps' shadow maps (chapter 8, spot and point lights).
  localShadows: async () => {
    const { LocalShadowPass } = await import('./shadows/local-shadow-pass');
    return () => new LocalShadowPass();
  },
  // Chapter 9's passes share one chunk (one import: the start bundle carries one loader, not three).
  lensFlare: async () => {
    const { LensFlarePass } = await impostorPasses();
    return () => new LensFlarePass();
  },
  billboardTrees: async () => {
    const { BillboardTreePass } = await impostorPasses();
    return (context: GLContext) => new BillboardTreePass(context);
  },
  cloudTrees: async () => {
    const { CloudTreePass } = await impostorPasses();
    return (context: GLContext) => new CloudTreePass(context);
  },
  speedometer: async () => {
    const { SpeedometerPass } = await impostorPasses();
    return (context: GLContext) => new SpeedometerPass(context);
  },
  treeGroups: async () => {
    const { TreeGroupPass } = await impostorPasses();
    return (context: GLContext) => new TreeGroupPass(context);
  },
  carImpostors: async () => {
    const { CarImpostorPass } = await impostorPasses();
    return (context: GLContext) => new CarImpostorPass(context);
  },
} satisfies Record<string, () => Promise<(context: GLContext) => Pass>>;

export type PassName = keyof typeof passModules;

/** A pass by its registry name, made on first use (the plan never makes a pass the settings do not use). */
export type PassLookup = (name: PassName) => Pass;

/**
 * The client's passes, each loaded and created the first time a frame needs it (from the settings), so
 * a chapter that never draws a wireframe never downloads or builds its pass, and programs compile on
 * first draw. A frame asks `ready` first: while its passes load, it is not drawn.
 */
export class PassRegistry {
  private readonly context: GLContext;
  private readonly made = new Map<PassName, Pass>();
  private readonly loading = new Set<PassName>();
  private failure: Error | null = null;

  constructor(context: GLContext) {
    this.context = context;
  }

  /**
   * True when every pass named is made. Otherwise starts loading those that are not (once each) and
   * calls `onLoaded` when one arrives; a pass that failed to load is thrown here, naming it.
   */
  ready(names: readonly PassName[], onLoaded: () => void): boolean {
    if (this.failure) throw this.failure;
    let ready = true;
    for (const name of names) {
      if (this.made.has(name)) continue;
      ready = false;
      if (this.loading.has(name)) continue;
      this.loading.add(name);
      passModules[name]().then(
        (make) => {
          this.made.set(name, make(this.context));
          this.loading.delete(name);
          onLoaded();
        },
        (error: unknown) => {
          this.failure = new Error(`render: pass "${name}" did not load: ${(error as Error).message}`);
          onLoaded();
        },
      );
    }
    return ready;
  }

  readonly get: PassLookup = (name) => {
    const pass = this.made.get(name);
    if (!pass) throw new Error(`render: pass "${name}" is used before it is loaded (ask ready() first)`);
    return pass;
  };

  /** True when this pass is made (loaded). */
  readonly has = (name: PassName): boolean => this.made.has(name);

  /** The passes made so far. */
  names(): PassName[] {
    return [...this.made.keys()];
  }
}

/**
 * The settings of a frame drawn at start-up while some of its passes still load: without the passes
 * that only embellish the picture (the sky box — the scene's clear colour is the sky's —, the flares,
 * the speedometer, the glow, the antialiasing, the particles; the trees' impostors, the trees drawn as
 * their meshes meanwhile). The race shows as soon as the lit scene can draw and the rest joins a moment
 * later (`App` draws such frames only until its first whole one; `window.nvmc.ready` waits for that).
 */
export function plainerWhileLoading(settings: Settings, loaded: (name: PassName) => boolean): Settings {
  const impostors = (
    settings.treeImpostors === 'billboard' || settings.treeImpostors === 'lod' ? ['billboardTrees'] : []
  )
    .concat(settings.treeImpostors === 'cloud' || settings.treeImpostors === 'lod' ? ['cloudTrees'] : [])
    .every((name) => loaded(name as PassName));
  return {
    ...settings,
    skybox: skyPassName(settings) && loaded(skyPassName(settings)!) ? settings.skybox : 'off',
    lensFlares: settings.lensFlares && loaded('lensFlare'),
    speedometer: loaded('speedometer') ? settings.speedometer : 'off',
    bloom: settings.bloom && loaded('bloom'),
    antialiasing: loaded(settings.antialiasing === 'taa' ? 'taa' : 'fxaa') ? settings.antialiasing : 'off',
    particles: settings.particles && loaded('particles'),
    treeImpostors: impostors ? settings.treeImpostors : 'mesh',
    carImpostor: loaded('carImpostors') ? settings.carImpostor : 'off',
    impostorRefreshAngle: loaded('treeGroups') ? settings.impostorRefreshAngle : 0,
  };
}

/** True when this frame shows the cockpit (book client 5.0): its switch is on and the driver's view is on. */
export function showsCockpit(settings: Settings, cameraName: string): boolean {
  return settings.scene === 'race' && settings.cockpit && cameraName === 'driver';
}

/**
 * The frame as the book's rendering loop (ARCHITECTURE.md, "The renderer"), chosen by the settings:
 *
 *   chapter 2          the triangle alone;
 *   chapters 3–4       the filled scene, then its wireframe (chapter 5, "The depth buffer");
 *   driver's view (5)  the cockpit's stencil mask first, the scene, the cockpit itself last;
 *   chapter 6          the lit scene into a half-float target, tone mapped onto the screen (its depth
 *                      copied along), then the wireframe and the cockpit (its mask after the scene:
 *                      the lit scene has its own depth and stencil);
 *   chapter 10         between the lit scene and tone mapping, the post-processing steps
 *                      (`postPassNames`), each reading the picture the step before made;
 *   chapter 7          the lit scene textured (litTextured), the sky where the scene left the far plane;
 *   chapter 9          the sun's lens flares after the lit scene, reading its depth (client 9.1), and
 *                      the speedometer over the finished frame (client 9.0);
 *
 * then the renderer presents the screen on the canvas. Later chapters add lines here: shadow maps
 * before the scene (§8.2 "Shadow Mapping"), the sky (§7.7.3), the rear mirror (§7.6), reflections
 * (§7.7.4), billboards (chapter 9), particles, post-processing (§10.1).
 */
export function framePasses(passes: PassLookup, settings: Settings, cameraName: string): Pass[] {
  const list = framePassNames(settings, cameraName).map(passes);
  // The lit pass samples the maps the shadow pass drew (chapter 8): it is handed the pass, or none.
  const lit = list.find((pass) => pass.name === 'lit') as LitPass | undefined;
  if (lit) {
    lit.shadows = (list.find((pass) => pass.name === 'shadowMap') as ShadowMapPass | undefined) ?? null;
    // And the rectangle lights' table (`areaLights=ltc`), or none.
    lit.ltc = (list.find((pass) => pass.name === 'ltcTable') as LtcTablePass | undefined) ?? null;
    lit.volumes =
      (list.find((pass) => pass.name === 'shadowVolumes') as ShadowVolumePass | undefined) ?? null;
    lit.localShadows =
      (list.find((pass) => pass.name === 'localShadows') as LocalShadowPass | undefined) ?? null;
    lit.deferred = (list.find((pass) => pass.name === 'deferred') as DeferredPass | undefined) ?? null;
  }
  const sky = (list.find((pass) => pass.name === 'sky') as SkyPass | undefined) ?? null;
  // The cars' environment (book 7.7.4) is drawn with the lit pass's programs and sampled by it.
  const environment = list.find((pass) => pass.name === 'environment') as EnvironmentPass | undefined;
  if (lit) lit.environment = environment ?? null;
  if (environment) {
    environment.lit = lit ?? null;
    environment.sky = sky;
  }
  // The image-based light is made from the sky pass's cube and lights the lit pass's materials.
  const ibl = list.find((pass) => pass.name === 'ibl') as IblPass | undefined;
  if (lit) lit.ibl = ibl ?? null;
  if (ibl) ibl.sky = sky;
  // The rear mirror draws its scene with the lit pass's programs and the sky pass's cube (book 7.6).
  const mirror = list.find((pass) => pass.name === 'mirror') as MirrorPass | undefined;
  if (mirror) {
    mirror.lit = lit ?? null;
    mirror.sky = sky;
  }
  // Motion blur reprojects the sky with the camera the lit pass's velocities were measured from.
  const motionBlur = list.find((pass) => pass.name === 'motion-blur') as MotionBlurPass | undefined;
  if (motionBlur) motionBlur.history = lit?.motion ?? null;
  const taa = list.find((pass) => pass.name === 'taa') as TaaPass | undefined;
  if (taa) taa.history = lit?.motion ?? null;
  return list;
}

/** The names of `framePasses`, in order (what the registry must have loaded before the frame draws). */
export function framePassNames(settings: Settings, cameraName: string): PassName[] {
  if (settings.scene === 'triangle') return ['triangle'];
  const cockpit = showsCockpit(settings, cameraName);
  const list: PassName[] = [];
  // Chapter 9's overlays come last: the sun's flares over the scene (under the cockpit, which is nearer
  // than the lens sees past), the speedometer over everything.
  const speedometer = settings.speedometer !== 'off';
  if (settings.lighting) {
    if (drawsShadowMaps(settings)) list.push('shadowMap');
    if (drawsShadowVolumes(settings)) list.push('shadowVolumes');
    if (drawsLocalShadows(settings)) list.push('localShadows');
    // The image-based light before the reflections: the dynamic cube's faces are lit with it.
    if (drawsImageBasedLight(settings)) list.push('ibl');
    if (drawsReflections(settings)) list.push('environment');
    if (settings.areaLights === 'ltc') list.push('ltcTable');
    if (settings.deferred) list.push('deferred');
    list.push(settings.textures ? 'litTextured' : 'lit');
    if (drawsTreeBillboards(settings)) list.push('billboardTrees');
    if (drawsTreeClouds(settings)) list.push('cloudTrees');
    if (drawsCarImpostors(settings)) list.push('carImpostors');
    if (drawsTreeGroups(settings)) list.push('treeGroups');
    const sky = skyPassName(settings);
    if (sky) list.push(sky);
    if (settings.runningText && settings.scene === 'race') list.push('runningText');
    if (drawsMirror(settings)) list.push('mirror');
    list.push(...withComparison(postPassNames(settings), settings), 'toneMap');
    if (cockpit) list.push('cockpitMask');
    if (settings.wireframe) list.push('wireframe');
    if (settings.lensFlares) list.push('lensFlare');
    if (cockpit) list.push('cockpit');
    if (settings.antialiasing === 'fxaa') list.push('fxaa');
    if (drawsMirror(settings)) list.push('rearMirror');
    if (speedometer) list.push('speedometer');
    return list;
  }
  if (cockpit) list.push('cockpitMask');
  list.push('flat');
  if (settings.wireframe) list.push('wireframe');
  if (cockpit) list.push('cockpit');
  if (speedometer) list.push('speedometer');
  return list;
}

/** True when the sun's shadow maps are drawn (chapter 8): a map mode, or either mode with `shadowCompare`. */
export function drawsShadowMaps(settings: Settings): boolean {
  return settings.shadows !== 'off' && (settings.shadows !== 'volumes' || settings.shadowCompare);
}

/** True when the headlights or the nearest lamps may cast shadows (chapter 8): the race, lit per pixel. */
export function drawsLocalShadows(settings: Settings): boolean {
  return (
    settings.scene === 'race' &&
    settings.shading !== 'gouraud' &&
    (settings.headlightShadows || settings.lampShadows > 0)
  );
}

/** True when the sun's shadow volumes are drawn (8.5): `shadows=volumes`, or any mode with `shadowCompare`. */
export function drawsShadowVolumes(settings: Settings): boolean {
  return settings.shadows === 'volumes' || (settings.shadows !== 'off' && settings.shadowCompare);
}

/**
 * Chapter 10's steps on the lit scene's linear picture, in order: ambient occlusion (screen-space AO),
 * the particles, the toon client's edges (10.1), motion
 * blur along the velocity buffer (client 10.2), the photographer's depth of field
 * (10.1.2, client 10.0), the blur (10.1.1), unsharp masking (its own Gaussian, then the sum).
 */
export function postPassNames(settings: Settings): PassName[] {
  const list: PassName[] = [];
  // Ambient occlusion darkens the lit scene's own ambient light, before anything is drawn over it.
  if (settings.ssao) list.push('ssao', 'ssaoBlurX', 'ssaoBlurY', 'ssaoApply');
  // TAA on the scene's own picture, before the particles (which write no velocity) and the lens effects.
  if (settings.antialiasing === 'taa') list.push('taa');
  // The particles first: rain and smoke are part of the scene the lens and the blurs see (book chapter 10, particle systems).
  if (settings.particles && settings.scene === 'race') list.push('particles');
  // The outlines first (from the scene's own depth and normals), then the blur along each pixel's motion.
  if (settings.edges !== 'off') list.push('edgeMask', 'edges');
  if (settings.motionBlur) list.push('motionBlur');
  if (settings.depthOfField) list.push('depthOfFieldX', 'depthOfFieldY');
  if (settings.blur !== 'off') list.push('blurX', 'blurY');
  if (settings.unsharp > 0) list.push('unsharpX', 'unsharpY', 'unsharp');
  // The glow last, from the finished linear picture, just before tone mapping.
  if (settings.bloom) list.push('bloom');
  return list;
}

/** True when the frame has the rear mirror (book client 7.1): the race, lit. */
export function drawsMirror(settings: Settings): boolean {
  return settings.scene === 'race' && settings.lighting && settings.mirror;
}

/** True when the cars reflect their environment (book client 7.4): the race, lit, per pixel. */
export function drawsReflections(settings: Settings): boolean {
  return (
    settings.scene === 'race' &&
    settings.lighting &&
    settings.reflections !== 'off' &&
    settings.shading !== 'gouraud'
  );
}

/** The sky's pass: the procedural sky's, an HDR panorama's (chapter 7, 7.7.3), or none. */
export function skyPassName(settings: Settings): PassName | null {
  if (settings.skybox === 'procedural') return 'sky';
  return isHdriName(settings.skybox) ? `sky:${settings.skybox}` : null;
}

/** True when the sky lights the PBR materials (chapter 7, `ibl`): lit per pixel. */
export function drawsImageBasedLight(settings: Settings): boolean {
  return settings.scene !== 'triangle' && settings.lighting && settings.ibl && settings.shading !== 'gouraud';
}

/** True when some trees are drawn as impostors (chapter 9) instead of their meshes: lit frames only. */
function drawsTreeImpostors(settings: Settings): boolean {
  return (
    settings.scene === 'race' &&
    settings.lighting &&
    settings.treesAndLamps &&
    settings.treeImpostors !== 'mesh'
  );
}

/** True when the trees, or the far ones (`lod`), are drawn as billboards (book client 9.2). */
export function drawsTreeBillboards(settings: Settings): boolean {
  return (
    drawsTreeImpostors(settings) &&
    (settings.treeImpostors === 'billboard' || settings.treeImpostors === 'lod')
  );
}

/** True when the trees, or those in the middle distance (`lod`), are billboard clouds (book client 9.3). */
export function drawsTreeClouds(settings: Settings): boolean {
  return (
    drawsTreeImpostors(settings) && (settings.treeImpostors === 'cloud' || settings.treeImpostors === 'lod')
  );
}

/**
 * The forest's level of detail (render/impostors/forest-lod.ts) as two views' copy filters: the camera's
 * view keeps the trees near enough for their meshes, the `trees` view the others (its passes draw them).
 */
function treeCopies(settings: Settings, camera: CameraMatrices, meshes: boolean) {
  const viewer = lodViewer(camera.view);
  return (item: DrawItem, model: Float32Array) =>
    !isTreeMesh(item) || (treeLevel(settings.treeImpostors, model, viewer) === 'mesh') === meshes;
}

/** A tree's trunk or crown (race-draw-items.ts names them), which chapter 9's impostors replace. */
function isTreeMesh(item: DrawItem): boolean {
  return item.mesh.name.startsWith('tree.');
}

/** Trees and lamps, which the book builds from primitives in chapter 3 (switchable). */
function isTreeOrLamp(item: DrawItem): boolean {
  return item.group === 'treesAndLamps';
}

/**
 * What the camera's view draws: every item, less the trees and lamps when they are switched off, less
 * the player's own car in the driver's view (the eye is inside it: its body would hide the road).
 */
function viewIncludes(settings: Settings, cameraName: string): ((item: DrawItem) => boolean) | undefined {
  const driver = cameraName === 'driver';
  // Every tree is an impostor (drawn by the trees' passes), or, with the level of detail, the near ones
  // are meshes here (`treeCopies`).
  const billboards = drawsTreeImpostors(settings) && settings.treeImpostors !== 'lod';
  if (settings.treesAndLamps && !driver && !billboards) return undefined;
  return (item) =>
    (settings.treesAndLamps || !isTreeOrLamp(item)) &&
    !(driver && item.playerCar === true) &&
    !(billboards && isTreeMesh(item));
}

/**
 * The views of the frame: the camera's, culled as the settings say, with the cockpit's stencil mask
 * when it is the driver's. (Later: the sun for shadow maps, the rear mirror, cube-map faces.)
 */
export function frameViews(
  settings: Settings,
  cameraName: string,
  camera: CameraMatrices,
  around: {
    mirror?: MirrorViews | null;
    carPosition?: ArrayLike<number> | null;
    /** The cars this frame, for chapter 9's car impostor: their body matrices, the model's box, the
     * canvas's height in pixels. */
    cars?: CarsInView | null;
  } = {},
): ViewDefinition[] {
  const mirror = around.mirror ?? null;
  if (settings.scene !== 'race') return [];
  const lodOn = drawsTreeImpostors(settings) && settings.treeImpostors === 'lod';
  // On-the-fly impostors (chapter 9): the trees of far groups are the tree-group pass's, in no other view.
  const groupsOn = drawsTreeGroups(settings);
  const eye = lodViewer(camera.view).eye;
  const inFarGroup = (item: DrawItem, model: Float32Array) =>
    isTreeMesh(item) && isFarTreeGroup(model[12], model[14], eye);
  const nearGroups = groupsOn ? (item: DrawItem, model: Float32Array) => !inFarGroup(item, model) : undefined;
  const trees = both(lodOn ? treeCopies(settings, camera, true) : undefined, nearGroups);
  const carsAsImpostors =
    drawsCarImpostors(settings) && around.cars ? carImpostorCopies(settings, camera, around.cars) : null;
  const views: ViewDefinition[] = [
    {
      name: 'camera',
      camera,
      frustumCulling: settings.frustumCulling,
      instancing: settings.instancing,
      include: viewIncludes(settings, cameraName),
      includeInstance: both(trees, carsAsImpostors && ((item, model) => !carsAsImpostors(item, model))),
      options: { cockpitMask: showsCockpit(settings, cameraName) },
    },
  ];
  // The cars far enough to be drawn as their billboard clouds (render/passes/car-impostor-pass.ts).
  if (drawsCarImpostors(settings)) {
    const include = viewIncludes(settings, cameraName);
    views.push({
      name: 'carImpostors',
      camera,
      frustumCulling: settings.frustumCulling,
      instancing: false,
      include: (item) => item.group === 'cars' && (!include || include(item)),
      includeInstance: carsAsImpostors ?? (() => false),
    });
  }
  // The trees the billboards of chapter 9 stand for, culled by the same camera (render/passes/billboard-tree-pass.ts).
  if (drawsTreeImpostors(settings))
    views.push({
      name: 'trees',
      camera,
      frustumCulling: settings.frustumCulling,
      instancing: false,
      include: isTreeMesh,
      includeInstance: both(lodOn ? treeCopies(settings, camera, false) : undefined, nearGroups),
    });
  // The far groups' trees, every one (a group's picture holds all its trees, in view or not).
  if (groupsOn)
    views.push({
      name: 'treeGroups',
      camera,
      frustumCulling: false,
      instancing: false,
      include: isTreeMesh,
      includeInstance: inFarGroup,
    });
  // The rear mirror's view (book 7.6): what the driver sees in the glass, without the player's own car
  // (the eye is inside it), or the plain rear camera of the later book clients.
  if (drawsMirror(settings) && mirror)
    views.push({
      name: 'mirror',
      camera: settings.mirrorView === 'rear' ? mirror.rear : mirror.mirror,
      frustumCulling: settings.frustumCulling,
      instancing: settings.instancing,
      include: viewIncludes(settings, 'driver'),
      options: { mirrorCorners: mirror.corners.map((c) => [c[0], c[1], c[2]]) },
    });
  // The six faces of the cube map round the player's car (book 7.7.4.1: 1.5 m above its origin [CODE]),
  // each the scene less the car; the environment pass asks for the faces it draws this frame.
  const car = around.carPosition;
  if (drawsReflections(settings) && settings.reflections === 'dynamic' && car) {
    const centre = [car[0], car[1] + 1.5, car[2]];
    cubeFaceViewNames.forEach((name, face) => {
      views.push({
        name,
        camera: cubeFaceCamera(centre, face),
        frustumCulling: settings.frustumCulling,
        instancing: settings.instancing,
        include: viewIncludes(settings, 'driver'),
      });
    });
  }
  return views;
}

/** What chapter 9's car impostor needs of the cars: each body's matrix, the model's box, the canvas height. */
export interface CarsInView {
  bodies: readonly ArrayLike<number>[];
  /** Each body's car id and the switch that remembers which cars are impostors (hysteresis); without
   * them every frame decides afresh. */
  ids?: readonly number[];
  hysteresis?: CarImpostorHysteresis;
  box: { min: readonly number[]; max: readonly number[] };
  heightPixels: number;
}

/** Both instance filters (either may be absent). */
function both(
  a: ((item: DrawItem, model: Float32Array) => boolean) | null | undefined,
  b: ((item: DrawItem, model: Float32Array) => boolean) | null | undefined,
): ((item: DrawItem, model: Float32Array) => boolean) | undefined {
  if (!a) return b ?? undefined;
  if (!b) return a;
  return (item, model) => a(item, model) && b(item, model);
}

/** True when far tree groups are on-the-fly impostors (chapter 9): the race, lit, trees on, an angle > 0. */
export function drawsTreeGroups(settings: Settings): boolean {
  return (
    settings.scene === 'race' &&
    settings.lighting &&
    settings.treesAndLamps &&
    settings.impostorRefreshAngle > 0
  );
}

/** True when far cars are drawn as their billboard clouds (chapter 9, 9.4.2 #2): the race, lit. */
export function drawsCarImpostors(settings: Settings): boolean {
  return settings.scene === 'race' && settings.lighting && settings.carImpostor !== 'off';
}

/**
 * The copies of the cars' pieces that belong to a car drawn as its impostor (the screen-space diagonal
 * rule, render/impostors/car-impostor-rule.ts, decided once a car from its box's centre, with
 * hysteresis where the cars come with their ids): a piece belongs to the car whose body is nearest it.
 */
function carImpostorCopies(settings: Settings, camera: CameraMatrices, cars: CarsInView) {
  const { min, max } = cars.box;
  const local = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
  const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  const depths = cars.bodies.map((b) => {
    const centre = [0, 1, 2].map(
      (r) => b[r] * local[0] + b[4 + r] * local[1] + b[8 + r] * local[2] + b[12 + r],
    );
    // The book's rule measures the segment at the depth of the box's centre in the view (9.4.2 #2 hint).
    const v = camera.view;
    return -(v[2] * centre[0] + v[6] * centre[1] + v[10] * centre[2] + v[14]);
  });
  // Kept per car id with a band (impostors/car-impostor-hysteresis.ts), so a car at the switch distance
  // does not flip every frame.
  const far =
    cars.hysteresis && cars.ids
      ? cars.hysteresis.update(
          cars.ids,
          depths.map((depth) => projectedPixels(diagonal, depth, camera.projection, cars.heightPixels)),
          settings.carImpostorPixels,
        )
      : depths.map((depth) =>
          drawsCarImpostor(depth, diagonal, camera.projection, cars.heightPixels, settings.carImpostorPixels),
        );
  return (item: DrawItem, model: Float32Array): boolean => {
    if (item.group !== 'cars') return false;
    let nearest = -1;
    let best = Number.POSITIVE_INFINITY;
    cars.bodies.forEach((b, i) => {
      const d = (b[12] - model[12]) ** 2 + (b[13] - model[13]) ** 2 + (b[14] - model[14]) ** 2;
      if (d < best) [best, nearest] = [d, i];
    });
    return nearest >= 0 && far[nearest];
  };
}

/** The light views of the frame's shadow passes (the sun's cascades, chapter 8; the shadow volumes' casters,
 * 8.5; the headlights' and lamps' maps), or none without them. */
export function shadowViews(
  passes: readonly Pass[],
  settings: Settings,
  camera: CameraMatrices,
  lights: FrameLights | null,
  sceneBox: Box6,
): ViewDefinition[] {
  const shadowMap = passes.find((pass) => pass.name === 'shadowMap') as ShadowMapPass | undefined;
  const volumes = passes.find((pass) => pass.name === 'shadowVolumes') as ShadowVolumePass | undefined;
  const local = passes.find((pass) => pass.name === 'localShadows') as LocalShadowPass | undefined;
  const sun = lights?.list.directional[0];
  const towardsSun = sun ? sun.direction : null;
  return [
    ...(shadowMap ? shadowMap.views(settings, camera, towardsSun, sceneBox) : []),
    ...(volumes ? volumes.views(settings, camera, towardsSun, sceneBox) : []),
    ...(local ? local.views(settings, camera, lights?.list.spot ?? [], lights?.list.point ?? []) : []),
  ];
}
