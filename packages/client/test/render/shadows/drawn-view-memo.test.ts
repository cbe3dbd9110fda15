import { describe, expect, it } from 'vitest';
import type { DrawBatch, DrawItem } from '../../../src/render/frame';
import { DrawnViewMemo } from '../../../src/render/shadows/drawn-view-memo';

const car = { dynamic: true } as DrawItem;
const house = {} as DrawItem;

function batch(item: DrawItem, copies: number[][]): DrawBatch {
  const matrices = new Float32Array(Math.max(1, copies.length) * 16);
  copies.forEach((m, i) => {
    matrices.set(m, i * 16);
  });
  return { item, matrices, count: copies.length, arrays: null };
}

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const at = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];

describe('a shadow view drawn again the same is kept (drawn-view-memo.ts)', () => {
  it('unchanged for the same camera, the same static counts and the same car matrices', () => {
    const memo = new DrawnViewMemo();
    const view = () => [batch(house, [identity, identity]), batch(car, [at(1), at(5)])];
    expect(memo.unchanged(identity, view(), 'u')).toBe(false);
    expect(memo.unchanged(identity, view(), 'u')).toBe(true);
    expect(memo.unchanged(identity, view(), 'u')).toBe(true);
  });

  it('changed when a car moves, joins or leaves, when the camera or the settings change, and after a reset', () => {
    const memo = new DrawnViewMemo();
    memo.unchanged(identity, [batch(house, [identity]), batch(car, [at(1)])], 'u');
    expect(memo.unchanged(identity, [batch(house, [identity]), batch(car, [at(1.001)])], 'u')).toBe(false);
    expect(memo.unchanged(identity, [batch(house, [identity]), batch(car, [at(1.001), at(3)])], 'u')).toBe(
      false,
    );
    expect(memo.unchanged(identity, [batch(house, [identity]), batch(car, [])], 'u')).toBe(false);
    expect(memo.unchanged(at(2), [batch(house, [identity]), batch(car, [])], 'u')).toBe(false);
    expect(memo.unchanged(at(2), [batch(house, [identity]), batch(car, [])], 'v')).toBe(false);
    expect(memo.unchanged(at(2), [batch(house, [identity]), batch(car, [])], 'v')).toBe(true);
    expect(memo.unchanged(at(2), [batch(house, []), batch(car, [])], 'v')).toBe(false);
    memo.reset();
    expect(memo.unchanged(at(2), [batch(house, []), batch(car, [])], 'v')).toBe(false);
    // Other items (a new race): changed.
    expect(memo.unchanged(at(2), [batch({} as DrawItem, []), batch(car, [])], 'v')).toBe(false);
  });
});
