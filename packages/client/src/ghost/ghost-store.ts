import { type GhostLap, readGhostFile, writeGhostFile } from './ghost-lap';

/**
 * The best ghost lap per race and car model, in `localStorage` (one key each): a new lap replaces the
 * stored one only when it is faster. A stored ghost that no longer reads is treated as none.
 */

type GhostStorage = Pick<Storage, 'getItem' | 'setItem'>;

/** The key of a race's (content id) best lap with a car model. */
export function ghostKey(raceId: string, carModel: string): string {
  return `nvmc:ghost:${raceId}:${carModel}`;
}

/** The stored best lap of this race and model, or null. */
export function bestGhost(storage: GhostStorage | null, raceId: string, carModel: string): GhostLap | null {
  try {
    const text = storage?.getItem(ghostKey(raceId, carModel)) ?? null;
    return text === null ? null : readGhostFile(text, 'localStorage');
  } catch {
    return null;
  }
}

/** Keeps `lap` if it beats the stored best of its race and model; true when it was kept. */
export function keepIfBest(storage: GhostStorage | null, lap: GhostLap): boolean {
  const best = bestGhost(storage, lap.raceId, lap.carModel);
  if (best && best.lapTicks <= lap.lapTicks) return false;
  try {
    storage?.setItem(ghostKey(lap.raceId, lap.carModel), writeGhostFile(lap));
  } catch {
    // A full or refused storage: the ghost lives for this page only.
    return false;
  }
  return storage !== null;
}
