import type { Material } from '@nvmc/scene';
import type { Settings } from '../../settings/settings';
import { isPaint } from '../car-paint';
import type { DrawItem } from '../frame';

/**
 * The material classes that may each run their own reflection model (book chapter 6: every material its
 * model; issue 12's per-class `brdf`): the cars' paint, the road (track, curbs, ground), the buildings
 * (and the tunnels' walls); everything else follows `brdf`.
 */
export type MaterialClass = 'paint' | 'road' | 'buildings' | 'other';

const roadMaterials = new Set(['ground', 'track', 'curbs']);
const buildingMaterials = new Set(['buildings', 'tunnels']);

export function materialClass(
  item: Pick<DrawItem, 'group'> & { material: Pick<Material, 'name'> },
): MaterialClass {
  const name = item.material.name;
  if (item.group === 'cars') return isPaint(name) ? 'paint' : 'other';
  if (roadMaterials.has(name)) return 'road';
  if (buildingMaterials.has(name)) return 'buildings';
  return 'other';
}

const classSetting = { paint: 'brdfPaint', road: 'brdfRoad', buildings: 'brdfBuildings' } as const;

/**
 * The model an item is lit with: the material's own (the lab's samples), else its class's setting
 * unless that says `same`, else `brdf`.
 */
export function brdfOfItem(
  item: Pick<DrawItem, 'group'> & { material: Pick<Material, 'name' | 'brdf'> },
  settings: Pick<Settings, 'brdf' | 'brdfPaint' | 'brdfRoad' | 'brdfBuildings'>,
): Settings['brdf'] {
  if (item.material.brdf) return item.material.brdf;
  const kind = materialClass(item);
  if (kind === 'other') return settings.brdf;
  const chosen = settings[classSetting[kind]];
  return chosen === 'same' ? settings.brdf : chosen;
}
