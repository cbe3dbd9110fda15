import type { Race } from '@nvmc/core';
import { buildingSurfaces, type Material, type Mesh } from '@nvmc/scene';
import type { GLContext } from '../../gl/context';
import { meshBox } from '../car-hierarchy';
import type { DrawItem } from '../frame';
import { uploadMesh } from '../gpu-mesh';
import { raceSurfaceMaps, type SurfaceMaps } from './race-surface-maps';

/** A material with texture names by role (book 7.5: the textured client's maps for each surface). */
function textured(material: Material, textures: Record<string, string>, name = material.name): Material {
  return { ...material, name, textures };
}

/**
 * The race's draw items as chapter 7 draws them (book 7.5, client 7.0): each surface's material names its
 * maps (`baseColor`, `normal`, `emissive`; chapter 9's `relief`), and the buildings are split into their walls by façade
 * (building i takes façade i mod 3, as the book's client does) and their roofs, @nvmc/scene's
 * `buildingSurfaces`. Lives with the textured lit pass, out of the start bundle.
 */
export function texturedRaceItems(context: GLContext, race: Race, items: readonly DrawItem[]): DrawItem[] {
  const maps = raceSurfaceMaps(race);
  return items.flatMap((item): DrawItem[] => {
    const name = item.mesh.name;
    if (name === 'buildings') return texturedBuildings(context, race, item, maps);
    const textures = maps[name];
    return textures ? [{ ...item, material: textured(item.material, textures) }] : [item];
  });
}

function texturedBuildings(
  context: GLContext,
  race: Race,
  buildings: DrawItem,
  maps: Record<string, SurfaceMaps>,
): DrawItem[] {
  const surfaces = buildingSurfaces(race);
  const part = (name: string, mesh: Mesh): DrawItem => ({
    ...buildings,
    mesh: uploadMesh(context, name, mesh),
    material: textured(buildings.material, maps[name] ?? {}, name),
    localBounds: meshBox(mesh),
  });
  const parts = surfaces.facades.map((mesh, k) => part(`buildings.facade${k}`, mesh));
  parts.push(part('buildings.roofs', surfaces.roofs));
  return parts.filter((p) => p.mesh.triangleIndexCount > 0);
}
