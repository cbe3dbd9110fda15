import { describe, expect, it } from 'vitest';
import {
  defaultSoundSettings,
  readSoundSettings,
  rememberSoundSettings,
  soundSettingsKey,
} from '../../src/audio/sound-settings';

function memoryStorage(): Pick<Storage, 'getItem' | 'setItem'> & { items: Map<string, string> } {
  const items = new Map<string, string>();
  return {
    items,
    getItem: (key) => items.get(key) ?? null,
    setItem: (key, value) => {
      items.set(key, value);
    },
  };
}

describe('the remembered volume and mute', () => {
  it('come back as they were left', () => {
    const storage = memoryStorage();
    expect(readSoundSettings(storage)).toEqual(defaultSoundSettings);
    rememberSoundSettings(storage, { volume: 0.25, muted: true });
    expect(readSoundSettings(storage)).toEqual({ volume: 0.25, muted: true });
  });

  it('fall back to the defaults for what does not read, and without storage', () => {
    const storage = memoryStorage();
    storage.items.set(soundSettingsKey, '{"volume": 7, "muted": "yes"}');
    expect(readSoundSettings(storage)).toEqual({ volume: defaultSoundSettings.volume, muted: false });
    storage.items.set(soundSettingsKey, 'not json');
    expect(readSoundSettings(storage)).toEqual(defaultSoundSettings);
    expect(readSoundSettings(null)).toEqual(defaultSoundSettings);
    const refusing = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('denied');
      },
    };
    expect(readSoundSettings(refusing)).toEqual(defaultSoundSettings);
    expect(() => rememberSoundSettings(refusing, { volume: 1, muted: false })).not.toThrow();
  });
});
