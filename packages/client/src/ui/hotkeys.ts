/**
 * The client's own keys (not the car's, not the cameras'): H, I, P, and Esc or the Pause key. Space
 * is the car's handbrake (input/keyboard.ts), so it does not pause. C, the chapter card, is the
 * card's own (chapter-card.ts).
 */
export type HotkeyAction = 'toggleHud' | 'cycleInspector' | 'screenshot' | 'togglePause';

/** Shows and hides the log panel (the `logPanel` setting; main.ts applies it like any setting). */
export const logPanelKey = 'Backquote';

/** Turns the autopilot (the core's bot at the wheel of the player's car) on and off; main.ts handles it. */
export const autopilotKey = 'KeyO';

/** Opens and closes the photo mode (the frozen frame path-traced, photo/photo-mode.ts); main.ts handles it. */
export const photoKey = 'KeyK';

/** `KeyboardEvent.code` per action: physical keys, the same place on every layout. */
export const hotkeyBindings: Readonly<Record<string, HotkeyAction>> = {
  KeyH: 'toggleHud',
  KeyI: 'cycleInspector',
  KeyP: 'screenshot',
  Escape: 'togglePause',
  Pause: 'togglePause',
};

/** The action of a key press, or null: none bound, a modifier held (browser shortcuts), or auto-repeat. */
export function hotkeyAction(
  event: Pick<KeyboardEvent, 'code' | 'repeat' | 'ctrlKey' | 'metaKey' | 'altKey'>,
): HotkeyAction | null {
  if (event.repeat || event.ctrlKey || event.metaKey || event.altKey) return null;
  return hotkeyBindings[event.code] ?? null;
}

/** True when the key goes to a text field (the settings panel's number boxes), not the game. */
function typingIn(target: EventTarget | null): boolean {
  const element = target as { tagName?: string; isContentEditable?: boolean } | null;
  if (!element || typeof element.tagName !== 'string') return false;
  return (
    element.tagName === 'INPUT' ||
    element.tagName === 'TEXTAREA' ||
    element.tagName === 'SELECT' ||
    element.isContentEditable === true
  );
}

/** True when a key press is for the client's own keys: not typed into a field, not a browser shortcut. */
export function isClientKey(event: KeyboardEvent): boolean {
  return !typingIn(event.target) && !event.repeat && !event.ctrlKey && !event.metaKey && !event.altKey;
}

/** Listens for the hotkeys on a target (the window) and calls `onAction`; returns the detach function. */
export function listenForHotkeys(target: EventTarget, onAction: (action: HotkeyAction) => void): () => void {
  const down = (event: Event) => {
    const key = event as KeyboardEvent;
    if (typingIn(key.target)) return;
    const action = hotkeyAction(key);
    if (!action) return;
    key.preventDefault();
    onAction(action);
  };
  target.addEventListener('keydown', down);
  return () => target.removeEventListener('keydown', down);
}
