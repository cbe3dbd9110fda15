import { type Settings, settingNames } from './settings';
import { readSettings, type SettingsResult, settingsQuery } from './url-settings';

/**
 * The settings the player last chose, remembered by the browser (`localStorage`) so the next visit
 * starts where they left off (issue 18, "a presentable default"). A URL that names any setting wins
 * outright: a shared link (`?chapter=4&wireframe=0`) shows exactly what it says, not the link mixed with
 * the visitor's own choices. Stored as the same query text the URL carries, so it is read with the same
 * checks; a stored value this version no longer accepts is dropped, with the reason, never an error.
 */

/** The key the settings are kept under. */
export const rememberedSettingsKey = 'nvmc:settings';

export type SettingsStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

export interface StartSettings {
  result: SettingsResult;
  /** Where they came from: the page's URL, or the browser's memory of the last visit. */
  source: 'url' | 'remembered';
  /** Why remembered settings were dropped (they no longer read), if they were. */
  dropped: string | null;
}

/** True when the query string names at least one setting (`chapter` included). */
export function namesSettings(params: URLSearchParams): boolean {
  return settingNames.some((name) => params.has(name));
}

/** The settings to start with: the URL's when it names any, else the remembered ones, else the defaults. */
export function startSettings(params: URLSearchParams, storage: SettingsStorage | null): StartSettings {
  const fromUrl = { result: readSettings(params), source: 'url', dropped: null } as const;
  if (namesSettings(params) || !storage) return fromUrl;
  let stored: string | null;
  try {
    stored = storage.getItem(rememberedSettingsKey);
  } catch {
    return fromUrl;
  }
  if (stored === null) return fromUrl;
  const remembered = readSettings(new URLSearchParams(stored));
  if (remembered.ok) return { result: remembered, source: 'remembered', dropped: null };
  try {
    storage.removeItem(rememberedSettingsKey);
  } catch {
    // A browser that refuses storage just keeps the old entry; it is dropped again next time.
  }
  return { ...fromUrl, dropped: remembered.errors.join('; ') };
}

/** Remembers these settings for the next visit (as the query text; the defaults as an empty one). */
export function rememberSettings(storage: SettingsStorage | null, settings: Settings): void {
  try {
    storage?.setItem(rememberedSettingsKey, settingsQuery(settings));
  } catch {
    // Storage full or refused (private browsing): the settings are simply not remembered.
  }
}
