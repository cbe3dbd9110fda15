import type { UiState } from '../client-state';
import type { Session } from '../session/session';
import { isClientKey } from '../ui/hotkeys';
import { RaceAudio } from './race-audio';
import { readSoundSettings, rememberSoundSettings, type SoundSettings } from './sound-settings';

/** Mutes and unmutes the sound. */
export const muteKey = 'KeyM';

/** `state().ui.audio`: no context yet (before the first key or click), suspended (muted), or running. */
export type AudioStatus = 'off' | 'suspended' | 'running';

export interface SoundHost {
  window: Window;
  storage: Storage | null;
  /** The session the frame shows now (it changes with Race again, a race file, a server). */
  session(): Session;
  /** Where the volume slider and the mute box go (the start screen), or null for none. */
  controlsParent: HTMLElement | null;
  /** Calls `callback` once every animation frame, after the app's frame (the app's `onEveryFrame`). */
  everyFrame(callback: () => void): void;
}

export interface Sound {
  /** What `state().ui` reports of the sound. */
  ui(): Pick<UiState, 'audio' | 'sound'>;
}

/**
 * The game's sound (issue 18, item 6), a chunk of its own loaded after the first frame (main.ts). The
 * browser lets a page make sound only after a user gesture, so the AudioContext is made on the first key
 * press or click; from then on the race's graph (audio/race-audio.ts) follows the session every
 * animation frame. M mutes (the context is suspended: no audio work at all while muted); the start
 * screen gets a volume slider and a mute box. Both are remembered (audio/sound-settings.ts).
 */
export function installSound(host: SoundHost): Sound {
  const { window: page, storage } = host;
  const settings = readSoundSettings(storage);
  let context: AudioContext | null = null;
  let audio: RaceAudio | null = null;
  let shownSession: Session | null = null;
  const controls = host.controlsParent ? soundControls(host.controlsParent, settings, apply) : null;

  function apply(next: SoundSettings): void {
    settings.volume = next.volume;
    settings.muted = next.muted;
    rememberSoundSettings(storage, settings);
    controls?.show(settings);
    audio?.setVolume(settings.volume);
    if (!context) return;
    if (settings.muted) void context.suspend();
    else void context.resume();
  }

  const frame = () => {
    const session = host.session();
    if (audio && context) {
      // A new session (Race again, another race) brings other cars: the old ones' engines go.
      if (session !== shownSession) {
        audio.dispose();
        audio = new RaceAudio(context, settings.volume);
        shownSession = session;
      }
      if (!settings.muted)
        audio.update({
          cars: session.cars(),
          playerCarId: session.playerCarId,
          status: session.raceStatus(),
        });
    }
  };

  const gesture = () => {
    page.removeEventListener('keydown', gesture, true);
    page.removeEventListener('pointerdown', gesture, true);
    context = new AudioContext();
    audio = new RaceAudio(context, settings.volume);
    shownSession = host.session();
    if (settings.muted) void context.suspend();
    else void context.resume();
    host.everyFrame(frame);
  };
  page.addEventListener('keydown', gesture, true);
  page.addEventListener('pointerdown', gesture, true);
  page.addEventListener('keydown', (event) => {
    if (event.code === muteKey && isClientKey(event)) apply({ ...settings, muted: !settings.muted });
  });

  return {
    ui: () => ({
      audio: !context ? 'off' : context.state === 'running' ? 'running' : 'suspended',
      sound: audio ? { ...audio.figures(), ...settings } : null,
    }),
  };
}

/** The start screen's sound row: a volume slider (0–100) and a mute box, both calling `change`. */
function soundControls(
  parent: HTMLElement,
  initial: SoundSettings,
  change: (next: SoundSettings) => void,
): { show(settings: SoundSettings): void } {
  const doc = parent.ownerDocument;
  const row = doc.createElement('label');
  row.className = 'start-sound';
  row.textContent = 'Sound';
  const volume = doc.createElement('input');
  volume.type = 'range';
  volume.min = '0';
  volume.max = '100';
  volume.dataset.control = 'volume';
  const mute = doc.createElement('input');
  mute.type = 'checkbox';
  mute.dataset.control = 'mute';
  mute.title = 'Mute (M)';
  const muteLabel = doc.createElement('span');
  muteLabel.textContent = 'mute (M)';
  row.append(volume, mute, muteLabel);
  // Inside the start screen's form, above its buttons.
  const form = parent.querySelector('form') ?? parent;
  form.insertBefore(row, form.querySelector('.nvmc-screen-buttons'));
  const read = (): SoundSettings => ({ volume: Number(volume.value) / 100, muted: mute.checked });
  volume.addEventListener('input', () => change(read()));
  mute.addEventListener('change', () => change(read()));
  const show = (settings: SoundSettings) => {
    volume.value = String(Math.round(settings.volume * 100));
    mute.checked = settings.muted;
  };
  show(initial);
  return { show };
}
