import { describe, expect, it } from 'vitest';
import { framePassNames } from '../../../src/render/frame-plan';
import { presetSettings } from '../../../src/settings/presets';

describe("chapter 10's post-processing in the frame plan", () => {
  it('runs between the lit scene and tone mapping, in order, only what the settings switch on', () => {
    // Chapter 10 is cumulative: chapter 8's shadow map, chapter 7's textures and sky, chapter 9's trees,
    // flares and speedometer, with its own post-processing between the lit scene and tone mapping.
    expect(framePassNames(presetSettings('10'), 'photographer')).toEqual([
      'shadowMap',
      'litTextured',
      'billboardTrees',
      'sky',
      'particles',
      'depthOfFieldX',
      'depthOfFieldY',
      'unsharpX',
      'unsharpY',
      'unsharp',
      'toneMap',
      'lensFlare',
      'speedometer',
    ]);
    const all = { ...presetSettings('10'), blur: 'box' as const };
    expect(framePassNames(all, 'chase').slice(3, 9)).toEqual([
      'sky',
      'particles',
      'depthOfFieldX',
      'depthOfFieldY',
      'blurX',
      'blurY',
    ]);
    // The game has chapters 7–9 and none of chapter 10's post-processing (depth of field would blur the
    // chase view; the chapter 10 preset shows it with the photographer).
    expect(framePassNames(presetSettings('full'), 'chase')).toEqual([
      'shadowMap',
      'litTextured',
      'billboardTrees',
      'sky',
      'toneMap',
      'lensFlare',
      'speedometer',
    ]);
    // Chapter 6 has none of the later chapters' passes.
    expect(framePassNames(presetSettings('6'), 'chase')).toEqual(['lit', 'toneMap']);
  });
});
