import type { GLContext } from '../../gl/context';
import { UniformBuffer } from '../../gl/uniform-buffer';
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
const spots = 12 * maxSpotLights + 16 * maxProjectedSpots;
export const lightsLayout = {
  spotPosition: 0,
  spotAxis: 4 * maxSpotLights,
  spotColor: 8 * maxSpotLights,
  spotProjector: 12 * maxSpotLights,
  directionalDirection: spots,
  directionalIrradiance: spots + 8,
  ambient: spots + 16,
  directionalCount: spots + 19,
  ambientGround: spots + 20,
  pointCount: spots + 23,
  up: spots + 24,
  spotCount: spots + 27,
} as const;

/** Floats of the block (whole vec4s). */
export const lightsFloats = spots + 28;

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
  // The offsets of lightsLayout, written out (the layout object itself is for the tests).
  const s = lights.spots;
  const n = 4 * maxSpotLights;
  floats.set(s.position.subarray(0, n), 0);
  floats.set(s.axis.subarray(0, n), n);
  floats.set(s.color.subarray(0, n), 2 * n);
  if (projectors) floats.set(projectors.subarray(0, 16 * maxProjectedSpots), 3 * n);
  else floats.fill(0, 3 * n, spots);
  floats.fill(0, spots, spots + 16);
  lights.directional.forEach((light, i) => {
    if (i >= 2) return;
    floats.set(light.direction, spots + 4 * i);
    floats.set(light.irradiance, spots + 8 + 4 * i);
  });
  floats.set(lights.ambient, spots + 16);
  ints[spots + 19] = Math.min(2, lights.directional.length);
  floats.set(lights.ambientGround, spots + 20);
  ints[spots + 23] = lights.pointCount;
  floats.set(lights.up, spots + 24);
  ints[spots + 27] = s.count;
}

/**
 * The lights' uniform buffer: one block, rewritten by each view that draws (the camera's, the mirror's,
 * a cube face's) before its draws: one upload a view.
 */
export class LightsBlock {
  private readonly buffer: UniformBuffer;

  constructor(context: GLContext) {
    this.buffer = new UniformBuffer(context, lightsFloats);
  }

  /** The view's lights into the buffer (and its binding point bound to it: another buffer may have been
   * bound to the point since). */
  write(lights: FrameLights, projectors: Float32Array | null): void {
    packLights(this.buffer.floats, this.buffer.ints, lights, projectors);
    this.buffer.uploadAt(lightsBlockBinding);
  }
}
