import type { Program } from '../../gl/program';
import type { Settings } from '../../settings/settings';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import { FullScreenTriangle } from '../full-screen-triangle';
import { type SceneBuffers, sceneBuffers, unwrittenVelocity } from '../post/scene-buffers';
import deferredLightShader from '../shaders/deferred-light.frag.glsl?raw';
import { litTextureUnits } from '../texture-units';

/**
 * The G-buffer (book chapter 10, deferred shading): 0 the base colour's square root (8 bits spend their
 * steps on the dark colours, as sRGB does) and the metalness, 1 the view-space normal and the roughness,
 * then the velocity when a step needs it (chapter 10's motion blur, TAA), then the emission and the
 * specular, then the view-space position (32-bit floats: the light pass's P is the forward pass's to
 * the bit, where the depth would give it back with the polygon offset in it); the depth, and in the
 * stencil each pixel's reflection model (its BRDF define + 1, 0: none). Float targets need
 * EXT_color_buffer_float, and without it deferred shading is not used (`forwardBecause`).
 */
export function gBufferTarget(buffers: SceneBuffers): TargetDescription {
  return {
    colors: ['rgba8', 'rgba16f', ...(buffers.velocity ? (['rg16f'] as const) : []), 'rgba16f', 'rgba32f'],
    depth: 'depth24-stencil8',
    filter: 'nearest',
  };
}

/** The G-buffer's attachment (fragment output location) of the emission: after the velocity, if any. */
export function gBufferEmissionLocation(buffers: SceneBuffers): number {
  return buffers.velocity ? 3 : 2;
}

/**
 * What deferred shading does not do, where the lit pass stays forward: lighting per vertex (Gouraud),
 * the cars' reflections and toon shading (both per item, in the forward shader), the baked radiosity (a
 * vertex colour), the split screens (two models or two shadow techniques side by side), the shadow
 * volumes (their stencil count is the G-buffer's stencil) and the 1-bit shadow map (a receiver flag per
 * item). Null: deferred shading applies.
 */
export function forwardBecause(
  settings: Settings,
  split: boolean,
  volumes: boolean,
  gl: WebGL2RenderingContext,
): string | null {
  const targets = gBufferTarget(sceneBuffers(settings)).colors?.length ?? 0;
  if (!gl.getExtension('EXT_color_buffer_float')) return 'no EXT_color_buffer_float: no float G-buffer';
  if (gl.getParameter(gl.MAX_DRAW_BUFFERS) < targets)
    return `the G-buffer needs ${targets} draw buffers, this GPU has ${gl.getParameter(gl.MAX_DRAW_BUFFERS)}`;
  if (settings.shading === 'gouraud') return 'shading=gouraud lights per vertex';
  if (settings.reflections !== 'off') return 'the reflections are per item';
  if (settings.toon) return 'toon shading quantises per item';
  if (settings.radiosity) return 'the radiosity bake is a vertex colour';
  if (split) return 'a split screen';
  if (volumes) return "the shadow volumes count in the scene's stencil";
  if (settings.shadowPacking === '1bit') return 'the 1-bit shadow map has a receiver flag per item';
  return null;
}

/** The G-buffer's textures on the light program's units: those of the surface maps it never samples. */
const units = {
  albedo: litTextureUnits.albedo,
  normal: litTextureUnits.normal,
  emission: litTextureUnits.emissive,
  position: litTextureUnits.environment,
} as const;

/**
 * Chapter 10's deferred shading (`deferred`): the opaque scene drawn once into the G-buffer, then every
 * light in full-screen passes that read it, glass forward over the result. The lit pass does the drawing
 * (it holds the frame's lights, the materials' programs and the motion history); this chunk holds the
 * G-buffer and the light pass, so forward frames never download it. The lights are one full-screen pass
 * reading the tiles' light lists (render/lighting/light-tiles.ts), not light volumes: the lit pass bins
 * the lamps per 16×16 tile already, and a lamp's sphere or a headlight's cone drawn as a volume would
 * read the G-buffer again for every light that covers a pixel, where the tile list reads it once. The
 * stencil keeps each pixel's reflection model, and the light pass is drawn once per model in the frame,
 * where the stencil holds it, so a material keeps the BRDF the forward pass gives it.
 * It declares and draws nothing itself: the lit pass creates its target through `declare`.
 */
export class DeferredPass implements Pass<null> {
  readonly name = 'deferred';
  setup(): null {
    return null;
  }

  execute(): void {}

  /** `forwardBecause` of this frame (the lit pass imports no value of this chunk). */
  forwardBecause(settings: Settings, split: boolean, volumes: boolean, gl: WebGL2RenderingContext) {
    return forwardBecause(settings, split, volumes, gl);
  }

  /** `gBufferEmissionLocation`, for the lit pass's GBUFFER define. */
  emissionLocation(buffers: SceneBuffers): number {
    return gBufferEmissionLocation(buffers);
  }

  /** `stencilOf`, for the lit pass's G-buffer draws. */
  stencilOf(brdf: number): number {
    return stencilOf(brdf);
  }

  /** The G-buffer, created (and cleared: nothing drawn, no normal, no velocity) by the lit pass that fills it. */
  declare(b: PassBuilder, buffers: SceneBuffers): TargetRef {
    return b.create('gbuffer', gBufferTarget(buffers), {
      color: [0, 0, 0, 0],
      colors: [
        [0, 0, 0, 0],
        [0, 0, 0, 0],
        ...(buffers.velocity ? [[unwrittenVelocity, 0, 0, 0]] : []),
        [0, 0, 0, 0],
        [0, 0, 0, 0],
      ],
      depth: 1,
      stencil: 0,
    });
  }

  /** The light pass's fragment shader (the shadow receivers are appended by the lit pass). */
  get fragment(): string {
    return deferredLightShader;
  }

  readonly vertex = FullScreenTriangle.vertexShader;

  /**
   * After the G-buffer is drawn: its depth and stencil (and the velocity) copied into the scene, which
   * is left bound, drawing into its radiance and the normal and ambient buffers the steps after read.
   */
  copyIntoScene(frame: Frame, gbuffer: TargetRef, scene: TargetRef, buffers: SceneBuffers): void {
    const gl = frame.context.gl;
    const { state } = frame.context;
    const from = gbuffer.target.framebuffer().framebuffer;
    const to = scene.target.framebuffer().framebuffer;
    const { width, height } = scene.target;
    const colours = scene.target.description.colors?.length ?? 1;
    if (buffers.velocity) {
      // The velocity as the G-buffer pass wrote it (scene.color2, rg16f both).
      state.bindFramebuffer(from);
      gl.readBuffer(gl.COLOR_ATTACHMENT2);
      state.bindFramebuffer(to);
      gl.drawBuffers(Array.from({ length: colours }, (_, i) => (i === 2 ? gl.COLOR_ATTACHMENT2 : gl.NONE)));
      state.blitBuffers(from, to, width, height, gl.COLOR_BUFFER_BIT);
      state.bindFramebuffer(from);
      gl.readBuffer(gl.COLOR_ATTACHMENT0);
    }
    state.blitBuffers(from, to, width, height, gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    scene.target.bind();
    // The light pass writes no velocity (its value is copied): that attachment is left out.
    gl.drawBuffers(
      Array.from({ length: colours }, (_, i) =>
        buffers.velocity && i === 2 ? gl.NONE : gl.COLOR_ATTACHMENT0 + i,
      ),
    );
  }

  /** The G-buffer on a light program's units. */
  bindGBuffer(frame: Frame, program: Program, gbuffer: TargetRef, buffers: SceneBuffers): void {
    const target = gbuffer.target;
    // The surface maps' sampler (mipmaps, anisotropy) may still be on their units: the G-buffer's
    // textures have one level and would read as black through it.
    for (const unit of Object.values(units)) frame.context.state.bindSampler(unit, null);
    target.colors[0].bind(units.albedo);
    target.colors[1].bind(units.normal);
    target.colors[gBufferEmissionLocation(buffers)].bind(units.emission);
    target.colors[gBufferEmissionLocation(buffers) + 1].bind(units.position);
    program.setInt('uGAlbedo', units.albedo);
    program.setInt('uGNormal', units.normal);
    program.setInt('uGEmission', units.emission);
    program.setInt('uGPosition', units.position);
  }

  /** One reflection model's light pass: where the stencil holds it, nothing tested or written but colour. */
  drawLights(frame: Frame, brdf: number): void {
    frame.context.state.applyPipeline({
      depthTest: false,
      depthWrite: false,
      cullFace: 'none',
      blend: null,
      stencil: { mode: 'equal', ref: stencilOf(brdf) },
    });
    frame.fullScreen.draw();
  }

  /** The scene's stencil back to 0 once it is lit (the passes after expect no marks in it), every
   * colour attachment drawn into again (the glass after writes them all). */
  finish(frame: Frame, scene: TargetRef): void {
    const gl = frame.context.gl;
    frame.context.state.prepareClear();
    gl.clearStencil(0);
    gl.clear(gl.STENCIL_BUFFER_BIT);
    const colours = scene.target.description.colors?.length ?? 1;
    gl.drawBuffers(Array.from({ length: colours }, (_, i) => gl.COLOR_ATTACHMENT0 + i));
  }
}

/** The stencil value that marks a reflection model's pixels in the G-buffer (0: nothing drawn). */
export function stencilOf(brdf: number): number {
  return brdf + 1;
}
