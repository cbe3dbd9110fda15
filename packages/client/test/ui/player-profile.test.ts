import { describe, expect, it } from 'vitest';
import { cleanName, defaultProfile, readProfile, rememberProfile } from '../../src/ui/player-profile';

function memoryStorage(): Storage {
  const items = new Map<string, string>();
  return {
    get length() {
      return items.size;
    },
    clear: () => items.clear(),
    getItem: (key) => items.get(key) ?? null,
    key: (index) => [...items.keys()][index] ?? null,
    removeItem: (key) => void items.delete(key),
    setItem: (key, value) => void items.set(key, String(value)),
  };
}

describe('the player profile', () => {
  it('is remembered from one visit to the next', () => {
    const storage = memoryStorage();
    expect(readProfile(storage)).toEqual(defaultProfile);
    rememberProfile(storage, { name: '  Ada  ', colour: '#12ab34' });
    expect(readProfile(storage)).toEqual({ name: 'Ada', colour: '#12ab34' });
  });

  it('falls back to the default for what no longer reads, and without storage', () => {
    const storage = memoryStorage();
    storage.setItem('nvmc.player', '{"name": 7, "colour": "red"}');
    expect(readProfile(storage)).toEqual(defaultProfile);
    storage.setItem('nvmc.player', 'not json');
    expect(readProfile(storage)).toEqual(defaultProfile);
    expect(readProfile(null)).toEqual(defaultProfile);
  });

  it('keeps names short and never empty', () => {
    expect(cleanName('   ')).toBe('You');
    expect(cleanName('x'.repeat(40))).toHaveLength(24);
  });
});
