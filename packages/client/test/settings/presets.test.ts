import { describe, expect, it } from 'vitest';
import { presetProblems, presetSettings, presets } from '../../src/settings/presets';
import {
  chapters,
  type SettingName,
  settingNames,
  settingProblem,
  settingsShownIn,
  settingsSpec,
} from '../../src/settings/settings';

describe('chapter presets', () => {
  it('are all valid: every value of every preset is in its range or choices', () => {
    expect(presetProblems()).toEqual([]);
    for (const chapter of chapters) {
      const settings = presetSettings(chapter);
      expect(Object.keys(settings).sort()).toEqual([...settingNames].sort());
      expect(settings.chapter).toBe(chapter);
      for (const name of settingNames) expect(settingProblem(name, settings[name])).toBeNull();
    }
  });

  it('reproduce the book clients: 2 a triangle, 3 the race from above, 4 the chase camera, 5 the cockpit', () => {
    const two = presetSettings('2');
    expect(two.scene).toBe('triangle');
    expect(two.wireframe).toBe(false);
    const three = presetSettings('3');
    expect(three).toMatchObject({
      scene: 'race',
      camera: 'top',
      wireframe: true,
      carHierarchy: false,
      hud: false,
    });
    const four = presetSettings('4');
    expect(four).toMatchObject({
      camera: 'chase',
      carHierarchy: true,
      cockpit: false,
      frustumCulling: false,
    });
    const five = presetSettings('5');
    expect(five).toMatchObject({
      camera: 'driver',
      cockpit: true,
      frustumCulling: true,
      backFaceCulling: true,
    });
    const full = presetSettings('full');
    // The game is presentable: no triangle edges, no log panel; the chapters that teach with them keep them.
    expect(full).toMatchObject({ wireframe: false, logPanel: false });
    for (const chapter of ['3', '4', '5'] as const) expect(presetSettings(chapter).wireframe).toBe(true);
    for (const chapter of ['2', '3', '4', '5', '6'] as const)
      expect(presetSettings(chapter).logPanel).toBe(true);
    for (const name of settingNames) {
      if (name !== 'chapter') expect(full[name]).toBe(settingsSpec[name].default);
    }
    for (const chapter of chapters) expect(presets[chapter].bookClients.length).toBeGreaterThan(0);
  });

  it('later chapters only add switches to the panel', () => {
    let previous: SettingName[] = [];
    for (const chapter of chapters) {
      const shown = settingsShownIn(chapter);
      for (const name of previous) expect(shown).toContain(name);
      expect(shown.length).toBeGreaterThan(previous.length);
      previous = shown;
    }
    expect(settingsShownIn('full')).toEqual(settingNames);
    expect(settingsShownIn('2')).toEqual(['chapter', 'devicePixelRatioCap', 'logPanel']);
  });

  it('settingProblem names the setting and what it accepts', () => {
    expect(settingProblem('wireframe', 'yes')).toBe('wireframe: yes is not true or false');
    expect(settingProblem('fovDegrees', 200)).toBe('fovDegrees: 200 is not in [20, 120]');
    expect(settingProblem('camera', 'drone')).toBe(
      'camera: "drone" is not one of top, chase, photographer, observer, driver, front',
    );
  });
});
