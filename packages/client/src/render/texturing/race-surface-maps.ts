import type { Race } from '@nvmc/core';
import { facadeCount } from '@nvmc/scene';

/** A surface's texture names by role (`baseColor`, `normal`, `emissive`, `relief`), as @nvmc/scene's Material holds them. */
export type SurfaceMaps = Record<string, string>;

/**
 * Which of chapter 7's textures each of the race's textured surfaces takes (book 7.5, client 7.0), by the
 * draw item's mesh name: the ground, road, kerbs and tunnels, and the buildings split into their walls by
 * façade (`buildings.facade0`…, building i takes façade i mod 3) and their roofs. Plain data, so the
 * textured items (textured-race-items.ts) and the radiosity bake (its reflectances) read the same table.
 */
export function raceSurfaceMaps(race: Race): Record<string, SurfaceMaps> {
  const ground = race.groundSurface === 'dirt' || race.groundSurface === 'sand' ? 'soil' : 'grass';
  const maps: Record<string, SurfaceMaps> = {
    ground: { baseColor: ground },
    track: { baseColor: 'asphalt', normal: 'asphalt.normal' },
    curbs: { baseColor: 'kerb', relief: 'kerb.relief' },
    tunnels: { baseColor: 'tunnel' },
  };
  for (let k = 0; k < facadeCount; k++)
    maps[`buildings.facade${k}`] = {
      baseColor: `facade${k}`,
      normal: 'facade.normal',
      emissive: `facade${k}.night`,
      // Chapter 9's relief mapping marches the height the normal map carries in its alpha.
      relief: 'facade.normal',
    };
  maps['buildings.roofs'] = { baseColor: 'roof' };
  return maps;
}
