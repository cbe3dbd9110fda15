import { describe, expect, it } from 'vitest';
import {
  angleBetweenDegrees,
  ImpostorRefresher,
  needsRefresh,
  type Vec3,
} from '../../../src/render/impostors/impostor-refresh';
import {
  isFarTreeGroup,
  treeGroupCentre,
  treeGroupOf,
  treeGroups,
} from '../../../src/render/impostors/tree-groups';

/** The direction at `degrees` from +x in the ground plane, `length` long. */
const at = (degrees: number, length = 1): Vec3 => [
  length * Math.cos((degrees * Math.PI) / 180),
  0,
  length * Math.sin((degrees * Math.PI) / 180),
];

describe('the refresh rule of on-the-fly impostors', () => {
  it('measures the angle between two directions, whatever their lengths', () => {
    expect(angleBetweenDegrees(at(0), at(90, 5))).toBeCloseTo(90, 9);
    expect(angleBetweenDegrees(at(10, 3), at(14, 200))).toBeCloseTo(4, 9);
    expect(angleBetweenDegrees([0, 1, 0], [0, 1, 0])).toBe(0);
    expect(() => angleBetweenDegrees([0, 0, 0], at(0))).toThrow(/length 0/);
  });

  it('takes a picture never taken, and again only past the threshold', () => {
    expect(needsRefresh(null, at(0), 5)).toBe(true);
    expect(needsRefresh(at(0), at(4.9), 5)).toBe(false);
    expect(needsRefresh(at(0), at(5.1), 5)).toBe(true);
    expect(() => needsRefresh(at(0), at(1), 0)).toThrow(/threshold must be > 0/);
  });

  it('counts every picture in the first frame, none for a still eye, those turned past it when it moves', () => {
    const refresher = new ImpostorRefresher();
    const groups = [0, 30, 60, 90].map((degrees) => ({ id: `g${degrees}`, direction: at(degrees, 200) }));
    expect(refresher.update(groups, 5)).toEqual(['g0', 'g30', 'g60', 'g90']);
    expect(refresher.update(groups, 5)).toEqual([]);
    // Two groups seen 3° further round: under the threshold, kept; then 3° more (6° from the picture).
    const turned = (by: number) =>
      groups.map((g, i) => (i < 2 ? { id: g.id, direction: at(i * 30 + by, 180) } : g));
    expect(refresher.update(turned(3), 5)).toEqual([]);
    expect(refresher.update(turned(6), 5)).toEqual(['g0', 'g30']);
    // The picture now holds the 6° direction: back to 3° is 3° off it, kept.
    expect(refresher.update(turned(3), 5)).toEqual([]);
    refresher.clear();
    expect(refresher.update(groups, 5)).toHaveLength(4);
  });

  it('groups the trees by cell and calls a group far by its cell centre', () => {
    const { cell, pictureFrom } = treeGroups;
    expect(treeGroupOf(0.5 * cell, 1.5 * cell)).toBe('0,1');
    expect(treeGroupOf(-0.1, 0)).toBe('-1,0');
    expect(treeGroupCentre('0,1')).toEqual([0.5 * cell, 0, 1.5 * cell]);
    const eye = [0.5 * cell, 10, 0.5 * cell];
    expect(isFarTreeGroup(0.1 * cell, 0.1 * cell, eye)).toBe(false);
    expect(isFarTreeGroup(0.5 * cell, 0.5 * cell + pictureFrom + cell, eye)).toBe(true);
  });
});
