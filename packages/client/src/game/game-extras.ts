import type { ClientApp } from '../app';
import { installSound } from '../audio/sound';
import type { UiState } from '../client-state';
import { installGhosts } from '../ghost/ghosts';
import type { Session } from '../session/session';

/** What the game's extras are given by main.ts: the session shown now and the app. */
export interface GameHost {
  /** The session the frame shows now (Race again, a race file or a server replace it). */
  session(): Session;
  app: ClientApp;
}

export interface GameExtras {
  /** Their part of `state().ui`. */
  ui(): Partial<UiState>;
}

/** The page's localStorage, or null where the browser refuses it. */
function pageStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/**
 * The parts of the game (issue 18) that are not needed to draw the first frame, in one chunk that
 * main.ts loads after it, so the start bundle does not carry them: the sound (audio/sound.ts) and the
 * ghost laps (ghost/ghosts.ts).
 */
export function installGameExtras(host: GameHost): GameExtras {
  const storage = pageStorage();
  // The start screen (ui/start-screen.ts) gets the volume and mute, and the ghost's switch and files.
  const startScreen = document.getElementById('nvmc-start');
  // Both follow the race once every animation frame, in the app's frame callback.
  const everyFrame = (callback: () => void) => host.app.onEveryFrame(callback);
  const sound = installSound({
    window,
    storage,
    session: host.session,
    controlsParent: startScreen,
    everyFrame,
  });
  const ghosts = installGhosts({
    window,
    storage,
    session: host.session,
    showGhost: (pose) => host.app.setGhost(pose),
    controlsParent: startScreen,
    everyFrame,
  });
  return { ui: () => ({ ...sound.ui(), ...ghosts.ui() }) };
}
