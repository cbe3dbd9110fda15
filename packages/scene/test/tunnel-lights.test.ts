import type { AreaLight } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { type Mesh, triangleCount } from '../src/mesh';
import { tunnelLightMesh, tunnelLightsMesh, tunnelLightThickness } from '../src/race/tunnel-lights';
import { openEdges, triangleNormal } from './helpers/mesh-checks';
import { bookExampleRace } from './helpers/races';

// A light turned 30° about y, 4 m up, 1 m × 0.5 m half-extents: as the book's files place them.
const c = Math.cos(Math.PI / 6);
const s = Math.sin(Math.PI / 6);
const light: AreaLight = {
  frame: [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 10, 4, -3, 1],
  size: [1, 0.5],
  color: [1, 1, 1],
};

/** Every face's normal points away from the fitting's centre (10, 4 + thickness / 2, −3). */
function expectOutward(mesh: Mesh): void {
  const centre = [10, 4 + tunnelLightThickness / 2, -3];
  for (let t = 0; t < triangleCount(mesh); t++) {
    const n = triangleNormal(mesh, t);
    const v = mesh.indices[t * 3];
    const d = [0, 1, 2].map((k) => mesh.positions[v * 3 + k] - centre[k]);
    expect(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]).toBeGreaterThan(0);
  }
}

describe('the tunnels’ light fittings', () => {
  it('is a closed box whose underside is the light’s rectangle and whose faces look outwards', () => {
    const mesh = tunnelLightMesh(light);
    expect(triangleCount(mesh)).toBe(12);
    expect(openEdges(mesh)).toEqual([]);
    const ys = Array.from(mesh.positions.filter((_, i) => i % 3 === 1));
    expect(Math.min(...ys)).toBeCloseTo(4, 6);
    expect(Math.max(...ys)).toBeCloseTo(4 + tunnelLightThickness, 6);
    // The underside's corners are the rectangle's (±w, 0, ±h) in the light's frame.
    const under = new Set<string>();
    for (let v = 0; v < mesh.positions.length / 3; v++) {
      if (Math.abs(mesh.positions[v * 3 + 1] - 4) < 1e-6) {
        under.add(`${mesh.positions[v * 3].toFixed(3)},${mesh.positions[v * 3 + 2].toFixed(3)}`);
      }
    }
    const corner = (x: number, z: number) =>
      `${(10 + c * x + s * z).toFixed(3)},${(-3 - s * x + c * z).toFixed(3)}`;
    expect([...under].sort()).toEqual(
      [corner(-1, -0.5), corner(1, -0.5), corner(1, 0.5), corner(-1, 0.5)].sort(),
    );
    expectOutward(tunnelLightMesh(light));
  });

  it('stays outward under a mirroring frame', () => {
    const mirrored: AreaLight = { ...light, frame: [-c, 0, s, 0, 0, 1, 0, 0, s, 0, c, 0, 10, 4, -3, 1] };
    expectOutward(tunnelLightMesh(mirrored));
  });

  it('gives every area light of the race a fitting', () => {
    const race = bookExampleRace();
    expect(triangleCount(tunnelLightsMesh(race))).toBe(12 * race.areaLights.length);
    expect(triangleCount(tunnelLightsMesh({ ...race, areaLights: [] }))).toBe(0);
  });
});
