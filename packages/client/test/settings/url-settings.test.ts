import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { presetSettings } from '../../src/settings/presets';
import { type Settings, settingNames, settingsSpec, specOf } from '../../src/settings/settings';
import { readSettings, settingsQuery, writeSettingsTo } from '../../src/settings/url-settings';

function read(query: string) {
  return readSettings(new URLSearchParams(query));
}

/** Arbitrary valid settings: any chapter, any value of every setting. */
const arbitrarySettings: fc.Arbitrary<Settings> = fc.record(
  Object.fromEntries(
    settingNames.map((name) => {
      const spec = specOf(name);
      if (spec.kind === 'boolean') return [name, fc.boolean()];
      if (spec.kind === 'number')
        return [
          name,
          fc
            .integer({ min: 0, max: Math.round((spec.max - spec.min) / spec.step) })
            .map((k) => spec.min + k * spec.step),
        ];
      return [name, fc.constantFrom(...spec.values)];
    }),
  ),
) as unknown as fc.Arbitrary<Settings>;

describe('settings in the URL', () => {
  it('no parameters give the full client', () => {
    expect(read('')).toEqual({ ok: true, settings: presetSettings('full') });
  });

  it('a chapter gives its preset, and parameters override it', () => {
    const result = read('?chapter=4&camera=observer&wireframe=0&fovDegrees=75.5&race=city');
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.settings).toEqual({
      ...presetSettings('4'),
      camera: 'observer',
      wireframe: false,
      fovDegrees: 75.5,
    });
  });

  it('round trips: writing then reading gives the same settings', () => {
    fc.assert(
      fc.property(arbitrarySettings, (settings) => {
        expect(read(settingsQuery(settings))).toEqual({ ok: true, settings });
      }),
      { numRuns: 300 },
    );
  });

  it('writes only what differs from the chapter preset, and keeps other parameters', () => {
    expect(settingsQuery(presetSettings('full'))).toBe('');
    expect(settingsQuery(presetSettings('5'))).toBe('chapter=5');
    const settings = { ...presetSettings('4'), camera: 'photographer', hud: false } as Settings;
    expect(settingsQuery(settings)).toBe('chapter=4&camera=photographer&hud=0');
    const params = new URLSearchParams('race=city&wireframe=0&seed=3');
    expect(writeSettingsTo(params, settings)).toBe('race=city&seed=3&chapter=4&camera=photographer&hud=0');
  });

  it('a bad value names the parameter and the allowed values, and nothing is applied', () => {
    expect(read('?chapter=7')).toEqual({
      ok: false,
      errors: ['settings: ?chapter="7" is not one of 2, 3, 4, 5, 6, 9, full'],
    });
    expect(read('?camera=observer&wireframe=maybe&fovDegrees=500&devicePixelRatioCap=1e3')).toEqual({
      ok: false,
      errors: [
        'settings: ?devicePixelRatioCap="1e3" is not a number in [0.5, 4]',
        'settings: ?wireframe="maybe" is not one of 1, true, on, 0, false, off',
        'settings: ?fovDegrees="500" is not a number in [20, 120]',
      ],
    });
    expect(read('?camera=chase&camera=top')).toEqual({
      ok: false,
      errors: ['settings: ?camera is given 2 times'],
    });
    expect(read('?inspector=normals').ok).toBe(false);
    for (const target of ['depth', 'stencil', 'color']) expect(read(`?inspector=${target}`).ok).toBe(true);
  });

  it('accepts the usual spellings of booleans', () => {
    for (const [text, value] of [
      ['1', true],
      ['on', true],
      ['true', true],
      ['0', false],
      ['off', false],
      ['false', false],
    ] as const) {
      const result = read(`?frameGraph=${text}`);
      expect(result.ok && result.settings.frameGraph).toBe(value);
    }
    expect(settingsSpec.frameGraph.default).toBe(false);
  });
});
