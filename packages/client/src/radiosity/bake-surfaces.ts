import type { Race } from '@nvmc/core';
import { buildingSurfaces, type Mesh, raceMeshes } from '@nvmc/scene';
import {
  type Material,
  raceParts,
  raceScene,
  type SceneDescription,
  type Sky,
  type SunLight,
} from '@nvmc/trace';

type Rgb = [number, number, number];

/** The static meshes that get the bake, as `raceDrawItems` names them (trees and lamps are instanced). */
export const plainSurfaceNames = ['ground', 'track', 'curbs', 'buildings', 'tunnels'] as const;

/** One surface of the bake: its draw item's name and the mesh drawn, in the scene's triangle order. */
export interface BakeSurface {
  name: string;
  /** The mesh as the game draws it (the road without the tracer's lift); same triangles as the scene's. */
  mesh: Mesh;
}

/**
 * The radiosity bake's scene (book chapter 11, "Radiosity"): the race's static surfaces, without the
 * cars (they move) and without the trees and lamps (drawn instanced, they cannot take per-vertex colours,
 * and their thousands of small triangles, 7 in 10 of the city's, would triple the bake), lit by `sun` and
 * `sky` and the race's lamps and tunnel lights. The objects come first in `surfaces`' order, then the
 * tunnels' area lights.
 *
 * `albedos` null: the surfaces as the untextured game draws them, each patch the reflectance of its
 * @nvmc/scene material (its sRGB colour decoded). Otherwise the game draws chapter 7's textures and the
 * bake follows it: the buildings are their façades and roofs (`buildingSurfaces`, the textured items'
 * meshes), and every surface named in `albedos` reflects that colour — its texture's mean linear albedo
 * (texture-albedo.ts) — so the light the bake bounces is the light the textured picture reflects.
 */
export function bakeScene(
  race: Race,
  lighting: { sun: SunLight | null; sky: Sky },
  albedos: Record<string, Rgb> | null,
): { description: SceneDescription; surfaces: BakeSurface[] } {
  const description = raceScene(race, { car: false, ...lighting });
  const parts = raceParts(race);
  const drawn = raceMeshes(race);
  const objects = description.objects.slice(parts.length);
  const kept: SceneDescription['objects'] = [];
  const surfaces: BakeSurface[] = [];
  const materials = description.materials;
  const reflecting = (material: number, name: string): number => {
    const albedo = albedos?.[name];
    if (!albedo) return material;
    const m = materials[material];
    const textured: Material =
      m.kind === 'diffuse' ? { ...m, albedo: [...albedo] } : { kind: 'diffuse', albedo: [...albedo] };
    return materials.push(textured) - 1;
  };
  parts.forEach((part, k) => {
    if (!(plainSurfaceNames as readonly string[]).includes(part.name)) return;
    const { material } = description.objects[k];
    if (part.name === 'buildings' && albedos) {
      const split = buildingSurfaces(race);
      const named = [
        ...split.facades.map((mesh, f) => ({ name: `buildings.facade${f}`, mesh })),
        { name: 'buildings.roofs', mesh: split.roofs },
      ];
      for (const { name, mesh } of named) {
        if (mesh.indices.length === 0) continue;
        kept.push({ mesh, material: reflecting(material, name) });
        surfaces.push({ name, mesh });
      }
      return;
    }
    kept.push({ mesh: part.mesh, material: reflecting(material, part.name) });
    surfaces.push({ name: part.name, mesh: drawn[part.name as keyof typeof drawn] as Mesh });
  });
  description.objects = [...kept, ...objects];
  return { description, surfaces };
}
