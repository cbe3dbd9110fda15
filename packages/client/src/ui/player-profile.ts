/** The player's name and car colour, remembered by the browser (localStorage) from one visit to the next. */
export interface PlayerProfile {
  name: string;
  /** `#rrggbb`. */
  colour: string;
}

export const defaultProfile: Readonly<PlayerProfile> = { name: 'You', colour: '#ffd54f' };

const storageKey = 'nvmc.player';
const maxNameLength = 24;

/** A name fit for the standings: trimmed, at most 24 characters, never empty. */
export function cleanName(name: string): string {
  const trimmed = name.trim().slice(0, maxNameLength);
  return trimmed.length > 0 ? trimmed : defaultProfile.name;
}

/** The profile remembered in `storage`, or the default where there is none or it no longer reads. */
export function readProfile(storage: Storage | null): PlayerProfile {
  let text: string | null = null;
  try {
    text = storage?.getItem(storageKey) ?? null;
  } catch {
    return { ...defaultProfile };
  }
  if (!text) return { ...defaultProfile };
  try {
    const value = JSON.parse(text) as Partial<PlayerProfile>;
    return {
      name: typeof value.name === 'string' ? cleanName(value.name) : defaultProfile.name,
      colour:
        typeof value.colour === 'string' && /^#[0-9a-f]{6}$/i.test(value.colour)
          ? value.colour
          : defaultProfile.colour,
    };
  } catch {
    return { ...defaultProfile };
  }
}

/**
 * The car colour the player picked on the start screen, or null while they never did: their car then
 * wears the model's own paint (the pictures of the chapters and the goldens are of that car).
 */
export function pickedColour(storage: Storage | null): string | null {
  try {
    if (!storage?.getItem(storageKey)) return null;
  } catch {
    return null;
  }
  return readProfile(storage).colour;
}

/** Remembers the profile (a browser that refuses storage just forgets it). */
export function rememberProfile(storage: Storage | null, profile: PlayerProfile): void {
  try {
    storage?.setItem(storageKey, JSON.stringify({ name: cleanName(profile.name), colour: profile.colour }));
  } catch {
    // Private browsing or a full quota: the game works, it only forgets the name next time.
  }
}
