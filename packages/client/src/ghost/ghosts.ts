import { carFrame, raceContentId } from '@nvmc/core';
import type { UiState } from '../client-state';
import type { Session } from '../session/session';
import { isClientKey } from '../ui/hotkeys';
import { type GhostLap, type GhostPose, ghostPoseAt, readGhostFile, writeGhostFile } from './ghost-lap';
import { bestGhost, ghostKey, keepIfBest } from './ghost-store';
import { LapRecorder } from './lap-recorder';

/** Shows and hides the ghost. */
export const ghostKeyCode = 'KeyG';

/** Where the ghost's on/off choice is remembered. */
const ghostShownKey = 'nvmc:ghost-shown';

export interface GhostHost {
  window: Window;
  storage: Storage | null;
  session(): Session;
  /**
   * Shows the ghost car at this pose in the 3D scene (the app's `setGhost`: a translucent car, blended
   * after the opaque, depth-tested, no shadow), or none.
   */
  showGhost(pose: GhostCarPose | null): void;
  /** Calls `callback` once every animation frame, after the app's frame (the app's `onEveryFrame`). */
  everyFrame(callback: () => void): void;
  /** Where the ghost's switch and its Export / Load buttons go (the start screen), or null. */
  controlsParent: HTMLElement | null;
}

/** The ghost as the car hierarchy places it: the book's car frame, wheels still. */
export interface GhostCarPose {
  frame: number[];
  steerAngle: number;
  wheelSpin: number;
}

/** The car frame of a ghost's pose, on the ground. */
export function ghostCarPose(pose: GhostPose): GhostCarPose {
  return { frame: Array.from(carFrame([pose.x, 0, pose.z], pose.yaw)), steerAngle: 0, wheelSpin: 0 };
}

export interface Ghosts {
  ui(): Pick<UiState, 'ghost'>;
}

/** What a session races against: the race's content id and the model its cars drive. */
interface SessionGhostKey {
  session: Session;
  raceId: string;
  raceName: string;
  carModel: string;
}

/**
 * Ghost laps (issue 18, item 4) in a local race: every lap of the player is recorded
 * (ghost/lap-recorder.ts) and the best per race and car model kept (ghost/ghost-store.ts); from then on
 * that lap is drawn as a translucent car in the 3D scene (`GhostHost.showGhost`) at the same time into the player's
 * lap. G and the start screen's box turn it off and on (remembered). Export saves the best lap as a
 * file; Load races a ghost file instead (kept for this tab: `sessionStorage`).
 */
export function installGhosts(host: GhostHost): Ghosts {
  const { window: page, storage } = host;
  let shown = readShown(storage);
  let current: SessionGhostKey | null = null;
  let recorder: LapRecorder | null = null;
  let ghost: { lap: GhostLap; source: 'best' | 'file' } | null = null;
  let pose: GhostPose | null = null;
  const loaded = (): Storage | null => {
    try {
      return page.sessionStorage;
    } catch {
      return null;
    }
  };
  const controls = host.controlsParent
    ? ghostControls(host.controlsParent, shown, {
        toggle: (on) => setShown(on),
        exportGhost: () => exportGhost(),
        loadGhost: (file) => void loadGhost(file),
      })
    : null;

  function setShown(on: boolean): void {
    shown = on;
    try {
      storage?.setItem(ghostShownKey, on ? '1' : '0');
    } catch {
      // Only the memory of the choice is lost.
    }
    controls?.showSwitch(on);
  }

  /** The ghost this session races: a loaded file for its race and model, else the stored best. */
  function ghostFor(key: SessionGhostKey): typeof ghost {
    const file = bestGhost(loaded(), key.raceId, key.carModel);
    if (file) return { lap: file, source: 'file' };
    const best = bestGhost(storage, key.raceId, key.carModel);
    return best ? { lap: best, source: 'best' } : null;
  }

  function exportGhost(): void {
    const lap = current ? bestGhost(storage, current.raceId, current.carModel) : null;
    if (!current || !lap) {
      controls?.say(`no lap of ${current?.raceName ?? 'this race'} recorded yet: race one first`);
      return;
    }
    const link = page.document.createElement('a');
    link.href = URL.createObjectURL(new Blob([writeGhostFile(lap)], { type: 'application/json' }));
    link.download = `nvmc-ghost-${lap.raceName}-${lap.carModel}.json`;
    link.click();
    URL.revokeObjectURL(link.href);
    controls?.say(`exported your best lap of ${lap.raceName} (${lapSeconds(lap.lapTicks)})`);
  }

  async function loadGhost(file: File): Promise<void> {
    let lap: GhostLap;
    try {
      lap = readGhostFile(await file.text(), file.name);
    } catch (error) {
      controls?.say((error as Error).message);
      return;
    }
    try {
      loaded()?.setItem(ghostKey(lap.raceId, lap.carModel), writeGhostFile(lap));
    } catch {
      // Too big for this tab's storage: it still races in this session below.
    }
    if (current && current.raceId === lap.raceId && current.carModel === lap.carModel)
      ghost = { lap, source: 'file' };
    controls?.say(
      `ghost of ${lap.raceName} (${lap.carModel}, ${lapSeconds(lap.lapTicks)}) loaded: race ${lap.raceName} with the ${lap.carModel} model to meet it`,
    );
  }

  const frame = () => {
    const session = host.session();
    if (current?.session !== session) {
      const carModel = 'carModel' in session ? String(session.carModel) : null;
      // Ghosts are local races' only: a server's room has its own clock and cars.
      current =
        session.kind === 'local' && carModel
          ? { session, raceId: raceContentId(session.race), raceName: session.race.id, carModel }
          : null;
      recorder = current ? new LapRecorder(current) : null;
      ghost = current ? ghostFor(current) : null;
    }
    pose = null;
    if (current && recorder) {
      const car = session.playerCar;
      const lap = recorder.sample(car, session.tick);
      // The start screen's race behind it is the attract mode (a bot at the wheel): not the player's lap.
      const attract = host.controlsParent !== null && !host.controlsParent.hidden;
      if (lap && !attract && keepIfBest(storage, lap) && ghost?.source !== 'file')
        ghost = { lap, source: 'best' };
      if (ghost && car.finishTick < 0 && !car.dnf)
        pose = ghostPoseAt(ghost.lap, session.tick - car.lapStartTick);
      host.showGhost(shown && pose ? ghostCarPose(pose) : null);
    } else host.showGhost(null);
  };
  host.everyFrame(frame);
  page.addEventListener('keydown', (event) => {
    if (event.code === ghostKeyCode && isClientKey(event)) setShown(!shown);
  });

  return {
    ui: () => ({
      ghost: {
        shown,
        lapTicks: ghost?.lap.lapTicks ?? null,
        source: ghost?.source ?? null,
        pose: shown && pose ? { ...pose } : null,
      },
    }),
  };
}

/** A lap time for the ghost's messages, seconds. */
function lapSeconds(ticks: number): string {
  return `${(ticks / 60).toFixed(3)} s`;
}

function readShown(storage: Storage | null): boolean {
  try {
    return storage?.getItem(ghostShownKey) !== '0';
  } catch {
    return true;
  }
}

interface GhostControlActions {
  toggle(on: boolean): void;
  exportGhost(): void;
  loadGhost(file: File): void;
}

/** The start screen's ghost row: a show box (G), Export ghost, Load ghost…, and a line for messages. */
function ghostControls(
  parent: HTMLElement,
  shown: boolean,
  actions: GhostControlActions,
): { showSwitch(on: boolean): void; say(text: string): void } {
  const doc = parent.ownerDocument;
  const row = doc.createElement('div');
  row.className = 'start-ghost';
  const label = doc.createElement('label');
  const box = doc.createElement('input');
  box.type = 'checkbox';
  box.checked = shown;
  box.dataset.control = 'ghost';
  label.append(box, ' ghost of your best lap (G)');
  box.addEventListener('change', () => actions.toggle(box.checked));
  const button = (text: string, action: string) => {
    const node = doc.createElement('button');
    node.type = 'button';
    node.textContent = text;
    node.dataset.action = action;
    return node;
  };
  const exportButton = button('Export ghost', 'export-ghost');
  exportButton.addEventListener('click', () => actions.exportGhost());
  const picker = doc.createElement('input');
  picker.type = 'file';
  picker.accept = '.json';
  picker.hidden = true;
  picker.dataset.control = 'ghost-file';
  picker.addEventListener('change', () => {
    const file = picker.files?.[0];
    if (file) actions.loadGhost(file);
    picker.value = '';
  });
  const loadButton = button('Load ghost…', 'load-ghost');
  loadButton.addEventListener('click', () => picker.click());
  const message = doc.createElement('p');
  message.className = 'start-ghost-message';
  message.hidden = true;
  row.append(label, exportButton, loadButton, picker, message);
  const form = parent.querySelector('form') ?? parent;
  form.insertBefore(row, form.querySelector('.nvmc-screen-buttons'));
  return {
    showSwitch: (on) => {
      box.checked = on;
    },
    say: (text) => {
      message.textContent = text;
      message.hidden = false;
    },
  };
}
