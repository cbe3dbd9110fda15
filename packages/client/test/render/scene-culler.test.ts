import { carMaterials } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { Box6, DrawItem } from '../../src/render/frame';
import type { GpuMesh } from '../../src/render/gpu-mesh';
import { SceneCuller, transformBox } from '../../src/render/scene-culler';
import { ViewBatches, ViewSet } from '../../src/render/views';

/** A draw item whose mesh is never drawn here (the culler only reads its name and, with upload, its buffer). */
function item(
  name: string,
  localBounds: Box6,
  positions: [number, number, number][],
  dynamic = false,
): DrawItem {
  return {
    mesh: { name } as GpuMesh,
    instances: positions.map((p) => mat4.fromTranslation(mat4.create(), p) as Float32Array),
    material: carMaterials().body,
    edgeColor: [0, 0, 0],
    localBounds,
    dynamic,
  };
}

const unitBox: Box6 = [-0.5, 0, -0.5, 0.5, 1, 0.5];

/** Looking down −z from z = 10 at the origin, 90° field of view, near 1, far 100. */
function viewProjection(): mat4 {
  const view = mat4.lookAt(mat4.create(), [0, 0.5, 10], [0, 0.5, 0], [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), Math.PI / 2, 1, 1, 100);
  return mat4.multiply(mat4.create(), projection, view);
}

describe('frustum culling of the scene with the BVH', () => {
  it('moves a local box by a model matrix (rotation included) to its world box', () => {
    const m = mat4.fromYRotation(mat4.create(), Math.PI / 2);
    mat4.translate(m, m, [2, 0, 0]);
    const box = transformBox([0, 0, 0, 2, 1, 1], m);
    // x → −z and z → x after a quarter turn about y; the translation is applied first in the local frame.
    [0, 0, -4, 1, 1, -2].forEach((v, i) => {
      expect(box[i]).toBeCloseTo(v, 9);
    });
  });

  it('counts the copies drawn and culled in a known scene, static and moving alike', () => {
    // Ten trees along x at z = 0: with a 90° view from z = 10, |x| ≤ ~10.5 is in view.
    const trees = item(
      'tree.crown',
      unitBox,
      [-40, -30, -20, -9, -3, 0, 3, 9, 30, 40].map((x) => [x, 0, 0]),
    );
    // Two cars: one in front of the eye, one behind it.
    const cars = item(
      'car.body',
      unitBox,
      [
        [0, 0, 5],
        [0, 0, 20],
      ],
      true,
    );
    const culler = new SceneCuller([trees, cars]);
    const view = new ViewBatches(culler.items, null);
    culler.cull(viewProjection(), view);
    const batches = view.batches;
    expect(batches[0].count).toBe(5);
    expect(batches[1].count).toBe(1);
    expect(view.counts).toEqual({ drawn: 6, culled: 6 });
    // The packed matrices are the surviving copies' own.
    const xs = Array.from({ length: batches[0].count }, (_, k) => batches[0].matrices[k * 16 + 12]).sort(
      (a, b) => a - b,
    );
    expect(xs).toEqual([-9, -3, 0, 3, 9]);
  });

  it('draws every copy with culling off, and neither draws nor counts an item left out', () => {
    const trees = item('tree.crown', unitBox, [
      [-40, 0, 0],
      [0, 0, 0],
    ]);
    const road = item('track', unitBox, [[0, 0, 0]]);
    const culler = new SceneCuller([trees, road]);
    const view = new ViewBatches(culler.items, null);
    culler.cull(viewProjection(), view, { frustumCulling: false });
    expect(view.counts).toEqual({ drawn: 3, culled: 0 });
    culler.cull(viewProjection(), view, { include: (i) => !i.mesh.name.startsWith('tree.') });
    expect(view.batches[0].count).toBe(0);
    expect(view.counts).toEqual({ drawn: 1, culled: 0 });
  });

  it('bounds the whole static scene for near and far planes', () => {
    const culler = new SceneCuller([
      item('tree.crown', unitBox, [
        [-4, 0, 0],
        [6, 0, 2],
      ]),
    ]);
    expect(culler.sceneBounds).toEqual([-4.5, 0, -0.5, 6.5, 1, 2.5]);
  });

  it('culls two views in one frame into their own batches: the sun behind the camera sees other trees', () => {
    // Trees in front of the camera (z < 10, it looks down −z) and behind it (z > 10).
    const trees = item('tree.crown', unitBox, [
      [0, 0, 0],
      [2, 0, -5],
      [0, 0, 20],
      [-2, 0, 30],
      [1, 0, 25],
    ]);
    const culler = new SceneCuller([trees]);
    const views = new ViewSet(null);
    // A "sun" at the camera's place looking the other way (+z).
    const sunView = mat4.lookAt(mat4.create(), [0, 0.5, 10], [0, 0.5, 20], [0, 1, 0]);
    const sun = mat4.multiply(
      mat4.create(),
      mat4.perspective(mat4.create(), Math.PI / 2, 1, 1, 100),
      sunView,
    );
    const camera = { view: mat4.create(), projection: mat4.create(), viewProjection: viewProjection() };
    views.begin(culler, [
      { name: 'camera', camera, frustumCulling: true, instancing: false, options: { cockpitMask: true } },
      { name: 'sun', camera: { ...camera, viewProjection: sun }, frustumCulling: true, instancing: false },
    ]);
    const seen = views.get('camera');
    const fromSun = views.get('sun');
    const zs = (v: typeof seen) =>
      Array.from({ length: v.batches[0].count }, (_, k) => v.batches[0].matrices[k * 16 + 14]).sort(
        (a, b) => a - b,
      );
    // Culling the sun's view after the camera's left the camera's batches and counts as they were.
    expect(zs(seen)).toEqual([-5, 0]);
    expect(zs(fromSun)).toEqual([20, 25, 30]);
    expect(seen.batches).not.toBe(fromSun.batches);
    expect(seen.batches[0].matrices).not.toBe(fromSun.batches[0].matrices);
    expect(seen.counts).toEqual({ drawn: 2, culled: 3 });
    expect(fromSun.counts).toEqual({ drawn: 3, culled: 2 });
    // Per-view options: the cockpit mask is the camera's alone; each view is culled once per frame.
    expect(seen.options.cockpitMask).toBe(true);
    expect(fromSun.options.cockpitMask).toBeUndefined();
    expect(views.get('camera')).toBe(seen);
    expect(views.figures().map((f) => f.name)).toEqual(['camera', 'sun']);
    expect(() => views.get('mirror')).toThrow('render: no view "mirror" this frame (views: camera, sun)');
  });
});

describe("a view's copy filter (the forest's level of detail)", () => {
  it('draws only the copies it keeps, counting the others neither drawn nor culled', () => {
    const trees = item(
      'tree.crown',
      unitBox,
      [-9, -3, 0, 3, 9, 40].map((x) => [x, 0, 0]),
    );
    const culler = new SceneCuller([trees]);
    for (const frustumCulling of [true, false]) {
      const batches = new ViewBatches([trees], null);
      culler.cull(viewProjection(), batches, {
        frustumCulling,
        includeInstance: (_item, model) => model[12] >= 0,
      });
      const xs = Array.from(
        { length: batches.batches[0].count },
        (_, i) => batches.batches[0].matrices[16 * i + 12],
      );
      expect(xs.sort((a, b) => a - b)).toEqual(frustumCulling ? [0, 3, 9] : [0, 3, 9, 40]);
      expect(batches.counts).toEqual(frustumCulling ? { drawn: 3, culled: 1 } : { drawn: 4, culled: 0 });
    }
  });
});
