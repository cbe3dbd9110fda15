import type { Race } from '@nvmc/core';
import type { Mesh } from '../mesh';
import { buildingsMesh } from './buildings';
import type { CurbOptions } from './curbs';
import { curbsMesh } from './curbs';
import type { GroundOptions } from './ground';
import { groundMesh } from './ground';
import { lampInstances, lampMesh } from './lamps';
import { trackMesh } from './track';
import { treeInstances, treeMesh } from './trees';
import { tunnelLightsMesh } from './tunnel-lights';
import type { TunnelOptions } from './tunnels';
import { tunnelsMesh } from './tunnels';

export interface RaceMeshOptions {
  ground?: GroundOptions;
  curbs?: CurbOptions;
  tunnels?: TunnelOptions;
  /** Vertices round trunks, crowns and poles. */
  resolution?: number;
}

/** Everything static the race shows, as meshes (trees and lamps as unit meshes plus instance matrices). */
export interface RaceMeshes {
  ground: Mesh;
  track: Mesh;
  curbs: Mesh;
  buildings: Mesh;
  tunnels: Mesh;
  /** The fittings of the race's area lights (the tunnels' lights), one merged mesh. */
  tunnelLights: Mesh;
  tree: { trunk: Mesh; crown: Mesh; instances: Float32Array };
  lamp: { pole: Mesh; head: Mesh; instances: Float32Array };
}

/** Builds every mesh of the race's scenery. */
export function raceMeshes(race: Race, options: RaceMeshOptions = {}): RaceMeshes {
  const { resolution = 8 } = options;
  return {
    ground: groundMesh(race, options.ground),
    track: trackMesh(race),
    curbs: curbsMesh(race, options.curbs),
    buildings: buildingsMesh(race),
    tunnels: tunnelsMesh(race, options.tunnels),
    tunnelLights: tunnelLightsMesh(race),
    tree: { ...treeMesh({ resolution }), instances: treeInstances(race) },
    lamp: { ...lampMesh({ resolution }), instances: lampInstances(race) },
  };
}
