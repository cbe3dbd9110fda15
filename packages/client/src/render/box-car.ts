import { aabb, type CarModel, carMaterials, carParts, mergeAabbs, transformMesh } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';

/**
 * The car of chapter 4's clients as a `CarModel`: a chassis box with a cabin and four cylinders
 * (`@nvmc/scene`'s `carParts`). What the race shows when no model loads (and what unit tests draw
 * without a file).
 */
export function boxCarModel(): CarModel {
  const parts = carParts();
  const materials = carMaterials();
  const wheelAt = (hub: readonly number[]) =>
    transformMesh(parts.wheel, mat4.fromTranslation(mat4.create(), [hub[0], hub[1], hub[2]]));
  return {
    source: 'the box car (chapter 4)',
    body: [{ key: 'box.body', mesh: parts.body, material: materials.body }],
    wheels: parts.wheelOffsets.map((hub, i) => ({
      name: `wheel.${i}`,
      hub,
      steers: i < 2,
      sharesPiecesWith: 0,
      pieces: [{ key: 'box.wheel', mesh: parts.wheel, material: materials.wheel }],
    })),
    box: mergeAabbs([
      aabb(parts.body.positions),
      ...parts.wheelOffsets.map((hub) => aabb(wheelAt(hub).positions)),
    ]),
    scale: 1,
  };
}
