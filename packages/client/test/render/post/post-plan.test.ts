import { describe, expect, it } from 'vitest';
import { framePassNames } from '../../../src/render/frame-plan';
import { presetSettings } from '../../../src/settings/presets';

describe("chapter 10's post-processing in the frame plan", () => {
  it('runs between the lit scene and tone mapping, in order, only what the settings switch on', () => {
    expect(framePassNames(presetSettings('10'), 'photographer')).toEqual([
      'lit',
      'particles',
      'depthOfFieldX',
      'depthOfFieldY',
      'unsharpX',
      'unsharpY',
      'unsharp',
      'toneMap',
    ]);
    const all = { ...presetSettings('10'), blur: 'box' as const };
    expect(framePassNames(all, 'chase').slice(0, 6)).toEqual([
      'lit',
      'particles',
      'depthOfFieldX',
      'depthOfFieldY',
      'blurX',
      'blurY',
    ]);
    // The full preset is chapter 6's frame: no post-processing until it is wired there.
    expect(framePassNames(presetSettings('full'), 'chase')).toEqual(['lit', 'toneMap']);
  });
});
