import type { Program } from '../../gl/program';
import type { CameraMatrices, Frame, FrameSetup, PassBuilder } from '../frame';

/**
 * What the lit pass needs of the shadow pass (8.2 Shadow Mapping, the lighting pass): a type only, so
 * the lit pass, which the full client loads at start, carries none of chapter 8's code; the shadow pass
 * (its own chunk, `shadow-map-pass.ts`) is handed to it by the frame plan when shadows are on.
 */
export interface ShadowSource {
  /** True when this frame has maps to sample (a light to cast them). */
  readonly active: boolean;
  /** The receiving half of the shader, appended to the lit fragment shader. */
  readonly receiverShader: string;
  /** Declares, in the lit pass's setup, the maps it samples; returns what `bind` needs. */
  declareReads(builder: PassBuilder, frame: FrameSetup): unknown;
  /** The lit program's defines for this frame's shadows. */
  defines(frame: FrameSetup): Record<string, boolean | number>;
  /** Binds the maps and sets the receiver's uniforms on the lit program (in use). */
  bind(program: Program, frame: Frame, reads: unknown): void;
  /** Puts the maps' sampling state back after the lit pass (the inspector samples them plainly). */
  release(frame: Frame, reads: unknown): void;
}

/**
 * Shadows counted in the stencil buffer (8.5 Shadow Volumes): the lit pass draws the scene with the sun
 * hidden (`receiverShader`), has the volumes counted in its stencil (`drawVolumes`), then adds the sun's
 * share where the count is 0. A type only, like `ShadowSource` (`shadow-volume-pass.ts` is its own chunk).
 */
export interface StencilShadowSource extends ShadowSource {
  drawVolumes(frame: Frame, camera: CameraMatrices): void;
}
