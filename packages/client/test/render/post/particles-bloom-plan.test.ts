import { describe, expect, it } from 'vitest';
import { framePassNames } from '../../../src/render/frame-plan';
import { withComparison } from '../../../src/render/post/post-compare';
import { presetSettings } from '../../../src/settings/presets';

const chapter10 = presetSettings('10');

describe("chapter 10's particles, bloom, FXAA and split screen in the frame plan", () => {
  it('puts the particles first in the post chain, the bloom last before tone mapping, FXAA after the scene', () => {
    const names = framePassNames(
      { ...chapter10, depthOfField: true, bloom: true, antialiasing: 'fxaa', speedometer: 'analog' },
      'photographer',
    );
    const at = (name: string) => names.indexOf(name as never);
    expect(at('particles')).toBeGreaterThan(at('litTextured') === -1 ? at('lit') : at('litTextured'));
    expect(at('particles')).toBeLessThan(at('depthOfFieldX'));
    expect(at('bloom')).toBe(at('toneMap') - 1);
    expect(at('fxaa')).toBeGreaterThan(at('toneMap'));
    expect(at('fxaa')).toBe(at('speedometer') - 1);
  });

  it('leaves every pass out when its switch is off (the game, full, has none of them)', () => {
    const names = framePassNames(presetSettings('full'), 'chase');
    for (const name of ['particles', 'bloom', 'fxaa', 'postCompare']) expect(names).not.toContain(name);
    expect(framePassNames({ ...chapter10, particles: false }, 'chase')).not.toContain('particles');
  });

  it('splits the screen right after the effect compared, and only when it runs', () => {
    const list = ['particles', 'depthOfFieldX', 'depthOfFieldY', 'bloom'] as const;
    expect(withComparison([...list], { ...chapter10, postCompare: 'depthOfField' })).toEqual([
      'particles',
      'depthOfFieldX',
      'depthOfFieldY',
      'postCompare',
      'bloom',
    ]);
    expect(withComparison([...list], { ...chapter10, postCompare: 'bloom' }).at(-1)).toBe('postCompare');
    expect(withComparison([...list], { ...chapter10, postCompare: 'unsharp' })).toEqual([...list]);
    expect(withComparison([...list], { ...chapter10, postCompare: 'fxaa' })).toEqual([...list]);
    expect(framePassNames({ ...chapter10, bloom: true, postCompare: 'bloom' }, 'chase')).toContain(
      'postCompare',
    );
  });
});
