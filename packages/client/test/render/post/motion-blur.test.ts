import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { DrawItem } from '../../../src/render/frame';
import { framePassNames } from '../../../src/render/frame-plan';
import { MotionHistory } from '../../../src/render/post/motion-history';
import { sceneBuffers, sceneTargetWith } from '../../../src/render/post/scene-buffers';
import { screenVelocity } from '../../../src/render/post/screen-velocity';
import { presetSettings } from '../../../src/settings/presets';

// A camera at the origin looking down −z, 45° vertical field of view, a 320×180 screen.
const width = 320;
const height = 180;
const projection = mat4.perspective(mat4.create(), Math.PI / 4, width / height, 0.1, 1000);
const still = mat4.clone(projection);

/** The world-space x step that moves a point at depth d by one pixel across the screen. */
const pixelAt = (d: number) => (2 * d * Math.tan(Math.PI / 8) * (width / height)) / width;

const translation = (x: number, y = 0, z = 0) => mat4.fromTranslation(mat4.create(), [x, y, z]);

describe('the velocity buffer (chapter 10, motion blur)', () => {
  it('is zero for a still scene under a still camera', () => {
    const m = translation(1, 2, -20);
    expect(screenVelocity([0.3, 0.4, 0.5], m, m, still, still)).toEqual([0, 0]);
  });

  it('is k pixels per frame along x, in texture units, for a car moving k pixels across a still camera', () => {
    const depth = 20;
    for (const k of [1, 4, 12]) {
      const before = translation(0, 0, -depth);
      const now = translation(k * pixelAt(depth), 0, -depth);
      const [vx, vy] = screenVelocity([0, 0, 0], now, before, still, still);
      expect(vx * width).toBeCloseTo(k, 3);
      expect(vy).toBeCloseTo(0, 6);
    }
  });

  it('is the camera motion for the still world when the camera pans, and zero for the car it follows', () => {
    const depth = 20;
    const step = 3 * pixelAt(depth);
    // The camera moves +x by `step` and the car with it: the car stays put on the screen, the world slides.
    const viewBefore = still;
    const viewNow = mat4.multiply(mat4.create(), projection, translation(-step, 0, 0));
    const carBefore = translation(0, 0, -depth);
    const carNow = translation(step, 0, -depth);
    expect(screenVelocity([0, 0, 0], carNow, carBefore, viewNow, viewBefore)[0]).toBeCloseTo(0, 9);
    const world = translation(0, 0, -depth);
    expect(screenVelocity([0, 0, 0], world, world, viewNow, viewBefore)[0] * width).toBeCloseTo(-3, 3);
  });
});

describe('the matrices of the last frame', () => {
  const car = (): DrawItem & { instances: Float32Array[] } =>
    ({ instances: [translation(0) as Float32Array, translation(10) as Float32Array] }) as never;

  it('gives each moving copy and the camera the matrix of the frame before', () => {
    const history = new MotionHistory();
    const item = car();
    history.advance(still, [item]);
    // The first frame has no past: every "previous" is the matrix itself.
    expect([...history.previousOf(item, item.instances[1], 0)]).toEqual([...translation(10)]);
    item.instances[0].set(translation(1));
    item.instances[1].set(translation(12));
    const moved = mat4.multiply(mat4.create(), projection, translation(-1, 0, 0));
    history.advance(moved, [item]);
    const packed = new Float32Array(32);
    packed.set(item.instances[1], 0);
    packed.set(item.instances[0], 16);
    expect([...history.previousOf(item, packed, 0)]).toEqual([...translation(10)]);
    expect([...history.previousOf(item, packed, 16)]).toEqual([...translation(0)]);
    expect([...history.cameraBefore]).toEqual([...still]);
  });

  it('gives the frame before over many frames of motion, with the same arrays every other frame', () => {
    const history = new MotionHistory();
    const item = car();
    history.advance(still, [item]);
    const seen: Float32Array[] = [];
    for (let frame = 1; frame <= 6; frame++) {
      item.instances[0].set(translation(frame));
      item.instances[1].set(translation(10 + 2 * frame));
      history.advance(still, [item]);
      const previous = history.previousOf(item, item.instances[0], 0);
      expect([...previous]).toEqual([...translation(frame - 1)]);
      expect([...history.previousOf(item, item.instances[1], 0)]).toEqual([...translation(8 + 2 * frame)]);
      seen.push(previous);
    }
    // The history's two lists swap roles each frame: nothing is allocated once they exist.
    expect(seen[4]).toBe(seen[2]);
    expect(seen[5]).toBe(seen[3]);
  });

  it("packs a batch's previous matrices in the culler's order, for one instanced draw", () => {
    const history = new MotionHistory();
    const item = car();
    history.advance(still, [item]);
    item.instances[0].set(translation(1));
    item.instances[1].set(translation(12));
    history.advance(still, [item]);
    // The culler kept the second copy only, then both in reverse order.
    const one = history.previousModels(item, item.instances[1], 1);
    expect([...one]).toEqual([...translation(10)]);
    const packed = new Float32Array(32);
    packed.set(item.instances[1], 0);
    packed.set(item.instances[0], 16);
    const both = history.previousModels(item, packed, 2);
    expect(both.length).toBe(32);
    expect([...both.subarray(0, 16)]).toEqual([...translation(10)]);
    expect([...both.subarray(16)]).toEqual([...translation(0)]);
    // No array is made per draw: the same count reuses its array.
    expect(history.previousModels(item, packed, 2)).toBe(both);
  });

  it('keeps the last motion while nothing moves (a paused race redrawn), forgets it once time moves on', () => {
    const history = new MotionHistory();
    const item = car();
    history.advance(still, [item]);
    item.instances[0].set(translation(2));
    history.advance(still, [item]);
    history.advance(still, [item]);
    expect([...history.previousOf(item, item.instances[0], 0)]).toEqual([...translation(0)]);
    // Running again: the other copy moves, this one stands still, so its velocity is zero.
    item.instances[1].set(translation(11));
    history.advance(still, [item]);
    expect([...history.previousOf(item, item.instances[0], 0)]).toEqual([...translation(2)]);
  });
});

describe("chapter 10's screen-space buffers in the frame plan", () => {
  it('adds the normal buffer for edges, the velocity for motion blur, nothing otherwise', () => {
    const base = { colors: ['rgba16f'] as const, depth: 'depth24-stencil8' as const };
    const plain = presetSettings('10');
    expect(sceneTargetWith(base, sceneBuffers(plain)).colors).toEqual(['rgba16f']);
    const edges = { ...plain, edges: 'sobel' as const };
    expect(sceneTargetWith(base, sceneBuffers(edges)).colors).toEqual(['rgba16f', 'rgba16f']);
    const motion = { ...plain, motionBlur: true };
    expect(sceneTargetWith(base, sceneBuffers(motion)).colors).toEqual(['rgba16f', 'rgba16f', 'rg16f']);
    // Chapter 10 builds on 7–9 (textures, sky, shadows, impostors) and has its particles: the outlines
    // and the blur come after them, before tone mapping.
    expect(framePassNames({ ...edges, motionBlur: true, depthOfField: false, unsharp: 0 }, 'chase')).toEqual([
      'shadowMap',
      'litTextured',
      'billboardTrees',
      'sky',
      'particles',
      'edgeMask',
      'edges',
      'motionBlur',
      'toneMap',
      'lensFlare',
      'speedometer',
    ]);
  });
});
