import type { Race } from '@nvmc/core';
import { glassPanelMesh, glassPanelPlacement, type Material } from '@nvmc/scene';
import glassPanelUrl from '../../../../../assets/textures/glass-panel.png?url';
import type { GLContext } from '../../gl/context';
import { MipChainTexture } from '../../gl/mip-chain-texture';
import { meshBox } from '../car-hierarchy';
import type { DrawItem } from '../frame';
import { uploadMesh } from '../gpu-mesh';
import { decodePng } from '../texturing/race-textures';

/** The glass: a faint blue-grey tint where the picture leaves it clear (what `uOpacity` blends). */
const glass: Material = {
  name: 'glassPanel',
  baseColor: [0.55, 0.62, 0.66],
  baseColorSpace: 'srgb',
  roughness: 0.1,
  metalness: 0,
  specular: 0.5,
  emission: [0, 0, 0],
  textures: {},
  alphaMode: 'blend',
  opacity: 0.2,
};

/**
 * Exercise 8.6.2 #2's glass panel as a draw item (its own chunk, loaded with the `glassPanel` setting):
 * the 2 × 2 m quad @nvmc/scene places beside the race's first building, and its picture
 * (assets/textures/glass-panel.png, `npm run assets:glass-panel`, a packed mip chain) as the item's `coverage`: alpha 1
 * printed, alpha 0 clear glass. Null for a race without buildings.
 */
export async function glassPanelItem(context: GLContext, race: Race): Promise<DrawItem | null> {
  const placement = glassPanelPlacement(race);
  if (!placement) return null;
  const image = await decodePng('glass-panel', glassPanelUrl);
  // The file's first row is v = 0, the row GL reads first: uploaded as it is, its whole mip chain (the
  // lit pass's samplers filter with mip levels in chapter 7's frames).
  const coverage = new MipChainTexture(context, image, 'srgb', 'glass-panel');
  const mesh = glassPanelMesh(placement);
  return {
    mesh: uploadMesh(context, 'glassPanel', mesh),
    instances: [new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])],
    material: glass,
    edgeColor: [0.3, 0.34, 0.36],
    localBounds: meshBox(mesh),
    group: 'scenery',
    coverage,
  };
}
