import type { Vec3 } from '@nvmc/core';
import { mat4, vec3 } from 'gl-matrix';
import { type Aabb, aabb, mergeAabbs } from '../bounds';
import type { Material } from '../materials';
import { type Mesh, mergeMeshes, transformMesh } from '../mesh';
import { computeNormals } from '../normals';
import { type Model, worldMatrices } from './model';

/** One mesh of a car with its material: a draw item to the renderer. */
export interface CarPiece {
  /** Unique within its car (`paint`, `wheel.0.tyre`…), to name what is uploaded. */
  key: string;
  mesh: Mesh;
  material: Material;
}

/** A wheel: its pieces centred on the hub (car-frame axes, the axle along x), spun about x there. */
export interface CarWheel {
  name: string;
  hub: Vec3;
  /** Turns with the steering (a front wheel: its node's name says `front`). */
  steers: boolean;
  /** Which wheels share these pieces: the index of the first wheel with the same meshes. */
  sharesPiecesWith: number;
  pieces: CarPiece[];
}

/**
 * A model made into a car of the race, in the car frame of `@nvmc/scene` (forward +z, left +x, up +y,
 * the ground at y = 0): the body as one piece per material, the wheels apart so they spin and steer.
 */
export interface CarModel {
  source: string;
  body: CarPiece[];
  wheels: CarWheel[];
  /** The fitted model's box, wheels included. */
  box: Aabb;
  /** The factor the model was scaled by to fit. */
  scale: number;
}

/** The box a car model is fitted into: the physics car's length and width (`CarSpec`). */
export interface CarBox {
  length: number;
  width: number;
}

/** A node is a wheel (with everything under it) when its name says wheel, tyre or tire. */
const wheelName = /wheel|tyre|tire/i;
const frontName = /front/i;

interface Placed {
  node: number;
  mesh: Mesh;
  material: number;
  meshIndex: number;
  primitive: number;
}

/**
 * Fits a model into the car's box: its long side along z (a model longer in x than in z is turned a
 * quarter turn), scaled uniformly until it is as long as the box or as wide, whichever comes first
 * (the physics car stays the same size, its body stays in proportion), centred on x and z and
 * standing on y = 0. glTF's convention, front towards +z, is the car's forward. Nodes named wheel,
 * tyre or tire become the wheels, their hub the centre of their box; the rest is the body, merged per
 * material. Throws, naming the source, on a model with no triangles.
 */
export function carModelFromModel(model: Model, box: CarBox): CarModel {
  const world = worldMatrices(model);
  const body: Placed[] = [];
  const wheels: { node: number; placed: Placed[] }[] = [];
  const visit = (index: number, wheel: { node: number; placed: Placed[] } | null) => {
    const node = model.nodes[index];
    let inWheel = wheel;
    if (!inWheel && wheelName.test(node.name)) {
      inWheel = { node: index, placed: [] };
      wheels.push(inWheel);
    }
    if (node.mesh !== null)
      model.meshes[node.mesh].primitives.forEach((primitive, p) => {
        if (primitive.mesh.indices.length === 0) return;
        const placed: Placed = {
          node: index,
          mesh: transformMesh(primitive.mesh, world[index]),
          material: primitive.material,
          meshIndex: node.mesh!,
          primitive: p,
        };
        (inWheel ? inWheel.placed : body).push(placed);
      });
    for (const child of node.children) visit(child, inWheel);
  };
  for (const root of model.roots) visit(root, null);
  const all = [...body, ...wheels.flatMap((w) => w.placed)];
  if (all.length === 0) throw new Error(`model: ${model.source}: has no triangles to draw`);

  // The fit: a quarter turn if need be, the scale, then the move onto the ground and the centre.
  const raw = mergeAabbs(all.map((p) => aabb(p.mesh.positions)));
  const turn = raw.max[0] - raw.min[0] > raw.max[2] - raw.min[2];
  const fit = mat4.create();
  if (turn) mat4.fromYRotation(fit, Math.PI / 2);
  const turned = turn ? mergeAabbs(all.map((p) => aabb(transformMesh(p.mesh, fit).positions))) : raw;
  const length = turned.max[2] - turned.min[2];
  const width = turned.max[0] - turned.min[0];
  if (!(length > 0 && width > 0))
    throw new Error(`model: ${model.source}: is flat (its box has no length or width)`);
  const scale = Math.min(box.length / length, box.width / width);
  const centre = [(turned.min[0] + turned.max[0]) / 2, turned.min[1], (turned.min[2] + turned.max[2]) / 2];
  const move = mat4.fromScaling(mat4.create(), [scale, scale, scale]);
  mat4.translate(move, move, [-centre[0], -centre[1], -centre[2]]);
  mat4.multiply(fit, move, fit);
  const fitted = (p: Placed) => transformMesh(p.mesh, fit);

  const materialOf = (index: number) => model.materials[index];
  const bodyPieces = piecesByMaterial(
    body.map((p) => ({ mesh: fitted(p), material: p.material })),
    materialOf,
    'body',
  );
  const firstWithMeshes = new Map<string, number>();
  const carWheels: CarWheel[] = wheels
    .filter((w) => w.placed.length > 0)
    .map((w, i) => {
      const meshes = w.placed.map(fitted);
      const wheelBox = mergeAabbs(meshes.map((m) => aabb(m.positions)));
      const hub: Vec3 = [
        (wheelBox.min[0] + wheelBox.max[0]) / 2,
        (wheelBox.min[1] + wheelBox.max[1]) / 2,
        (wheelBox.min[2] + wheelBox.max[2]) / 2,
      ];
      const toHub = mat4.fromTranslation(mat4.create(), vec3.negate(vec3.create(), hub as vec3));
      // Wheels share pieces when they have the same meshes turned the same way (a mirrored right
      // wheel does not share the left one's).
      const signature = w.placed
        .map((p) => `${p.meshIndex}.${p.primitive}:${linearPart(world[p.node])}`)
        .join(',');
      const first = firstWithMeshes.get(signature) ?? i;
      firstWithMeshes.set(signature, first);
      const name = model.nodes[w.node].name;
      return {
        name,
        hub,
        steers: frontName.test(name),
        sharesPiecesWith: first,
        pieces: piecesByMaterial(
          meshes.map((mesh, k) => ({ mesh: transformMesh(mesh, toHub), material: w.placed[k].material })),
          materialOf,
          `wheel.${first}`,
        ),
      };
    });
  return {
    source: model.source,
    body: bodyPieces,
    wheels: carWheels,
    box: mergeAabbs(all.map((p) => aabb(fitted(p).positions))),
    scale,
  };
}

/** The rotation and scale of a matrix, rounded, as text. */
function linearPart(m: Float32Array): string {
  return [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => m[i].toFixed(4)).join(' ');
}

/**
 * Meshes merged per material, in the order the materials first appear: every mesh gets normals (from
 * its faces when it has none), and UVs and tangents are kept only when all meshes of a material have
 * them (they merge only alike).
 */
function piecesByMaterial(
  meshes: { mesh: Mesh; material: number }[],
  materialOf: (index: number) => Material,
  prefix: string,
): CarPiece[] {
  const groups = new Map<number, Mesh[]>();
  for (const { mesh, material } of meshes) {
    const list = groups.get(material) ?? [];
    list.push(mesh.normals ? mesh : computeNormals(mesh));
    groups.set(material, list);
  }
  return [...groups].map(([index, list]) => {
    const material = materialOf(index);
    const alike = list.map((m) => {
      const out: Mesh = { positions: m.positions, normals: m.normals, indices: m.indices };
      if (list.every((n) => n.uvs)) out.uvs = m.uvs;
      if (list.every((n) => n.tangents)) out.tangents = m.tangents;
      return out;
    });
    const key = `${prefix}.${material.name}`;
    return { key, mesh: mergeMeshes(alike, key), material };
  });
}
