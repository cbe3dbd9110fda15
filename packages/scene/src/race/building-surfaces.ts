import type { Race } from '@nvmc/core';
import type { Mesh } from '../mesh';
import { emptyMesh, mergeMeshes } from '../mesh';
import { MeshBuilder } from '../mesh-builder';
import { computeNormals } from '../normals';
import type { Point2 } from '../polygon/ear-clipping';
import { doubleSignedArea, triangulatePolygon } from '../polygon/ear-clipping';
import { computeTangents } from '../tangents';
import { addWalls } from './buildings';

/**
 * One tile of a façade texture (book 7.5, client 7.0: textures on buildings): one storey high and four
 * 4 m window bays wide, so every storey of every wall shows whole windows at the same height.
 */
export const facadeTile = { width: 16, storeyHeight: 3 } as const;

/** How many façades the buildings share: building i takes façade i mod 3, as the book's client 7.0 does. */
export const facadeCount = 3;

const up = [0, 1, 0] as const;

/** The buildings as the textured client draws them: the walls by façade, the roofs apart. */
export interface BuildingSurfaces {
  /** `facades[k]`: the walls of every building i with i mod 3 = k, uvs in façade tiles (u along, v storeys). */
  facades: Mesh[];
  /** Every roof, uvs x and z in metres (the floors, which nobody sees, are left out). */
  roofs: Mesh;
}

/**
 * The race's buildings split by surface for texturing: `buildingsMesh`'s walls with texture coordinates
 * in façade tiles (u = metres along the perimeter / 16, v = metres up / 3), grouped by façade, and the
 * roofs. Same geometry as `buildingsMesh` less the floors.
 */
export function buildingSurfaces(race: Race): BuildingSurfaces {
  const walls: Mesh[][] = Array.from({ length: facadeCount }, () => []);
  const roofs: Mesh[] = [];
  race.buildings.forEach((building, i) => {
    const name = `buildings[${i}]`;
    const corners = building.outline;
    if (corners.length < 3)
      throw new Error(`scene: ${name}: a footprint needs at least 3 corners, got ${corners.length}`);
    const plan: Point2[] = corners.map((c) => [c.x, -c.z]);
    const counterClockwise = doubleSignedArea(plan) > 0;
    const wallBuilder = new MeshBuilder({ uvs: true });
    addWalls(wallBuilder, building, counterClockwise, (along, height) => [
      along / facadeTile.width,
      height / facadeTile.storeyHeight,
    ]);
    walls[i % facadeCount].push(computeTangents(computeNormals(wallBuilder.build(`${name}.walls`))));
    const roofBuilder = new MeshBuilder({ uvs: true });
    for (const c of corners) roofBuilder.vertex([c.x, c.y + c.h, c.z], [c.x, c.z]);
    roofBuilder.orientedTriangles(triangulatePolygon(plan), up);
    roofs.push(computeTangents(computeNormals(roofBuilder.build(`${name}.roof`))));
  });
  const merged = (meshes: Mesh[], name: string) =>
    meshes.length ? mergeMeshes(meshes, name) : emptyMesh(name);
  return {
    facades: walls.map((meshes, k) => merged(meshes, `buildings.facade${k}`)),
    roofs: merged(roofs, 'buildings.roofs'),
  };
}
