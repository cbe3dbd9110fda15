import type { GLContext, Restorable } from '../../gl/context';
import { type FrameLights, maxSpotLights } from './frame-lights';

/**
 * The spotlights that project the headlights' pattern (7.7.5): the player's car's and the next car's
 * (listed first); the others keep their smooth fall-off.
 */
export const maxProjectedSpots = 4;

/**
 * The lights of the view being drawn, as the lit shaders read them (book chapter 6: every light in view
 * space; `uniform Lights { … }` in lighting.glsl): the sun and the moon, the hemisphere light, the
 * spotlights and their projectors, and the point lights' count (the lights themselves are a texture).
 * The book sets them as uniforms of each program; WebGL2's uniform block holds them once for every
 * program, so a view writes them with one upload however many program variants it draws with.
 *
 * Float offsets at std140's rules: arrays of vec3 and vec4 take 4 floats an element, a mat4 16, and a
 * scalar after a vec3 shares its vec4 (the order lighting.glsl declares).
 */
export const lightsLayout = {
  spotPosition: 0,
  spotAxis: 4 * maxSpotLights,
  spotColor: 8 * maxSpotLights,
  spotProjector: 12 * maxSpotLights,
  directionalDirection: 12 * maxSpotLights + 16 * maxProjectedSpots,
  directionalIrradiance: 12 * maxSpotLights + 16 * maxProjectedSpots + 8,
  ambient: 12 * maxSpotLights + 16 * maxProjectedSpots + 16,
  directionalCount: 12 * maxSpotLights + 16 * maxProjectedSpots + 19,
  ambientGround: 12 * maxSpotLights + 16 * maxProjectedSpots + 20,
  pointCount: 12 * maxSpotLights + 16 * maxProjectedSpots + 23,
  up: 12 * maxSpotLights + 16 * maxProjectedSpots + 24,
  spotCount: 12 * maxSpotLights + 16 * maxProjectedSpots + 27,
} as const;

/** Floats of the block (whole vec4s). */
export const lightsFloats = lightsLayout.spotCount + 1;

export const lightsBlockName = 'Lights';
/** The binding point of the lights' buffer (the material block's is 1). */
export const lightsBlockBinding = 2;

/**
 * Packs a view's lights at their offsets: `floats` and `ints` view the same bytes (the counts are ints).
 * `projectors`: each projected spot's view-projection (16 floats each), or null when none project.
 */
export function packLights(
  floats: Float32Array,
  ints: Int32Array,
  lights: FrameLights,
  projectors: Float32Array | null,
): void {
  const l = lightsLayout;
  const spots = lights.spots;
  floats.set(spots.position.subarray(0, 4 * maxSpotLights), l.spotPosition);
  floats.set(spots.axis.subarray(0, 4 * maxSpotLights), l.spotAxis);
  floats.set(spots.color.subarray(0, 4 * maxSpotLights), l.spotColor);
  if (projectors) floats.set(projectors.subarray(0, 16 * maxProjectedSpots), l.spotProjector);
  else floats.fill(0, l.spotProjector, l.spotProjector + 16 * maxProjectedSpots);
  floats.fill(0, l.directionalDirection, l.ambient);
  lights.directional.forEach((light, i) => {
    if (i >= 2) return;
    floats.set(light.direction, l.directionalDirection + 4 * i);
    floats.set(light.irradiance, l.directionalIrradiance + 4 * i);
  });
  floats.set(lights.ambient, l.ambient);
  ints[l.directionalCount] = Math.min(2, lights.directional.length);
  floats.set(lights.ambientGround, l.ambientGround);
  ints[l.pointCount] = lights.pointCount;
  floats.set(lights.up, l.up);
  ints[l.spotCount] = spots.count;
}

/**
 * The lights' uniform buffer: one block, rewritten by each view that draws (the camera's, the mirror's,
 * a cube face's) before its draws, uploaded only when it differs from what the buffer holds.
 */
export class LightsBlock implements Restorable {
  private readonly context: GLContext;
  private readonly bytes = new ArrayBuffer(lightsFloats * 4);
  private readonly floats = new Float32Array(this.bytes);
  private readonly ints = new Int32Array(this.bytes);
  /** The buffer's contents (compared before an upload), and the next view's. */
  private readonly held = new Int32Array(lightsFloats);
  private handle!: WebGLBuffer;

  constructor(context: GLContext) {
    this.context = context;
    this.restore();
    context.track(this);
  }

  restore(): void {
    const gl = this.context.gl;
    this.handle = gl.createBuffer();
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.handle);
    gl.bufferData(gl.UNIFORM_BUFFER, this.floats, gl.DYNAMIC_DRAW);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, lightsBlockBinding, this.handle);
    this.held.set(this.ints);
  }

  /** The view's lights into the buffer (and its binding point bound to it). */
  write(lights: FrameLights, projectors: Float32Array | null): void {
    packLights(this.floats, this.ints, lights, projectors);
    const gl = this.context.gl;
    // Bound again each time: another buffer may have been bound to the point since.
    gl.bindBufferBase(gl.UNIFORM_BUFFER, lightsBlockBinding, this.handle);
    // Compared bit for bit (as ints: the counts are ints, and -0 and 0 differ to the GPU too).
    let same = true;
    for (let i = 0; i < lightsFloats; i++)
      if (this.held[i] !== this.ints[i]) {
        same = false;
        break;
      }
    if (same) return;
    this.held.set(this.ints);
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, this.floats);
  }

  dispose(): void {
    this.context.gl.deleteBuffer(this.handle);
    this.context.untrack(this);
  }
}
