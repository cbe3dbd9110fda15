import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { forestLod, lodViewer, treeLevel } from '../../../src/render/impostors/forest-lod';

const treeAt = (x: number, z: number) => mat4.fromTranslation(mat4.create(), [x, 0, z]);
const viewFrom = (eye: [number, number, number], target: [number, number, number]) =>
  lodViewer(mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]));

describe('the forest level of detail', () => {
  it('finds the eye and the downward look in a view matrix', () => {
    const viewer = viewFrom([3, 10, -4], [3, 0, -4.001]);
    expect(viewer.eye.map((v) => Number(v.toFixed(4)))).toEqual([3, 10, -4]);
    expect(viewer.lookingDown).toBeCloseTo(1, 3);
    expect(viewFrom([0, 2, 0], [0, 2, -10]).lookingDown).toBeCloseTo(0, 6);
  });

  it('draws meshes near, clouds in the middle, billboards far when seen from the side', () => {
    const viewer = viewFrom([0, 2, 0], [0, 2, -10]);
    expect(treeLevel('lod', treeAt(0, -(forestLod.cloudFrom - 1)), viewer)).toBe('mesh');
    expect(treeLevel('lod', treeAt(0, -(forestLod.cloudFrom + 1)), viewer)).toBe('cloud');
    expect(treeLevel('lod', treeAt(0, -(forestLod.billboardFrom - 1)), viewer)).toBe('cloud');
    expect(treeLevel('lod', treeAt(0, -(forestLod.billboardFrom + 1)), viewer)).toBe('billboard');
  });

  it('never shows a far tree seen from above as a billboard (it would be edge-on)', () => {
    // High above the tree, and looking straight down from afar (a top view).
    expect(treeLevel('lod', treeAt(0, 0), viewFrom([0, 200, 1], [0, 0, 0]))).toBe('cloud');
    expect(treeLevel('lod', treeAt(300, 0), viewFrom([0, 200, 0.01], [0, 0, 0]))).toBe('cloud');
  });

  it('gives every tree the one level asked for otherwise', () => {
    const viewer = viewFrom([0, 2, 0], [0, 2, -10]);
    for (const mode of ['mesh', 'cloud', 'billboard'] as const)
      for (const z of [-1, -50, -500]) expect(treeLevel(mode, treeAt(0, z), viewer)).toBe(mode);
  });
});
