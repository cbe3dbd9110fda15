/**
 * The race's trees in groups for on-the-fly impostors (book chapter 9, on-the-fly billboarding): the
 * ground cut into square cells, the trees of a cell one group, and a group far from the eye drawn as
 * one picture of all its trees (render/passes/tree-group-pass.ts) instead of its trees.
 */

/** The cells' side and how far a group's cell centre is from the eye for the group to be a picture (m). */
export const treeGroups = { cell: 60, pictureFrom: 160 } as const;

/** The group of a tree at (x, z): its cell's id. */
export function treeGroupOf(x: number, z: number): string {
  return `${Math.floor(x / treeGroups.cell)},${Math.floor(z / treeGroups.cell)}`;
}

/** The centre of a group's cell on the ground. */
export function treeGroupCentre(id: string): [number, number, number] {
  const [i, k] = id.split(',').map(Number);
  return [(i + 0.5) * treeGroups.cell, 0, (k + 0.5) * treeGroups.cell];
}

/** True when the group of a tree at (x, z) is a picture, seen from `eye`. */
export function isFarTreeGroup(x: number, z: number, eye: ArrayLike<number>): boolean {
  const [cx, , cz] = treeGroupCentre(treeGroupOf(x, z));
  return Math.hypot(cx - eye[0], cz - eye[2]) > treeGroups.pictureFrom;
}
