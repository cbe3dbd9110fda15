import type { BrdfName, Material } from '@nvmc/scene';
import type { mat4 } from 'gl-matrix';
import type { GLContext } from '../gl/context';
import type { MipChainTexture } from '../gl/mip-chain-texture';
import type { Settings } from '../settings/settings';
import type { TargetRef, ViewRef } from './frame-graph';
import type { TargetDescription } from './frame-resources';
import type { FullScreenTriangle } from './full-screen-triangle';
import type { GpuMesh, MeshArrays } from './gpu-mesh';
import type { FrameLights } from './lighting/frame-lights';
import type { ParticleInput } from './particles/particle-input';
import type { ProgramCache } from './program-cache';
import type { View } from './views';

/** What a camera hands the renderer. */
export interface CameraMatrices {
  view: mat4;
  projection: mat4;
  /** projection · view */
  viewProjection: mat4;
}

/** Axis-aligned box, [minx, miny, minz, maxx, maxy, maxz]. */
export type Box6 = [number, number, number, number, number, number];

/** One thing to draw: a mesh, where (one model matrix per instance), its material, its colours. */
export interface DrawItem {
  mesh: GpuMesh;
  /** Model matrices, column-major; one per instance (trees, lamps, wheels) or one (track, body). */
  instances: readonly Float32Array[];
  /** What its surface is (`@nvmc/scene`'s materials, built from the race and the car). */
  material: Material;
  /** Wireframe colour (the flat fill of chapters 3–5 is the material's base colour). */
  edgeColor: readonly [number, number, number];
  /** The mesh's own bounding box (before its model matrix), for frustum culling. */
  localBounds: Box6;
  /** True when the instances move (cars): tested one by one each frame instead of through the BVH. */
  dynamic?: boolean;
  /** Which group of the scene it belongs to, for the settings that switch groups off (chapter 3's trees
   * and lamps). */
  group?: 'scenery' | 'treesAndLamps' | 'cars';
  /** False for what casts no shadow (the ghost car, see-through and not there); absent: it casts. */
  castsShadow?: boolean;
  /** Part of the player's own car: the driver's view, from inside it, leaves it out (the cockpit stands
   * for it, book client 5.0). */
  playerCar?: boolean;
  /** Which piece of a car it is: its body (not paint), its paint, a wheel (chapter 9's car impostor
   * finds each car by its body and its paint by the paint's material). */
  carPart?: 'body' | 'paint' | 'wheel';
  /**
   * How many times the usual polygon offset pushes this item back: the ground shares the road's
   * plane, so it is pushed back further and the road always wins the depth test.
   */
  depthBias?: number;
  /**
   * A cut-out picture over the mesh's uvs whose alpha is 0 or 1 (exercise 8.6.2 #2's glass panel): the
   * shadow passes discard its texels under ½ (`shadowAlphaTest`), the lit pass prints it on the glass.
   */
  coverage?: MipChainTexture;
}

/**
 * An item with the instances one view kept this frame, packed back to back (16 floats each), and the
 * vertex arrays reading that view's instance buffer (null until uploaded, or without instancing).
 */
export interface DrawBatch {
  item: DrawItem;
  matrices: Float32Array;
  count: number;
  arrays: MeshArrays | null;
}

/** What every pass's setup sees of the frame: sizes, the settings, which views exist. */
export interface FrameSetup {
  /** Canvas size in pixels. */
  width: number;
  height: number;
  settings: Settings;
  /** Background, linear RGB: what the first pass writing the scene's colour clears it to. */
  clearColor: readonly [number, number, number];
  /** Names of the views this frame defines (the camera, later the sun, the mirror…). */
  viewNames: readonly string[];
  /** The frame's lights in view space (chapter 6); null when the frame is not lit. */
  lights: FrameLights | null;
  /** Depth of field's focus distance, metres, when something sets it (the player's car's depth in
   * every camera, book 10.1.2: render/post/car-focus.ts); absent, the `focusDistance` setting. */
  focusDistance?: number;
  /** The camera's sub-pixel jitter this frame, pixels (`antialiasing=taa`: render/post/taa-jitter.ts). */
  jitter?: readonly [number, number];
  /**
   * The material lab's split screen: the left half lit with the first model, the right with the second;
   * `classes`: that half lights each material with its class's model (`brdfPaint`, …; material-class.ts).
   */
  split?: readonly [BrdfName | 'classes', BrdfName | 'classes'] | null;
  /** The player's car as the dashboard gadgets show it (chapter 9's speedometer); null without a race. */
  player: { speedKmh: number; cameraName: string } | null;
  /** The race's state the particles come from (chapter 10: rain, smoke, sparks, confetti); null: none. */
  effects?: ParticleInput | null;
}

/** What every pass's execute is given: the setup's figures plus the GL context, programs and helpers. */
export interface Frame extends FrameSetup {
  context: GLContext;
  programs: ProgramCache;
  fullScreen: FullScreenTriangle;
}

/** Declares, in a pass's setup, what the pass uses this frame (render/frame-graph.ts does the rest). */
export interface PassBuilder {
  /** A new target of the frame; this pass writes all of it, clearing what `clear` names first. */
  create(name: string, description: TargetDescription, clear?: ClearValues): TargetRef;
  /** An attachment (`screen.color`) or a whole target (`shadow.sun`) this pass draws into. */
  write(name: string, options?: { clear?: ClearValue }): TargetRef;
  /** An attachment or a whole target this pass samples or tests against: an earlier pass must have written
   * it. */
  read(name: string): TargetRef;
  /** A view to draw: culled once this frame, its own batches. */
  view(name: string): ViewRef;
  /** True when an earlier pass of this frame writes this attachment (the inspector says when a buffer is
   * empty by design). */
  written(name: string): boolean;
  /** Every target of the frame known so far, by name, with its description. */
  targets(): ReadonlyMap<string, TargetDescription>;
}

/** A colour (rgb or rgba), a depth or a stencil value to clear an attachment to. */
export type ClearValue = number | readonly number[];
export interface ClearValues {
  color?: readonly number[];
  /** Per colour attachment of an MRT target (`color0`, `color1`…), where it differs from `color`. */
  colors?: readonly (readonly number[] | undefined)[];
  depth?: number;
  stencil?: number;
}

/**
 * A rendering technique (STYLE.md principle 2 and "The frame graph, by example"): `setup` declares
 * the targets it creates, reads and writes and the views it draws, and returns the handles `execute`
 * draws with. The renderer runs every setup first, checks the order, allocates the targets, culls the
 * views, then runs every execute with the pass's written target bound.
 */
export interface Pass<R = unknown> {
  readonly name: string;
  /** A learner's tool (the inspector): its draws are counted apart from the frame's. */
  readonly tool?: boolean;
  /** Texture reads per pixel of its last execute (chapter 10's post-processing; the HUD sums them). */
  readonly tapsPerPixel?: number;
  /**
   * False while the pass's picture is still being built over several frames (the image-based light's
   * pre-filtered levels): `window.nvmc.ready` waits, and the app draws again, until every pass is settled.
   */
  settled?(): boolean;
  setup(builder: PassBuilder, frame: FrameSetup): R;
  execute(frame: Frame, resources: R): void;
}

export type { View };
