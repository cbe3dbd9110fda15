import type { GLContext } from '../gl/context';
import type { Settings } from '../settings/settings';
import type { CameraMatrices, DrawItem, Pass } from './frame';
import { CockpitMaskPass } from './passes/cockpit-mask-pass';
import { CockpitPass } from './passes/cockpit-pass';
import { FlatPass } from './passes/flat-pass';
import { LitPass } from './passes/lit-pass';
import { ToneMapPass } from './passes/tone-map-pass';
import { TrianglePass } from './passes/triangle-pass';
import { WireframePass } from './passes/wireframe-pass';
import type { ViewDefinition } from './views';

/** How each pass of the client is made; the registry makes one the first frame that uses it. */
const passFactories = {
  triangle: (context: GLContext) => new TrianglePass(context),
  cockpitMask: (context: GLContext) => new CockpitMaskPass(context),
  flat: () => new FlatPass(),
  lit: (context: GLContext) => new LitPass(context),
  toneMap: () => new ToneMapPass(),
  wireframe: () => new WireframePass(),
  cockpit: (context: GLContext) => new CockpitPass(context),
};

export type PassName = keyof typeof passFactories;

/** A pass by its registry name, made on first use (the plan never makes a pass the settings do not use). */
export type PassLookup = (name: PassName) => Pass;

/**
 * The client's passes, each created the first time a frame needs it (from the settings), so a chapter
 * that never draws a wireframe never builds its pass, and programs compile on first draw.
 */
export class PassRegistry {
  private readonly context: GLContext;
  private readonly made = new Map<PassName, Pass>();

  constructor(context: GLContext) {
    this.context = context;
  }

  readonly get: PassLookup = (name) => {
    let pass = this.made.get(name);
    if (!pass) {
      pass = passFactories[name](this.context) as Pass;
      this.made.set(name, pass);
    }
    return pass;
  };

  /** The passes made so far. */
  names(): PassName[] {
    return [...this.made.keys()];
  }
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
 *
 * then the renderer presents the screen on the canvas. Later chapters add lines here: shadow maps
 * before the scene (§8.2 "Shadow Mapping"), the sky (§7.7.3), the rear mirror (§7.6), reflections
 * (§7.7.4), billboards (chapter 9), particles, post-processing (§10.1).
 */
export function framePasses(passes: PassLookup, settings: Settings, cameraName: string): Pass[] {
  if (settings.scene === 'triangle') return [passes('triangle')];
  const cockpit = showsCockpit(settings, cameraName);
  const list: Pass[] = [];
  if (settings.lighting) {
    list.push(passes('lit'), passes('toneMap'));
    if (cockpit) list.push(passes('cockpitMask'));
    if (settings.wireframe) list.push(passes('wireframe'));
    if (cockpit) list.push(passes('cockpit'));
    return list;
  }
  if (cockpit) list.push(passes('cockpitMask'));
  list.push(passes('flat'));
  if (settings.wireframe) list.push(passes('wireframe'));
  if (cockpit) list.push(passes('cockpit'));
  return list;
}

/** Trees and lamps, which the book builds from primitives in chapter 3 (switchable). */
function isTreeOrLamp(item: DrawItem): boolean {
  return item.group === 'treesAndLamps';
}

/**
 * The views of the frame: the camera's, culled as the settings say, with the cockpit's stencil mask
 * when it is the driver's. (Later: the sun for shadow maps, the rear mirror, cube-map faces.)
 */
export function frameViews(settings: Settings, cameraName: string, camera: CameraMatrices): ViewDefinition[] {
  if (settings.scene !== 'race') return [];
  return [
    {
      name: 'camera',
      camera,
      frustumCulling: settings.frustumCulling,
      instancing: settings.instancing,
      include: settings.treesAndLamps ? undefined : (item) => !isTreeOrLamp(item),
      options: { cockpitMask: showsCockpit(settings, cameraName) },
    },
  ];
}
