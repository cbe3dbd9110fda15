import { encodeReplay, formatRaceTime, loadPhysics, type Race, type Replay, raceContentId } from '@nvmc/core';
import type { ReplayState } from '../client-state';
import type { Session } from '../session/session';
import { fetchReplay, readReplayBytes } from './read-replay-file';
import { ReplaySession, replaySpeeds } from './replay-session';

/** What the replay viewer needs of the page (main.ts gives it). */
export interface ReplayHost {
  /** Where the viewer's bar goes. */
  parent: HTMLElement;
  /** The session shown now: a replay of its race needs no download. */
  session(): Session;
  /** Fetches and reads a shipped race, `races/<name>.json`. */
  loadRace(name: string): Promise<Race>;
  /** Puts the replay's session in front of the player (the app draws it from the next frame on). */
  show(session: Session): Promise<void>;
  /** A replay refused: the message names the file and what is wrong in it (shown on the start screen). */
  problem(message: string): void;
  /** Close: back to the start of the game. */
  close(): void;
  log(message: string): void;
}

/** The viewer's own few styles: the bar along the bottom of the page (kept out of the start bundle's CSS). */
const styles = `
#nvmc-replay { position: fixed; left: 50%; bottom: 0.5rem; transform: translateX(-50%); z-index: 25;
  display: flex; flex-wrap: wrap; align-items: center; gap: 0.4rem; max-width: calc(100vw - 1rem);
  padding: 0.3rem 0.6rem; border: 1px solid #4fc3f7; border-radius: 6px; background: rgb(17 20 24 / 0.9);
  color: #e0e0e0; font: 12px system-ui, sans-serif; }
#nvmc-replay[hidden] { display: none; }
#nvmc-replay input[type='range'] { width: 14rem; }
#nvmc-replay .replay-clock { font-variant-numeric: tabular-nums; min-width: 8rem; }
#nvmc-replay .replay-warning { flex-basis: 100%; color: #ffb74d; }
#nvmc-replay .replay-warning[hidden] { display: none; }
`;

/**
 * The replay viewer (issue 18 item 5): a recorded race from a file or an address played again in the
 * app, every camera available (they follow the car picked), with Play/Pause, a seek bar over the whole
 * race, speeds ×¼ to ×4, the car picker and Save replay. The race is re-simulated from its inputs
 * (core/replay/timeline.ts): seeking restores the nearest kept snapshot and steps from it.
 */
export class ReplayViewer {
  readonly element: HTMLElement;
  private session: ReplaySession | null = null;
  private readonly play: HTMLButtonElement;
  private readonly seekBar: HTMLInputElement;
  private readonly clock: HTMLElement;
  private readonly speed: HTMLSelectElement;
  private readonly carPicker: HTMLSelectElement;
  private readonly picker: HTMLInputElement;
  private readonly warning: HTMLElement;
  private fileName = 'replay';

  constructor(private readonly host: ReplayHost) {
    const doc = host.parent.ownerDocument;
    if (!doc.getElementById('nvmc-replay-styles')) {
      const style = doc.createElement('style');
      style.id = 'nvmc-replay-styles';
      style.textContent = styles;
      doc.head.append(style);
    }
    this.element = doc.createElement('section');
    this.element.id = 'nvmc-replay';
    this.element.setAttribute('aria-label', 'Replay');
    this.element.hidden = true;
    const button = (label: string, action: string, onClick: () => void) => {
      const node = doc.createElement('button');
      node.type = 'button';
      node.textContent = label;
      node.dataset.action = action;
      node.addEventListener('click', onClick);
      return node;
    };
    this.play = button('Pause', 'replay-play', () => this.togglePlay());
    this.seekBar = doc.createElement('input');
    this.seekBar.type = 'range';
    this.seekBar.min = '0';
    this.seekBar.step = '1';
    this.seekBar.setAttribute('aria-label', 'Seek');
    this.seekBar.dataset.action = 'replay-seek';
    this.seekBar.addEventListener('input', () => this.session?.seekTick(Number(this.seekBar.value)));
    this.clock = doc.createElement('span');
    this.clock.className = 'replay-clock';
    this.speed = doc.createElement('select');
    this.speed.setAttribute('aria-label', 'Speed');
    this.speed.dataset.action = 'replay-speed';
    for (const value of replaySpeeds)
      this.speed.add(new Option(`×${value}`, String(value), value === 1, value === 1));
    this.speed.addEventListener('change', () => {
      if (this.session) this.session.speed = Number(this.speed.value);
    });
    this.carPicker = doc.createElement('select');
    this.carPicker.setAttribute('aria-label', 'Car');
    this.carPicker.dataset.action = 'replay-car';
    this.carPicker.addEventListener('change', () => this.session?.follow(Number(this.carPicker.value)));
    this.picker = doc.createElement('input');
    this.picker.type = 'file';
    this.picker.accept = '.nvrp,.replay,application/octet-stream';
    this.picker.hidden = true;
    this.picker.addEventListener('change', () => {
      const file = this.picker.files?.[0];
      if (file) void this.openFile(file);
      this.picker.value = '';
    });
    this.warning = doc.createElement('span');
    this.warning.className = 'replay-warning';
    this.warning.hidden = true;
    this.element.append(
      this.play,
      this.seekBar,
      this.clock,
      this.speed,
      this.carPicker,
      button('Save replay', 'replay-save', () => this.save()),
      button('Open…', 'replay-open', () => this.picker.click()),
      button('Close', 'replay-close', () => host.close()),
      this.picker,
      this.warning,
    );
    host.parent.append(this.element);
  }

  /** The file picker (the start screen's Open a replay… button). */
  pickFile(): void {
    this.picker.click();
  }

  /** A replay file picked or dropped: read, its race found, then played. */
  async openFile(file: File): Promise<boolean> {
    let replay: Replay;
    try {
      replay = readReplayBytes(new Uint8Array(await file.arrayBuffer()), file.name);
    } catch (error) {
      this.host.problem((error as Error).message);
      return false;
    }
    return this.watch(replay, file.name);
  }

  /** `?replay=<url>`: fetched relative to the page, then played. */
  async openUrl(url: string, base: string): Promise<boolean> {
    let replay: Replay;
    try {
      replay = await fetchReplay(url, base);
    } catch (error) {
      this.host.problem((error as Error).message);
      return false;
    }
    return this.watch(replay, url);
  }

  /** Plays a replay read already: on the race shown now if it is the replay's, else the shipped race it names. */
  async watch(replay: Replay, source: string): Promise<boolean> {
    let session: ReplaySession;
    try {
      const current = this.host.session().race;
      const race = raceContentId(current) === replay.raceId ? current : await this.raceOf(replay, source);
      await loadPhysics();
      session = new ReplaySession(race, replay);
    } catch (error) {
      this.host.problem((error as Error).message);
      return false;
    }
    await this.host.show(session);
    this.session = session;
    this.fileName = source.replace(/^.*[/\\]/, '').replace(/\.[^.]*$/, '') || 'replay';
    this.seekBar.max = String(session.ticks);
    this.speed.value = '1';
    this.carPicker.replaceChildren(
      ...replay.cars.map(
        (car) =>
          new Option(
            `${car.name || `car ${car.id}`}${car.bot ? ' (bot)' : ''}`,
            String(car.id),
            car.id === session.playerCarId,
            car.id === session.playerCarId,
          ),
      ),
    );
    this.element.hidden = false;
    this.host.log(
      `replay ${source}: race ${replay.raceName}, ${replay.cars.length} cars, ${formatRaceTime(replay.ticks)} (${replay.ticks} ticks)`,
    );
    return true;
  }

  /** The replay's race: the shipped race its name names, refused when its content is not the recorded one. */
  private async raceOf(replay: Replay, source: string): Promise<Race> {
    if (!/^[a-z0-9][a-z0-9_-]{0,63}$/.test(replay.raceName))
      throw new Error(`${source}: the replay's race "${replay.raceName}" is not a shipped race's name`);
    let race: Race;
    try {
      race = await this.host.loadRace(replay.raceName);
    } catch (error) {
      throw new Error(`${source}: the replay's race "${replay.raceName}": ${(error as Error).message}`);
    }
    if (raceContentId(race) !== replay.raceId)
      throw new Error(
        `${source}: recorded on another version of race "${replay.raceName}" (content ${replay.raceId}, the shipped race is ${raceContentId(race)})`,
      );
    return race;
  }

  /** Once a frame (main.ts's screens): the bar follows the session's clock; hidden when another session shows. */
  update(shown: Session): void {
    // Told every frame: each node is written only when what it shows changed (reading these back
    // costs no layout; writing them, even the same value, restyles the page).
    if (!this.session || shown !== this.session) {
      if (!this.element.hidden) this.element.hidden = true;
      return;
    }
    if (this.element.hidden) this.element.hidden = false;
    const session = this.session;
    const tick = String(session.tick);
    if (this.seekBar.ownerDocument.activeElement !== this.seekBar && this.seekBar.value !== tick)
      this.seekBar.value = tick;
    writeText(this.clock, `${formatRaceTime(session.tick)} / ${formatRaceTime(session.ticks)}`);
    const mismatch = session.timeline.mismatch;
    if (this.warning.hidden !== (mismatch === null)) this.warning.hidden = mismatch === null;
    if (mismatch)
      writeText(
        this.warning,
        `differs from the recording from ${formatRaceTime(mismatch.tick)} (tick ${mismatch.tick}): recorded by another JavaScript engine, whose maths differs in the last bits`,
      );
    writeText(this.play, session.paused ? 'Play' : 'Pause');
  }

  /** `state().ui.replay`: null unless a replay is shown. */
  state(shown: Session): ReplayState | null {
    const session = this.session;
    if (!session || shown !== session) return null;
    return {
      tick: session.tick,
      ticks: session.ticks,
      speed: session.speed,
      paused: session.paused,
      following: session.playerCarId,
      hash: session.timeline.world.hash(),
      recordedHash: session.timeline.recordedHash(session.tick),
      mismatchTick: session.timeline.mismatch?.tick ?? null,
    };
  }

  private togglePlay(): void {
    const session = this.session;
    if (!session) return;
    // Play at the end starts the race again from the grid.
    if (session.paused && session.tick >= session.ticks) session.seekTick(0);
    session.setPaused(!session.paused);
  }

  /** Save replay: the compact file `nvmc replay --verify` accepts. */
  private save(): void {
    if (!this.session) return;
    const bytes = encodeReplay(this.session.replay);
    const url = URL.createObjectURL(new Blob([bytes as BlobPart], { type: 'application/octet-stream' }));
    const link = this.element.ownerDocument.createElement('a');
    link.href = url;
    link.download = `${this.fileName}.nvrp`;
    link.click();
    // The download has started from the click; the address is freed a while later, not at once (some browsers still read it).
    setTimeout(() => URL.revokeObjectURL(url), 60_000);
  }
}

/** Sets a node's text unless it shows that text already. */
function writeText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}
