import type { Settings } from '../../settings/settings';
import type { TargetDescription } from '../frame-resources';

/**
 * The screen-space buffers chapter 10's steps read, written by the lit pass with the colour in one
 * pass through multiple render targets (the book draws the scene once more per buffer: WebGL 1 had no
 * MRT). `scene.color0` is the radiance, `scene.color1` the view-space normal (xyz, w = 1 on a surface,
 * 0 where nothing was drawn), `scene.color2` the velocity (texture units per frame), then the ambient
 * light's share of the radiance (what ambient occlusion darkens: `ambientLocation`). Without any of
 * them the scene keeps its one colour, `scene.color`.
 */
export interface SceneBuffers {
  normals: boolean;
  velocity: boolean;
  /** The hemisphere light's share of the radiance (rgb; a = opacity), for SSAO. */
  ambient?: boolean;
}

/** What the settings' steps need: edges, motion blur, SSAO (the velocity sits at location 2, after the normal). */
export function sceneBuffers(settings: Settings): SceneBuffers {
  // TAA reprojects its history along the velocity too.
  const velocity = settings.motionBlur || settings.antialiasing === 'taa';
  const ambient = settings.ssao;
  return { normals: velocity || ambient || settings.edges !== 'off', velocity, ambient };
}

/** The colour attachment the ambient share is written to: after the normal and the velocity, if any. */
export function ambientLocation(buffers: SceneBuffers): number {
  return buffers.velocity ? 3 : 2;
}

/** The scene's clear values per colour attachment (nothing written: no normal, no velocity, no ambient). */
export function sceneClears(buffers: SceneBuffers): ([number, number, number, number] | undefined)[] {
  if (!buffers.normals) return [];
  const clears: ([number, number, number, number] | undefined)[] = [undefined, [0, 0, 0, 0]];
  if (buffers.velocity) clears.push([unwrittenVelocity, 0, 0, 0]);
  if (buffers.ambient) clears.push([0, 0, 0, 0]);
  return clears;
}

/**
 * A velocity no surface wrote (the clear value: the sky, the billboards): the motion blur step
 * reprojects the pixel's depth with the last frame's camera instead (far beyond any real velocity).
 */
export const unwrittenVelocity = 60000;

/** The scene target with the buffers asked for. */
export function sceneTargetWith(base: TargetDescription, buffers: SceneBuffers): TargetDescription {
  if (!buffers.normals) return base;
  return {
    ...base,
    colors: [
      ...(base.colors ?? []),
      'rgba16f',
      ...(buffers.velocity ? (['rg16f'] as const) : []),
      ...(buffers.ambient ? (['rgba16f'] as const) : []),
    ],
  };
}
