import {
  type CarState,
  countdownCall,
  formatRaceTime,
  lapFigures,
  type Race,
  type RaceStatus,
  SplitTimes,
} from '@nvmc/core';
import { HiddenWriter, TextWriter, TranslateWriter, textIn } from './dom-writes';
import { MinimapLayers } from './minimap-layers';

/** What the race HUD reads each frame. */
export interface RaceHudView {
  race: Race;
  status: RaceStatus;
  cars: readonly CarState[];
  playerCarId: number;
  /** The camera's view-projection of the last frame (column-major), for the names over the rivals. */
  viewProjection: ArrayLike<number> | null;
  /** The canvas's size on the page, CSS pixels. */
  canvasWidth: number;
  canvasHeight: number;
}

/** What the HUD shows now, for `state().ui`. */
export interface RaceHudState {
  countdown: string | null;
  minimap: boolean;
}

const minimapSize = 160;

/** A rival's name tag: what was last written to its node. */
interface NameTag {
  text: TextWriter;
  hidden: HiddenWriter;
  place: TranslateWriter;
  /** The frame (`RaceHud.frame`) it was last placed in. */
  placedIn: number;
}

/**
 * The player's race HUD, a DOM overlay over the canvas (apart from the developer HUD on H): the
 * 3-2-1-GO countdown, position, lap n/N, current, last and best lap times, the gap to the car ahead, a
 * wrong-way warning, a minimap of the track's centreline with every car, and names over the rivals.
 * Every figure comes from the race's ticks (core's race-figures), none from the wall clock. Updated
 * every animation frame, it writes to the DOM only what changed (ui/dom-writes.ts): most frames, the
 * lap clock's text, the name tags' transforms and the minimap's cars.
 */
export class RaceHud {
  readonly element: HTMLElement;
  private readonly countdownText: TextWriter;
  private readonly countdownHidden: HiddenWriter;
  private readonly position: TextWriter;
  private readonly laps: TextWriter;
  private readonly currentTime: TextWriter;
  private readonly lastTime: TextWriter;
  private readonly bestTime: TextWriter;
  private readonly gap: TextWriter;
  private readonly wrongWay: HiddenWriter;
  private readonly minimap: MinimapLayers;
  private readonly names: HTMLElement;
  private readonly nameTags = new Map<number, NameTag>();
  private readonly splits = new SplitTimes();
  /** Frames updated so far: tells which name tags were placed in this one. */
  private frame = 0;
  private shown: RaceHudState = { countdown: null, minimap: false };

  constructor(parent: HTMLElement) {
    const doc = parent.ownerDocument;
    const make = (tag: string, className: string, into: HTMLElement = this.element) => {
      const node = doc.createElement(tag);
      node.className = className;
      into.append(node);
      return node;
    };
    this.element = doc.createElement('div');
    this.element.id = 'nvmc-race-hud';
    parent.append(this.element);
    this.names = make('div', 'race-hud-names');
    const panel = make('div', 'race-hud-panel');
    this.position = new TextWriter(textIn(make('div', 'race-hud-position', panel)));
    this.laps = new TextWriter(textIn(make('div', 'race-hud-laps', panel)));
    // The lap clock changes every tick, the last and best laps once a lap: each has a node of its own,
    // so that a frame rewrites only the clock.
    const times = make('div', 'race-hud-times', panel);
    const time = (label: string) => {
      times.append(label);
      return new TextWriter(textIn(make('span', 'race-hud-time', times)));
    };
    this.currentTime = time('Time ');
    this.lastTime = time(' · Last ');
    this.bestTime = time(' · Best ');
    this.gap = new TextWriter(textIn(make('div', 'race-hud-gap', panel)));
    const countdown = make('div', 'race-hud-countdown');
    this.countdownText = new TextWriter(textIn(countdown));
    this.countdownHidden = new HiddenWriter(countdown);
    const wrongWay = make('div', 'race-hud-wrong-way');
    wrongWay.textContent = 'WRONG WAY';
    this.wrongWay = new HiddenWriter(wrongWay);
    const minimap = make('canvas', 'race-hud-minimap') as HTMLCanvasElement;
    minimap.width = minimapSize;
    minimap.height = minimapSize;
    this.minimap = new MinimapLayers(minimap);
  }

  set visible(visible: boolean) {
    if (this.element.hidden !== !visible) this.element.hidden = !visible;
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  get state(): RaceHudState {
    return { ...this.shown, minimap: this.visible && this.shown.minimap };
  }

  /** Shows the race as it is now. */
  update(view: RaceHudView): void {
    const { status, cars, playerCarId } = view;
    this.splits.observe(cars, status.tick);
    const player = cars.find((car) => car.id === playerCarId);
    const call = countdownCall(status);
    this.countdownText.write(call ?? '');
    this.countdownHidden.write(call === null);
    if (!player) return;
    const standing = status.standings.find((s) => s.carId === playerCarId);
    const rank = standing?.rank ?? 0;
    this.position.write(`P${rank}/${cars.length}`);
    const lap = lapFigures(player, status.tick, status.laps);
    this.laps.write(`Lap ${lap.lap}/${lap.laps}`);
    this.currentTime.write(shownTime(lap.currentTicks));
    this.lastTime.write(shownTime(lap.lastTicks));
    this.bestTime.write(shownTime(lap.bestTicks));
    const ahead = status.standings.find((s) => s.rank === rank - 1);
    const gapTicks = ahead ? this.splits.gapTicks(playerCarId, ahead.carId) : null;
    this.gap.write(ahead && gapTicks !== null ? `+${(gapTicks / 60).toFixed(2)} s to ${ahead.name}` : '');
    this.wrongWay.write(!player.wrongWay || status.phase !== 'racing');
    this.minimap.draw(view.race, cars, playerCarId);
    this.placeNames(view);
    if (this.shown.countdown !== call || !this.shown.minimap) this.shown = { countdown: call, minimap: true };
  }

  /** A name tag over each rival in view, placed by projecting a point above the car. */
  private placeNames({ cars, playerCarId, viewProjection: m, canvasWidth, canvasHeight }: RaceHudView): void {
    const frame = ++this.frame;
    for (const car of cars) {
      if (car.id === playerCarId || !m) continue;
      const x = car.position[0];
      const y = car.position[1] + 2;
      const z = car.position[2];
      const w = m[3] * x + m[7] * y + m[11] * z + m[15];
      if (w <= 0.1) continue;
      const nx = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
      const ny = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
      if (Math.abs(nx) > 1 || Math.abs(ny) > 1) continue;
      const tag = this.nameTags.get(car.id) ?? this.newNameTag(car.id);
      tag.text.write(car.name);
      tag.place.write(((nx + 1) / 2) * canvasWidth, ((1 - ny) / 2) * canvasHeight);
      tag.hidden.write(false);
      tag.placedIn = frame;
    }
    for (const tag of this.nameTags.values()) if (tag.placedIn !== frame) tag.hidden.write(true);
  }

  private newNameTag(carId: number): NameTag {
    const node = this.element.ownerDocument.createElement('div');
    node.className = 'race-hud-name';
    this.names.append(node);
    const tag: NameTag = {
      text: new TextWriter(textIn(node)),
      hidden: new HiddenWriter(node),
      // Centred over the point, standing on it.
      place: new TranslateWriter(node.style, ' translate(-50%, -100%)'),
      placedIn: 0,
    };
    this.nameTags.set(carId, tag);
    return tag;
  }
}

/** A lap time as the HUD shows it, a dash for none yet. */
function shownTime(ticks: number | null): string {
  return ticks === null ? '–' : formatRaceTime(ticks);
}
