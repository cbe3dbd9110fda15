import type { Race } from '@nvmc/core';
import {
  computeNormals,
  type Material,
  type Mesh,
  type NormalWeighting,
  raceMaterials,
  raceMeshes,
  splitCreases,
} from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { GLContext } from '../gl/context';
import { meshBox } from './car-hierarchy';
import type { DrawItem } from './frame';
import { uploadMesh } from './gpu-mesh';

type Rgb = readonly [number, number, number];

/**
 * Edges in a darker shade of their fill: at the top view's few pixels per metre, black lines on every
 * road triangle would paint the road black.
 */
export function edgeShade([r, g, b]: Rgb): Rgb {
  const k = 0.55;
  return [r * k, g * k, b * k];
}

/**
 * The road shares the ground's plane (y = 0): lifting it a little gives it the depth test against the
 * ground in every view, without the z-fighting two coplanar surfaces get (the curbs stand on their own).
 */
const roadLift = 0.02;

const identity = mat4.create() as Float32Array;

/** Splits back-to-back 16-float matrices into one view per instance. */
function splitInstances(packed: Float32Array): Float32Array[] {
  const out: Float32Array[] = [];
  for (let i = 0; i < packed.length; i += 16) out.push(packed.subarray(i, i + 16));
  return out;
}

/** How the race's vertex normals are made: as `@nvmc/scene` builds each part, or recomputed for all. */
export interface RaceNormals {
  weighting: 'built' | NormalWeighting;
  /** Degrees: faces meeting at more than this keep their own vertices (180: smooth everywhere). */
  creaseAngle: number;
}

/**
 * A mesh's normals recomputed (book chapter 6, computing the surface normal): the vertices the mesh
 * already splits stay split, then every edge sharper than the crease angle is split too, and each
 * vertex's normal is its faces' normals summed with the weighting.
 */
function withNormals(mesh: Mesh, { weighting, creaseAngle }: RaceNormals): Mesh {
  if (weighting === 'built') return mesh;
  const named = { ...mesh, name: mesh.name };
  return creaseAngle >= 180
    ? computeNormals(named, { weighting })
    : { ...splitCreases(named, creaseAngle, { weighting }), name: mesh.name };
}

/** The race's static scenery (from `@nvmc/scene`) uploaded as draw items with the top view's flat colours. */
export function raceDrawItems(
  context: GLContext,
  race: Race,
  normals: RaceNormals = { weighting: 'built', creaseAngle: 180 },
): DrawItem[] {
  const meshes = raceMeshes(race);
  const materials = raceMaterials(race);
  const item = (
    name: string,
    mesh: Mesh,
    material: Material,
    instances: Float32Array[] = [identity],
  ): DrawItem => ({
    // The ground's two big triangles would only draw one diagonal across the whole race.
    mesh: uploadMesh(context, name, withNormals(mesh, normals), name !== 'ground'),
    instances,
    material,
    edgeColor: edgeShade(material.baseColor),
    localBounds: mesh.positions.length > 0 ? meshBox(mesh) : [0, 0, 0, 0, 0, 0],
    depthBias: name === 'ground' ? 4 : 1,
    group: name.startsWith('tree.') || name.startsWith('lamp.') ? 'treesAndLamps' : 'scenery',
  });
  const items = [
    item('ground', meshes.ground, materials.ground),
    item('track', meshes.track, materials.track, [
      mat4.fromTranslation(mat4.create(), [0, roadLift, 0]) as Float32Array,
    ]),
    item('curbs', meshes.curbs, materials.curbs),
    item('buildings', meshes.buildings, materials.buildings),
    item('tunnels', meshes.tunnels, materials.tunnels),
    item('tunnel.lights', meshes.tunnelLights, materials.tunnelLights),
    item('tree.trunk', meshes.tree.trunk, materials.treeTrunk, splitInstances(meshes.tree.instances)),
    item('tree.crown', meshes.tree.crown, materials.treeCrown, splitInstances(meshes.tree.instances)),
    item('lamp.pole', meshes.lamp.pole, materials.lampPole, splitInstances(meshes.lamp.instances)),
    item('lamp.head', meshes.lamp.head, materials.lampHead, splitInstances(meshes.lamp.instances)),
  ];
  // An empty mesh (a race with no tunnels) has nothing to draw.
  return items.filter((i) => i.mesh.triangleIndexCount > 0 && i.instances.length > 0);
}
