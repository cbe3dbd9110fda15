import type { AreaLight, Race } from '@nvmc/core';
import { mat4, vec3 } from 'gl-matrix';
import type { Mesh } from '../mesh';
import { emptyMesh, mergeMeshes } from '../mesh';
import { splitCreases } from '../normals';
import { hexahedron } from '../primitives/cube';

/** Thickness of a light panel, metres: it sits on the light's back, so its face is the light's plane. */
export const tunnelLightThickness = 0.06;

/**
 * The fitting of one of the race's area lights (book chapter 6, area lights: the tunnels' lights of
 * client 6.2): a flat box over the rectangle that gives the light, its underside in the light's plane
 * (the x–z plane of its frame, which shines towards −y), so that the fixture is seen where the light
 * comes from and is not lit by its own light.
 */
export function tunnelLightMesh(light: AreaLight, name = 'tunnel.light'): Mesh {
  const [w, h] = light.size;
  const corners: [number, number, number][] = [];
  const p = vec3.create();
  // A mirroring frame would turn the box inside out: list its corners mirrored back then.
  const flip = mat4.determinant(light.frame as unknown as mat4) < 0 ? -1 : 1;
  for (let k = 0; k < 8; k++) {
    vec3.set(p, k & 1 ? w : -w, k & 2 ? tunnelLightThickness : 0, (k & 4 ? h : -h) * flip);
    vec3.transformMat4(p, p, light.frame as unknown as mat4);
    corners.push([p[0], p[1], p[2]]);
  }
  return { ...splitCreases(hexahedron(corners), 30), name };
}

/** Every area light's fitting, merged into one mesh (empty when the race has none). */
export function tunnelLightsMesh(race: Race): Mesh {
  if (race.areaLights.length === 0) return { ...emptyMesh(), name: 'tunnel.lights' };
  return {
    ...mergeMeshes(race.areaLights.map((l, i) => tunnelLightMesh(l, `tunnel.light.${i}`))),
    name: 'tunnel.lights',
  };
}
