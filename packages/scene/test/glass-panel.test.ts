import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { parseRace, type Race, type Vec3 } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { glassPanelMesh, glassPanelPlacement, glassPanelSize } from '../src/race/glass-panel';

const files = ['city.json', 'countryside.json', 'book/city.js'];

function readShipped(file: string): Race {
  const text = readFileSync(fileURLToPath(new URL(`../../../races/${file}`, import.meta.url)), 'utf8');
  return parseRace(text, { fileName: file }).race;
}

/** Horizontal distance from p to the polygon's boundary, and whether p is inside it. */
function toOutline(p: readonly number[], outline: readonly { x: number; z: number }[]) {
  let distance = Infinity;
  let inside = false;
  outline.forEach((a, k) => {
    const b = outline[(k + 1) % outline.length];
    const ex = b.x - a.x;
    const ez = b.z - a.z;
    const t = Math.min(1, Math.max(0, ((p[0] - a.x) * ex + (p[2] - a.z) * ez) / (ex * ex + ez * ez)));
    distance = Math.min(distance, Math.hypot(p[0] - a.x - ex * t, p[2] - a.z - ez * t));
    if (a.z > p[2] !== b.z > p[2] && p[0] < a.x + ((p[2] - a.z) / (b.z - a.z)) * ex) inside = !inside;
  });
  return { distance, inside };
}

describe.each(files)('the glass panel of races/%s (exercise 8.6.2 #2)', (file) => {
  const race = readShipped(file);
  const panel = glassPanelPlacement(race)!;

  it('is a 2 × 2 m upright quad standing on the ground', () => {
    const [a, b, c, d] = panel.corners;
    const length = (p: Vec3, q: Vec3) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    expect(length(a, b)).toBeCloseTo(glassPanelSize, 6);
    expect(length(b, c)).toBeCloseTo(glassPanelSize, 6);
    expect(a[1]).toBe(0);
    expect(b[1]).toBe(0);
    expect(c[1]).toBe(glassPanelSize);
    expect(d[1]).toBe(glassPanelSize);
    expect(panel.normal[1]).toBe(0);
    expect(Math.hypot(...panel.normal)).toBeCloseTo(1, 9);
  });

  it("stands in front of its building's wall, at right angles to it, outside it and off the road", () => {
    const building = race.buildings[panel.building];
    for (const corner of panel.corners) {
      const { distance, inside } = toOutline(corner, building.outline);
      expect(inside, `corner ${corner} inside building ${panel.building}`).toBe(false);
      expect(distance).toBeLessThanOrEqual(4.1);
    }
    // One bottom corner near the wall, the other farther out: the panel stands out of the wall.
    const [near, far] = [panel.corners[0], panel.corners[1]]
      .map((c) => toOutline(c, building.outline).distance)
      .sort((a, b) => a - b);
    expect(far - near).toBeGreaterThan(1.9);
    expect(near).toBeGreaterThanOrEqual(0.1 - 1e-9);
    const { centerline, widths } = race.track;
    for (const corner of panel.corners)
      for (const [i, p] of centerline.entries())
        expect(
          Math.hypot(p[0] - corner[0], p[2] - corner[2]),
          `corner ${corner} on the road`,
        ).toBeGreaterThan(widths[i] / 2 - 1e-6);
    // Its face turned against the lap's direction where it stands.
    const i = centerline.reduce(
      (best, p, k) =>
        Math.hypot(p[0] - panel.centre[0], p[2] - panel.centre[2]) <
        Math.hypot(centerline[best][0] - panel.centre[0], centerline[best][2] - panel.centre[2])
          ? k
          : best,
      0,
    );
    const next = centerline[(i + 1) % centerline.length];
    const ahead = [next[0] - centerline[i][0], next[2] - centerline[i][2]];
    expect(ahead[0] * panel.normal[0] + ahead[1] * panel.normal[2]).toBeLessThan(0);
  });

  it('is the same for the same race, and its mesh faces the road', () => {
    expect(glassPanelPlacement(readShipped(file))).toEqual(panel);
    const mesh = glassPanelMesh(panel);
    const p = mesh.positions;
    const e1 = [p[3] - p[0], p[4] - p[1], p[5] - p[2]];
    const e2 = [p[6] - p[0], p[7] - p[1], p[8] - p[2]];
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    expect(n[0] * panel.normal[0] + n[2] * panel.normal[2]).toBeGreaterThan(0);
    expect(Array.from(mesh.uvs!)).toEqual([0, 0, 1, 0, 1, 1, 0, 1]);
  });
});

describe('the glass panel', () => {
  it('is beside the first building along the lap from the start position', () => {
    const race = readShipped('city.json');
    const { centerline, distances, length } = race.track;
    const nearestIndex = (p: readonly number[]) =>
      centerline.reduce(
        (best, c, i) =>
          Math.hypot(c[0] - p[0], c[2] - p[2]) <
          Math.hypot(centerline[best][0] - p[0], centerline[best][2] - p[2])
            ? i
            : best,
        0,
      );
    const start = nearestIndex(race.startPosition);
    // Each building's nearest centreline point (to any point of its outline), by brute force.
    const along = race.buildings.map((b) => {
      let best = { d: Infinity, i: 0 };
      centerline.forEach((c, i) => {
        const d = toOutline(c, b.outline).distance;
        if (d < best.d) best = { d, i };
      });
      return (distances[best.i] - distances[start] + length) % length;
    });
    const panel = glassPanelPlacement(race)!;
    expect(along[panel.building]).toBe(Math.min(...along));
    // From another start, another building comes first.
    const later =
      centerline[(centerline.indexOf(centerline[nearestIndex(panel.centre)]) + 5) % centerline.length];
    expect(glassPanelPlacement({ ...race, startPosition: later })!.building).not.toBe(panel.building);
    expect(glassPanelPlacement({ ...race, buildings: [] })).toBeNull();
  });
});
