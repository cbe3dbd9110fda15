import { describe, expect, it } from 'vitest';
import { presetSettings } from '../../src/settings/presets';
import {
  rememberedSettingsKey,
  rememberSettings,
  type SettingsStorage,
  startSettings,
} from '../../src/settings/remembered-settings';

/** A browser's localStorage as a map (the client keeps strings under keys). */
function memoryStorage(): SettingsStorage & { entries: Map<string, string> } {
  const entries = new Map<string, string>();
  return {
    entries,
    getItem: (key) => entries.get(key) ?? null,
    setItem: (key, value) => void entries.set(key, value),
    removeItem: (key) => void entries.delete(key),
  };
}

const query = (text: string) => new URLSearchParams(text);

describe('settings remembered between visits (localStorage), the URL winning', () => {
  it('starts from what the player left when the URL names no setting', () => {
    const storage = memoryStorage();
    rememberSettings(storage, { ...presetSettings('4'), wireframe: false, camera: 'observer' });
    expect(storage.entries.get(rememberedSettingsKey)).toBe('chapter=4&wireframe=0&camera=observer');
    // Other parameters (the race, the seed) are not settings: the memory still applies.
    const start = startSettings(query('race=city&seed=3'), storage);
    expect(start.source).toBe('remembered');
    expect(start.result).toMatchObject({
      ok: true,
      settings: { chapter: '4', wireframe: false, camera: 'observer' },
    });
  });

  it('takes a URL naming any setting as it is, without the remembered ones mixed in', () => {
    const storage = memoryStorage();
    rememberSettings(storage, { ...presetSettings('4'), wireframe: false, camera: 'observer' });
    const start = startSettings(query('chapter=3'), storage);
    expect(start.source).toBe('url');
    expect(start.result).toEqual({ ok: true, settings: presetSettings('3') });
    // Even a URL naming one switch only: the rest are its preset's, not the remembered chapter 4.
    expect(startSettings(query('hud=0'), storage).result).toEqual({
      ok: true,
      settings: { ...presetSettings('full'), hud: false },
    });
  });

  it('has the defaults with nothing remembered or no storage, and drops remembered settings that no longer read', () => {
    expect(startSettings(query(''), memoryStorage()).result).toEqual({
      ok: true,
      settings: presetSettings('full'),
    });
    expect(startSettings(query(''), null).source).toBe('url');
    const storage = memoryStorage();
    storage.setItem(rememberedSettingsKey, 'chapter=4&camera=nowhere');
    const start = startSettings(query(''), storage);
    expect(start).toMatchObject({ source: 'url', result: { ok: true, settings: presetSettings('full') } });
    expect(start.dropped).toContain('?camera="nowhere" is not one of');
    expect(storage.entries.has(rememberedSettingsKey)).toBe(false);
  });

  it('survives a browser that refuses storage', () => {
    const refusing: SettingsStorage = {
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('QuotaExceededError');
      },
      removeItem: () => {},
    };
    expect(() => rememberSettings(refusing, presetSettings('2'))).not.toThrow();
    expect(startSettings(query(''), refusing).result).toEqual({ ok: true, settings: presetSettings('full') });
  });
});
