import { mat4, type vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { Box6, CameraMatrices } from '../../../src/render/frame';
import { CascadeKeeper, cascadeDue, keptCovers } from '../../../src/render/shadows/cascade-schedule';
import { sliceCorners, sunCascades } from '../../../src/render/shadows/sun-cascades';

function camera(eye: vec3, target: vec3): CameraMatrices {
  const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), Math.PI / 3, 16 / 9, 0.1, 900);
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}

const scene: Box6 = [-300, -1, -300, 300, 40, 300];
const sun: [number, number, number] = [-0.42, 0.66, -0.62];

/** One frame of the keeper for a camera, as the shadow pass runs it. */
function frame(
  keeper: CascadeKeeper,
  cam: CameraMatrices,
  under = 'u',
  mode: 'every' | 'amortised' = 'amortised',
) {
  const fresh = sunCascades(cam, sun, scene, 4, 1024, 240);
  const corners = (k: number) => sliceCorners(cam, fresh[k].sliceNear, fresh[k].sliceFar);
  return { fresh, plan: keeper.plan(fresh, corners, under, mode) };
}

describe('amortised cascades (cascade-schedule.ts)', () => {
  it('cascade 0 every frame, the far ones one per frame in turn; all every frame with `every`', () => {
    const due = (f: number, mode: 'every' | 'amortised') =>
      [0, 1, 2, 3].filter((k) => cascadeDue(f, k, 4, mode));
    expect([0, 1, 2, 3, 4, 5].map((f) => due(f, 'amortised'))).toEqual([
      [0, 1],
      [0, 2],
      [0, 3],
      [0, 1],
      [0, 2],
      [0, 3],
    ]);
    expect(due(7, 'every')).toEqual([0, 1, 2, 3]);
    expect([0, 1, 2].map((f) => [0, 1].filter((k) => cascadeDue(f, k, 2, 'amortised')))).toEqual([
      [0, 1],
      [0, 1],
      [0, 1],
    ]);
    expect(cascadeDue(5, 0, 1, 'amortised')).toBe(true);
    expect(() => cascadeDue(0, 4, 4, 'amortised')).toThrow(/cascade 4/);
    expect(() => cascadeDue(-1, 0, 4, 'amortised')).toThrow(/frame -1/);
  });

  it('the first frame draws every map; a still camera then draws only what is due, each kept with the camera it was drawn with', () => {
    const keeper = new CascadeKeeper();
    const cam = camera([10, 3, 70], [20, 1, 70]);
    const first = frame(keeper, cam);
    expect(first.plan.redraw).toEqual([true, true, true, true]);
    const drawnWith = first.plan.cascades.map((c) => c.camera);
    const second = frame(keeper, cam);
    expect(second.plan.redraw).toEqual([true, false, true, false]);
    // Cascades 1 and 3 are sampled with the light cameras of frame 0, the very matrices that drew them.
    expect(second.plan.cascades[1].camera).toBe(drawnWith[1]);
    expect(second.plan.cascades[3].camera).toBe(drawnWith[3]);
    expect(second.plan.cascades[2].camera).toBe(second.fresh[2].camera);
  });

  it('a camera that moved a little keeps the far maps (they still cover their slices); one that moved far redraws them', () => {
    const keeper = new CascadeKeeper();
    frame(keeper, camera([10, 3, 70], [20, 1, 70]));
    // 0.3 m on: frame 1 draws 0 and 2 (due); 1 and 3 kept with frame 0's matrices, which still cover.
    const near = frame(keeper, camera([10.3, 3, 70], [20.3, 1, 70]));
    expect(near.plan.redraw).toEqual([true, false, true, false]);
    const keptCamera = near.plan.cascades[3].camera;
    // Each kept map covers the slice it now shades, as well as a fresh fit would.
    for (const k of [1, 3]) {
      const corners = sliceCorners(
        camera([10.3, 3, 70], [20.3, 1, 70]),
        near.fresh[k].sliceNear,
        near.fresh[k].sliceFar,
      );
      expect(keptCovers(near.plan.cascades[k], near.fresh[k], corners)).toBe(true);
    }
    // 200 m away and turned round: no kept map covers its slice any more, all drawn.
    const far = frame(keeper, camera([210, 3, 70], [200, 1, 60]));
    expect(far.plan.redraw).toEqual([true, true, true, true]);
    expect(far.plan.cascades[3].camera).not.toBe(keptCamera);
  });

  it('everything is drawn anew when what the maps depend on changes, in `every` mode, and after a reset', () => {
    const keeper = new CascadeKeeper();
    const cam = camera([10, 3, 70], [20, 1, 70]);
    frame(keeper, cam);
    expect(frame(keeper, cam, 'other sun').plan.redraw).toEqual([true, true, true, true]);
    expect(frame(keeper, cam, 'other sun', 'every').plan.redraw).toEqual([true, true, true, true]);
    keeper.reset();
    expect(frame(keeper, cam, 'other sun').plan.redraw).toEqual([true, true, true, true]);
  });

  it('a kept map that misses a point the fresh fit covers does not cover', () => {
    const cam = camera([10, 3, 70], [20, 1, 70]);
    // Cascade 0 of 4 (a few metres wide), fitted 30 m on.
    const [fresh] = sunCascades(cam, sun, scene, 4, 1024, 240);
    const moved = sunCascades(camera([40, 3, 70], [50, 1, 70]), sun, scene, 4, 1024, 240)[0];
    const corners = sliceCorners(cam, fresh.sliceNear, fresh.sliceFar);
    expect(keptCovers(fresh, fresh, corners)).toBe(true);
    expect(keptCovers(moved, fresh, corners)).toBe(false);
  });
});
