import { describe, expect, it } from 'vitest';
import { framePassNames } from '../../../src/render/frame-plan';
import {
  ambientLocation,
  sceneBuffers,
  sceneClears,
  sceneTargetWith,
  unwrittenVelocity,
} from '../../../src/render/post/scene-buffers';
import { presetSettings } from '../../../src/settings/presets';

describe('SSAO in the frame plan (book chapter 10, screen-space AO)', () => {
  const base = { colors: ['rgba16f'] as const, depth: 'depth24-stencil8' as const };
  const plain = { ...presetSettings('10'), particles: false };

  it('adds the normal and the ambient share to the scene target, after the velocity when there is one', () => {
    const ssao = { ...plain, ssao: true };
    const buffers = sceneBuffers(ssao);
    expect(sceneTargetWith(base, buffers).colors).toEqual(['rgba16f', 'rgba16f', 'rgba16f']);
    expect(ambientLocation(buffers)).toBe(2);
    expect(sceneClears(buffers)).toEqual([undefined, [0, 0, 0, 0], [0, 0, 0, 0]]);
    const moving = sceneBuffers({ ...ssao, motionBlur: true });
    expect(sceneTargetWith(base, moving).colors).toEqual(['rgba16f', 'rgba16f', 'rg16f', 'rgba16f']);
    expect(ambientLocation(moving)).toBe(3);
    expect(sceneClears(moving)).toEqual([
      undefined,
      [0, 0, 0, 0],
      [unwrittenVelocity, 0, 0, 0],
      [0, 0, 0, 0],
    ]);
    expect(sceneTargetWith(base, sceneBuffers(plain)).colors).toEqual(['rgba16f']);
  });

  it('runs the horizon, its two blurs and the apply step first among the post steps', () => {
    const names = framePassNames({ ...plain, ssao: true, particles: true, bloom: true }, 'photographer');
    const at = (name: string) => names.indexOf(name as never);
    expect(at('ssao')).toBeGreaterThan(at('litTextured'));
    expect([at('ssao'), at('ssaoBlurX'), at('ssaoBlurY'), at('ssaoApply')]).toEqual([
      at('ssao'),
      at('ssao') + 1,
      at('ssao') + 2,
      at('ssao') + 3,
    ]);
    expect(at('ssaoApply')).toBeLessThan(at('particles'));
    expect(at('ssaoApply')).toBeLessThan(at('bloom'));
    expect(framePassNames(plain, 'photographer')).not.toContain('ssao');
  });
});
