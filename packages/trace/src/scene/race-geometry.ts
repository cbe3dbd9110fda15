import type { Race } from '@nvmc/core';
import { type Mesh, type RaceMeshOptions, raceMeshes, transformMesh } from '@nvmc/scene';

/** One part of the race in world space, named as `@nvmc/scene` names it (ground, track, tree.crown…). */
export interface RacePart {
  name: string;
  mesh: Mesh;
}

/** Road lifted above the ground as the client lifts it, so the two never share a plane. */
export const roadLift = 0.02;

/**
 * The race's static scenery from `@nvmc/scene` in world space: the same meshes the game draws, with
 * the instanced trees and lamps expanded (one mesh per instance) and the road lifted by `roadLift`.
 */
export function raceParts(race: Race, options: RaceMeshOptions = {}): RacePart[] {
  const meshes = raceMeshes(race, options);
  const parts: RacePart[] = [
    { name: 'ground', mesh: meshes.ground },
    {
      name: 'track',
      mesh: transformMesh(meshes.track, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, roadLift, 0, 1]),
    },
    { name: 'curbs', mesh: meshes.curbs },
    { name: 'buildings', mesh: meshes.buildings },
    { name: 'tunnels', mesh: meshes.tunnels },
  ];
  const instanced = (name: string, mesh: Mesh, matrices: Float32Array) => {
    for (let i = 0; i < matrices.length; i += 16) {
      parts.push({ name, mesh: transformMesh(mesh, matrices.subarray(i, i + 16)) });
    }
  };
  instanced('tree.trunk', meshes.tree.trunk, meshes.tree.instances);
  instanced('tree.crown', meshes.tree.crown, meshes.tree.instances);
  instanced('lamp.pole', meshes.lamp.pole, meshes.lamp.instances);
  instanced('lamp.head', meshes.lamp.head, meshes.lamp.instances);
  return parts.filter((p) => p.mesh.indices.length > 0);
}
