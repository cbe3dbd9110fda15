import { readFileSync } from 'node:fs';
import { parseRace } from '@nvmc/core';
import { srgbToLinear } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { bakeScene, plainSurfaceNames } from '../../src/radiosity/bake-surfaces';
import { meanLinearAlbedo, surfaceAlbedos } from '../../src/radiosity/texture-albedo';
import { raceSurfaceMaps } from '../../src/render/texturing/race-surface-maps';

const raceFile = new URL('../../../../races/city.json', import.meta.url);
const race = parseRace(readFileSync(raceFile), { fileName: 'races/city.json' }).race;
type Rgb = [number, number, number];
const lighting = {
  sun: { direction: [0.3, 0.8, 0.5] as Rgb, irradiance: [3, 3, 3] as Rgb, angularRadius: 0.005 },
  sky: {
    kind: 'gradient' as const,
    zenith: [0.2, 0.3, 0.5] as Rgb,
    horizon: [0.4, 0.4, 0.5] as Rgb,
    ground: [0.1, 0.1, 0.1] as Rgb,
  },
};

/** An RGBA image of `w` × `h` texels from a function of the texel index. */
function image(w: number, h: number, texel: (t: number) => [number, number, number]) {
  const data = new Uint8Array(w * h * 4);
  for (let t = 0; t < w * h; t++) data.set([...texel(t), 255], t * 4);
  return { width: w, height: h, data };
}

describe("the bake's reflectances from the textures", () => {
  it('averages the texels in linear light, not the bytes', () => {
    // Half black, half white: the surface reflects half the light. Decoding the mean byte would say 0.21.
    const checker = image(4, 4, (t) => (t % 2 ? [255, 255, 255] : [0, 0, 0]));
    expect(meanLinearAlbedo(checker)).toEqual([0.5, 0.5, 0.5]);
    const flat = meanLinearAlbedo(image(3, 2, () => [188, 100, 20]));
    expect(flat[0]).toBeCloseTo(srgbToLinear(188 / 255), 12);
    expect(flat[1]).toBeCloseTo(srgbToLinear(100 / 255), 12);
    expect(flat[2]).toBeCloseTo(srgbToLinear(20 / 255), 12);
    expect(() =>
      meanLinearAlbedo({ width: 2, height: 2, data: new Uint8Array(12) }, 'texture "roof"'),
    ).toThrow('radiosity: texture "roof" is 2×2 with 12 bytes, not 4 a texel');
  });

  it('gives every textured surface its colour map mean, and names a map that is missing', () => {
    const maps = raceSurfaceMaps(race);
    const grey = image(2, 2, () => [128, 128, 128]);
    const names = [...new Set(Object.values(maps).map((m) => m.baseColor))];
    const albedos = surfaceAlbedos(maps, Object.fromEntries(names.map((n) => [n, grey])));
    expect(Object.keys(albedos).sort()).toEqual([
      'buildings.facade0',
      'buildings.facade1',
      'buildings.facade2',
      'buildings.roofs',
      'curbs',
      'ground',
      'track',
      'tunnels',
    ]);
    expect(() => surfaceAlbedos(maps, {})).toThrow('radiosity: surface "ground" takes texture');
  });
});

describe("the bake's scene", () => {
  it("without textures: the untextured game's static surfaces with their materials' reflectances", () => {
    const { description, surfaces } = bakeScene(race, lighting, null);
    expect(surfaces.map((s) => s.name)).toEqual([...plainSurfaceNames]);
    surfaces.forEach((s, k) => {
      expect(description.objects[k].mesh.indices.length).toBe(s.mesh.indices.length);
    });
  });

  it('with textures: the façades and roofs in place of the buildings, each reflecting its albedo', () => {
    const albedos = Object.fromEntries(
      Object.keys(raceSurfaceMaps(race)).map((name, k) => [
        name,
        [0.1 + 0.05 * k, 0.2, 0.3] as [number, number, number],
      ]),
    );
    const plain = bakeScene(race, lighting, null);
    const { description, surfaces } = bakeScene(race, lighting, albedos);
    expect(surfaces.map((s) => s.name)).toEqual([
      'ground',
      'track',
      'curbs',
      'buildings.facade0',
      'buildings.facade1',
      'buildings.facade2',
      'buildings.roofs',
      'tunnels',
    ]);
    // The objects line up with the surfaces triangle for triangle (bakedMesh reads them in this order),
    // and after them come the same lights as without textures.
    surfaces.forEach((s, k) => {
      const object = description.objects[k];
      expect(object.mesh.indices.length).toBe(s.mesh.indices.length);
      const m = description.materials[object.material];
      expect(m.kind === 'diffuse' && m.albedo).toEqual(albedos[s.name]);
    });
    expect(description.objects.length - surfaces.length).toBe(
      plain.description.objects.length - plain.surfaces.length,
    );
    // The walls and roofs are the buildings less their floors: fewer triangles, none new.
    const count = (names: string[]) =>
      surfaces.filter((s) => names.includes(s.name)).reduce((n, s) => n + s.mesh.indices.length / 3, 0);
    const buildings = plain.surfaces.find((s) => s.name === 'buildings')!.mesh.indices.length / 3;
    const split = count(['buildings.facade0', 'buildings.facade1', 'buildings.facade2', 'buildings.roofs']);
    expect(split).toBeGreaterThan(0.5 * buildings);
    expect(split).toBeLessThanOrEqual(buildings);
  });
});
