/**
 * The player's master volume and mute, remembered by the browser (`localStorage`) like the settings
 * (settings/remembered-settings.ts). A stored value that does not read is ignored, never an error.
 */

export const soundSettingsKey = 'nvmc:sound';

export interface SoundSettings {
  /** Master volume in [0, 1]. */
  volume: number;
  muted: boolean;
}

export const defaultSoundSettings: Readonly<SoundSettings> = { volume: 0.7, muted: false };

type SoundStorage = Pick<Storage, 'getItem' | 'setItem'>;

export function readSoundSettings(storage: SoundStorage | null): SoundSettings {
  let text: string | null = null;
  try {
    text = storage?.getItem(soundSettingsKey) ?? null;
  } catch {
    return { ...defaultSoundSettings };
  }
  if (text === null) return { ...defaultSoundSettings };
  try {
    const stored = JSON.parse(text) as Partial<SoundSettings>;
    const volume =
      typeof stored.volume === 'number' && stored.volume >= 0 && stored.volume <= 1
        ? stored.volume
        : defaultSoundSettings.volume;
    return { volume, muted: stored.muted === true };
  } catch {
    return { ...defaultSoundSettings };
  }
}

export function rememberSoundSettings(storage: SoundStorage | null, settings: SoundSettings): void {
  try {
    storage?.setItem(soundSettingsKey, JSON.stringify(settings));
  } catch {
    // A full or refused storage only loses the memory of the choice.
  }
}
