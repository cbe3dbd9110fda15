import type { Building, Race } from '@nvmc/core';
import type { Mesh } from '../mesh';
import { emptyMesh, mergeMeshes } from '../mesh';
import { MeshBuilder } from '../mesh-builder';
import { computeNormals } from '../normals';
import type { Point2 } from '../polygon/ear-clipping';
import { doubleSignedArea, triangulatePolygon } from '../polygon/ear-clipping';
import { computeTangents } from '../tangents';
import { cross, horizontalDirection, scale } from '../vector';

const up = [0, 1, 0] as const;
const down = [0, -1, 0] as const;

/**
 * One building as a closed solid: a vertical wall on each edge of the footprint rising to the
 * heights given at its two corners, a roof over the footprint's triangulation (ear clipping, so
 * concave footprints work; the roof is not planar where the corner heights differ), and a floor
 * under it, so the mesh is watertight (the ray tracer can treat it as a solid). Walls have their
 * own vertices, so their edges stay sharp; wall uvs are metres along the perimeter (u) and up (v),
 * roof and floor uvs are x and z in metres.
 */
export function buildingMesh(building: Building, name = 'building'): Mesh {
  const corners = building.outline;
  const n = corners.length;
  if (n < 3) throw new Error(`scene: ${name}: a footprint needs at least 3 corners, got ${n}`);
  corners.forEach((c, i) => {
    if (!(c.h > 0)) throw new Error(`scene: ${name}: outline[${i}].h must be > 0, got ${c.h}`);
  });
  // The ground seen from above, x to the right and −z up, so counter-clockwise means what it looks like.
  const plan: Point2[] = corners.map((c) => [c.x, -c.z]);
  const counterClockwise = doubleSignedArea(plan) > 0;
  const builder = new MeshBuilder({ uvs: true });
  addWalls(builder, building, counterClockwise, (along, up) => [along, up]);

  const triangles = triangulatePolygon(plan);
  const roofBase = builder.vertexCount;
  for (const c of corners) builder.vertex([c.x, c.y + c.h, c.z], [c.x, c.z]);
  const floorBase = builder.vertexCount;
  for (const c of corners) builder.vertex([c.x, c.y, c.z], [c.x, c.z]);
  builder.orientedTriangles(
    triangles.map((i) => roofBase + i),
    up,
  );
  builder.orientedTriangles(
    triangles.map((i) => floorBase + i),
    down,
  );
  return computeTangents(computeNormals(builder.build(name)));
}

/**
 * Each wall of the footprint as a quad of its own four vertices, facing out; `uvOf` maps metres along the
 * perimeter (from corner 0) and metres up to the wall's texture coordinates.
 */
export function addWalls(
  builder: MeshBuilder,
  building: Building,
  counterClockwise: boolean,
  uvOf: (along: number, up: number) => [number, number],
): void {
  const corners = building.outline;
  const n = corners.length;
  let perimeter = 0;
  for (let i = 0; i < n; i++) {
    const a = corners[i];
    const b = corners[(i + 1) % n];
    const along = horizontalDirection([a.x, a.y, a.z], [b.x, b.y, b.z], [1, 0, 0]);
    // Outward is to the right of the edge for a counter-clockwise footprint (seen from above).
    const outward = scale(cross(along, up), counterClockwise ? 1 : -1);
    const edgeLength = Math.hypot(b.x - a.x, b.z - a.z);
    const a0 = builder.vertex([a.x, a.y, a.z], uvOf(perimeter, 0));
    const b0 = builder.vertex([b.x, b.y, b.z], uvOf(perimeter + edgeLength, 0));
    const b1 = builder.vertex([b.x, b.y + b.h, b.z], uvOf(perimeter + edgeLength, b.h));
    const a1 = builder.vertex([a.x, a.y + a.h, a.z], uvOf(perimeter, a.h));
    builder.orientedQuad(a0, b0, b1, a1, outward);
    perimeter += edgeLength;
  }
}

/** Every building of the race in one mesh (each a closed solid of its own). */
export function buildingsMesh(race: Race): Mesh {
  const meshes = race.buildings.map((b, i) => buildingMesh(b, `buildings[${i}]`));
  if (meshes.length === 0) return emptyMesh('buildings');
  return mergeMeshes(meshes, 'buildings');
}
