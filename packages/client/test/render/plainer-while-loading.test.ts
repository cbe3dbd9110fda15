import { describe, expect, it } from 'vitest';
import { framePassNames, type PassName, plainerWhileLoading } from '../../src/render/frame-plan';
import { presetSettings } from '../../src/settings/presets';

describe('the plain start-up frame while embellishing passes load', () => {
  const game = { ...presetSettings('full'), bloom: true, antialiasing: 'fxaa' as const, particles: true };

  it('goes without every embellishment that is not loaded, keeping the lit scene and its shadows', () => {
    const plain = plainerWhileLoading(game, () => false);
    expect(plain).toMatchObject({
      skybox: 'off',
      lensFlares: false,
      speedometer: 'off',
      bloom: false,
      antialiasing: 'off',
      particles: false,
      treeImpostors: 'mesh',
    });
    expect(framePassNames(plain, 'chase')).toEqual(['shadowMap', 'litTextured', 'toneMap']);
  });

  it('keeps what is loaded, and is the settings themselves once everything is', () => {
    const loaded = new Set<PassName>(['sky', 'speedometer']);
    const partly = plainerWhileLoading(game, (name) => loaded.has(name));
    expect(partly).toMatchObject({ skybox: 'procedural', speedometer: game.speedometer, lensFlares: false });
    expect(plainerWhileLoading(game, () => true)).toEqual(game);
  });

  it('draws the trees as meshes until every impostor pass of their mode is here', () => {
    const lod = { ...game, treeImpostors: 'lod' as const };
    expect(plainerWhileLoading(lod, (name) => name === 'billboardTrees').treeImpostors).toBe('mesh');
    expect(plainerWhileLoading(lod, (name) => name !== 'sky').treeImpostors).toBe('lod');
  });
});
