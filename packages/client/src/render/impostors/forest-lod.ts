/**
 * Level of detail for the forest (chapter 9, image-based impostors; issue 15, item 7): each tree drawn
 * as its mesh near the eye, as its billboard cloud (client 9.3) in the middle distance and as one
 * billboard (client 9.2) far away, where a picture's lost depth no longer shows. A billboard turned
 * about the vertical is seen edge-on from above (one of the factors that betray a billboard, 9.4.1
 * exercise 2), so a far tree seen steeply from above is a cloud too: the cloud has a plane across the
 * crown. `treeImpostors` picks one level for every tree (`mesh`, `cloud`, `billboard`) or this rule (`lod`).
 */

export type TreeImpostors = 'mesh' | 'billboard' | 'cloud' | 'lod';
export type TreeLevel = 'mesh' | 'cloud' | 'billboard';

/** Where the levels change: metres from the eye to the tree's foot, and the steepest look at a billboard. */
export const forestLod = { cloudFrom: 35, billboardFrom: 90, billboardSteepestDegrees: 45 } as const;

const steepestSine = Math.sin((forestLod.billboardSteepestDegrees * Math.PI) / 180);

/** What the rule needs of the camera: the eye, and the sine of the angle its view looks down by. */
export interface LodViewer {
  eye: readonly number[];
  lookingDown: number;
}

/** The viewer of a view matrix (column-major; its third row is the camera's back axis). */
export function lodViewer(view: ArrayLike<number>): LodViewer {
  const back = [view[2], view[6], view[10]];
  const t = [view[12], view[13], view[14]];
  // eye = −Rᵀ t, R's rows the camera's right, up and back axes.
  const eye = [0, 1, 2].map((i) => -(view[4 * i] * t[0] + view[4 * i + 1] * t[1] + view[4 * i + 2] * t[2]));
  return { eye, lookingDown: back[1] };
}

/**
 * How the tree whose instance matrix is `model` (column-major, its foot at the translation) is drawn.
 * Steep is the eye's elevation over the tree or the view's own downward look, whichever is steeper (an
 * orthographic top view looks straight down at every tree, wherever its eye is).
 */
export function treeLevel(mode: TreeImpostors, model: ArrayLike<number>, viewer: LodViewer): TreeLevel {
  if (mode !== 'lod') return mode;
  const { eye } = viewer;
  const distance = Math.hypot(model[12] - eye[0], model[13] - eye[1], model[14] - eye[2]);
  if (distance < forestLod.cloudFrom) return 'mesh';
  if (distance < forestLod.billboardFrom) return 'cloud';
  const elevation = (eye[1] - model[13]) / distance;
  return Math.max(elevation, viewer.lookingDown) > steepestSine ? 'cloud' : 'billboard';
}
