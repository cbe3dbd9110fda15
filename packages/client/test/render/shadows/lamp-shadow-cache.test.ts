import { describe, expect, it } from 'vitest';
import { LampShadowCache, lampKey } from '../../../src/render/shadows/lamp-shadow-cache';

const faces = 5;
const under = 'settings-a';

/** The work of every face of every row, given per row the faces a car reaches. */
function work(cache: LampShadowCache, fresh: boolean[], reach: number[][]) {
  return fresh.map((isFresh, row) =>
    Array.from({ length: faces }, (_, face) =>
      cache.faceWork(row, face, isFresh, reach[row]?.includes(face) ?? false),
    ),
  );
}

describe("the lamps' cached shadow faces (lamp-shadow-cache.ts)", () => {
  it('draws every row anew on the first frame, then none while the same lamps stay chosen', () => {
    const cache = new LampShadowCache();
    const first = cache.place(['a', 'b', 'c', 'd'], faces, under);
    expect(first.fresh).toEqual([true, true, true, true]);
    // A fresh row copies every face from the cache (its tiles held nothing).
    expect(
      work(cache, first.fresh, [])
        .flat()
        .every((w) => w.restore && !w.drawCars),
    ).toBe(true);
    // Same lamps, nearest first in another order: every lamp keeps its row, none drawn anew.
    const second = cache.place(['c', 'a', 'd', 'b'], faces, under);
    expect(second.keys).toEqual(['a', 'b', 'c', 'd']);
    expect(second.fresh).toEqual([false, false, false, false]);
    // No car anywhere: no face costs anything.
    expect(
      work(cache, second.fresh, [])
        .flat()
        .some((w) => w.restore || w.drawCars),
    ).toBe(false);
  });

  it('redraws only the faces a car reaches, restores a face once after the car leaves it, then leaves it', () => {
    const cache = new LampShadowCache();
    work(cache, cache.place(['a', 'b'], faces, under).fresh, []);
    // A car reaches face 3 of row 1.
    let rows = cache.place(['a', 'b'], faces, under);
    let w = work(cache, rows.fresh, [[], [3]]);
    expect(w[1][3]).toEqual({ restore: true, drawCars: true });
    expect(w.flat().filter((x) => x.restore || x.drawCars).length).toBe(1);
    // It moves on to face 4: face 4 is drawn with the car, face 3 restored to the static depth alone.
    rows = cache.place(['a', 'b'], faces, under);
    w = work(cache, rows.fresh, [[], [4]]);
    expect(w[1][3]).toEqual({ restore: true, drawCars: false });
    expect(w[1][4]).toEqual({ restore: true, drawCars: true });
    // It leaves the lamp: face 4 restored once, then nothing.
    rows = cache.place(['a', 'b'], faces, under);
    w = work(cache, rows.fresh, []);
    expect(w[1][4]).toEqual({ restore: true, drawCars: false });
    expect(w.flat().filter((x) => x.restore).length).toBe(1);
    rows = cache.place(['a', 'b'], faces, under);
    expect(
      work(cache, rows.fresh, [])
        .flat()
        .some((x) => x.restore || x.drawCars),
    ).toBe(false);
  });

  it('a face whose cars stand still keeps its picture; one whose cars move is drawn again', () => {
    const cache = new LampShadowCache();
    work(cache, cache.place(['a'], faces, under).fresh, []);
    cache.place(['a'], faces, under);
    expect(cache.faceWork(0, 2, false, true, false)).toEqual({ restore: true, drawCars: true });
    cache.place(['a'], faces, under);
    // The same car, the same matrix: nothing to do.
    expect(cache.faceWork(0, 2, false, true, true)).toEqual({ restore: false, drawCars: false });
    cache.place(['a'], faces, under);
    expect(cache.faceWork(0, 2, false, true, false)).toEqual({ restore: true, drawCars: true });
    // A fresh row draws whatever the cars did.
    cache.place(['a'], faces, 'settings-b');
    expect(cache.faceWork(0, 2, true, true, true)).toEqual({ restore: true, drawCars: true });
  });

  it('a lamp joining the set takes the row the leaving lamp had, and only that row is drawn anew', () => {
    const cache = new LampShadowCache();
    work(cache, cache.place(['a', 'b', 'c'], faces, under).fresh, [[], [0], []]);
    const rows = cache.place(['c', 'x', 'a'], faces, under);
    expect(rows.keys).toEqual(['a', 'x', 'c']);
    expect(rows.fresh).toEqual([false, true, false]);
    const w = work(cache, rows.fresh, []);
    // The new lamp's row is copied whole from the cache (the old lamp's car there goes with it).
    expect(w[1].every((x) => x.restore && !x.drawCars)).toBe(true);
    expect(w[0].concat(w[2]).some((x) => x.restore || x.drawCars)).toBe(false);
  });

  it('draws everything anew when the settings change, the lamp count changes, or after a reset', () => {
    const cache = new LampShadowCache();
    work(cache, cache.place(['a', 'b'], faces, under).fresh, []);
    expect(cache.place(['a', 'b'], faces, 'settings-b').fresh).toEqual([true, true]);
    work(cache, [true, true], []);
    expect(cache.place(['a', 'b', 'c'], faces, 'settings-b').fresh).toEqual([true, true, true]);
    work(cache, [true, true, true], []);
    cache.reset();
    expect(cache.place(['a', 'b', 'c'], faces, 'settings-b').fresh).toEqual([true, true, true]);
  });

  it('refuses a lamp chosen twice and a face never placed', () => {
    const cache = new LampShadowCache();
    expect(() => cache.place(['a', 'a'], faces, under)).toThrow(/chosen twice/);
    cache.place(['a'], faces, under);
    expect(() => cache.faceWork(1, 0, false, true)).toThrow(/no row 1 face 0/);
  });

  it("a lamp's key names its index, place and reach (another race's lamp is another key)", () => {
    const lamp = { position: [1, 6, -2], range: 18 };
    expect(lampKey(3, lamp)).toBe(lampKey(3, { position: [1, 6, -2], range: 18 }));
    expect(lampKey(3, lamp)).not.toBe(lampKey(3, { position: [1, 6, -3], range: 18 }));
    expect(lampKey(3, lamp)).not.toBe(lampKey(4, lamp));
  });
});
