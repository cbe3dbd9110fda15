import type { Race } from '@nvmc/core';
import { type Mesh, raceMeshes } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { GLContext } from '../gl/context';
import { meshBox } from './car-hierarchy';
import type { DrawItem } from './frame';
import { uploadMesh } from './gpu-mesh';

type Rgb = readonly [number, number, number];

/** Flat colours of the top view for what the race's surface materials don't colour. */
export const palette = {
  buildings: [0.78, 0.7, 0.58],
  tunnels: [0.52, 0.48, 0.44],
  treeTrunk: [0.4, 0.26, 0.14],
  treeCrown: [0.12, 0.38, 0.16],
  lampPole: [0.55, 0.56, 0.6],
  lampHead: [0.95, 0.88, 0.45],
  carBody: [0.95, 0.75, 0.1],
  rivalCarBody: [0.25, 0.45, 0.85],
  carWheel: [0.1, 0.1, 0.1],
} as const satisfies Record<string, Rgb>;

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

/** The race's static scenery (from `@nvmc/scene`) uploaded as draw items with the top view's flat colours. */
export function raceDrawItems(context: GLContext, race: Race): DrawItem[] {
  const meshes = raceMeshes(race);
  const item = (name: string, mesh: Mesh, color: Rgb, instances: Float32Array[] = [identity]): DrawItem => ({
    // The ground's two big triangles would only draw one diagonal across the whole race.
    mesh: uploadMesh(context, name, mesh, name !== 'ground'),
    instances,
    color,
    edgeColor: edgeShade(color),
    localBounds: mesh.positions.length > 0 ? meshBox(mesh) : [0, 0, 0, 0, 0, 0],
    depthBias: name === 'ground' ? 4 : 1,
    group: name.startsWith('tree.') || name.startsWith('lamp.') ? 'treesAndLamps' : 'scenery',
  });
  const items = [
    item('ground', meshes.ground, race.materials[race.groundSurface].color),
    item('track', meshes.track, race.materials[race.track.surface].color, [
      mat4.fromTranslation(mat4.create(), [0, roadLift, 0]) as Float32Array,
    ]),
    item('curbs', meshes.curbs, race.materials.curb.color),
    item('buildings', meshes.buildings, palette.buildings),
    item('tunnels', meshes.tunnels, palette.tunnels),
    item('tree.trunk', meshes.tree.trunk, palette.treeTrunk, splitInstances(meshes.tree.instances)),
    item('tree.crown', meshes.tree.crown, palette.treeCrown, splitInstances(meshes.tree.instances)),
    item('lamp.pole', meshes.lamp.pole, palette.lampPole, splitInstances(meshes.lamp.instances)),
    item('lamp.head', meshes.lamp.head, palette.lampHead, splitInstances(meshes.lamp.instances)),
  ];
  // An empty mesh (a race with no tunnels) has nothing to draw.
  return items.filter((i) => i.mesh.triangleIndexCount > 0 && i.instances.length > 0);
}
