import {
  type CarState,
  countdownCall,
  formatRaceTime,
  lapFigures,
  type Race,
  type RaceStatus,
  SplitTimes,
} from '@nvmc/core';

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

/**
 * The player's race HUD, a DOM overlay over the canvas (apart from the developer HUD on H): the
 * 3-2-1-GO countdown, position, lap n/N, current, last and best lap times, the gap to the car ahead, a
 * wrong-way warning, a minimap of the track's centreline with every car, and names over the rivals.
 * Every figure comes from the race's ticks (core's race-figures), none from the wall clock.
 */
export class RaceHud {
  readonly element: HTMLElement;
  private readonly countdownLine: HTMLElement;
  private readonly position: HTMLElement;
  private readonly laps: HTMLElement;
  private readonly times: HTMLElement;
  private readonly gap: HTMLElement;
  private readonly wrongWay: HTMLElement;
  private readonly minimap: HTMLCanvasElement;
  private readonly names: HTMLElement;
  private readonly nameTags = new Map<number, HTMLElement>();
  private readonly splits = new SplitTimes();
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
    this.position = make('div', 'race-hud-position', panel);
    this.laps = make('div', 'race-hud-laps', panel);
    this.times = make('div', 'race-hud-times', panel);
    this.gap = make('div', 'race-hud-gap', panel);
    this.countdownLine = make('div', 'race-hud-countdown');
    this.wrongWay = make('div', 'race-hud-wrong-way');
    this.wrongWay.textContent = 'WRONG WAY';
    this.minimap = make('canvas', 'race-hud-minimap') as HTMLCanvasElement;
    this.minimap.width = minimapSize;
    this.minimap.height = minimapSize;
  }

  set visible(visible: boolean) {
    this.element.hidden = !visible;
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
    this.countdownLine.textContent = call ?? '';
    this.countdownLine.hidden = call === null;
    if (!player) return;
    const standing = status.standings.find((s) => s.carId === playerCarId);
    const rank = standing?.rank ?? 0;
    this.position.textContent = `P${rank}/${cars.length}`;
    const lap = lapFigures(player, status.tick, status.laps);
    this.laps.textContent = `Lap ${lap.lap}/${lap.laps}`;
    const time = (ticks: number | null) => (ticks === null ? '–' : formatRaceTime(ticks));
    this.times.textContent = `Time ${time(lap.currentTicks)} · Last ${time(lap.lastTicks)} · Best ${time(lap.bestTicks)}`;
    const ahead = status.standings.find((s) => s.rank === rank - 1);
    const gapTicks = ahead ? this.splits.gapTicks(playerCarId, ahead.carId) : null;
    this.gap.textContent =
      ahead && gapTicks !== null ? `+${(gapTicks / 60).toFixed(2)} s to ${ahead.name}` : '';
    this.wrongWay.hidden = !player.wrongWay || status.phase !== 'racing';
    this.drawMinimap(view);
    this.placeNames(view);
    this.shown = { countdown: call, minimap: true };
  }

  /** The track's centreline from above, every car a dot (the player's larger, in yellow). */
  private drawMinimap({ race, cars, playerCarId }: RaceHudView): void {
    const g = this.minimap.getContext('2d');
    if (!g) return;
    const [minX, , minZ, maxX, , maxZ] = race.bbox;
    const margin = 8;
    const scale = (minimapSize - 2 * margin) / Math.max(maxX - minX, maxZ - minZ, 1);
    // Seen from above with x to the right and z down the page, as the top camera shows it.
    const px = (x: number) => margin + (x - minX) * scale;
    const pz = (z: number) => margin + (z - minZ) * scale;
    g.clearRect(0, 0, minimapSize, minimapSize);
    g.strokeStyle = 'rgba(230, 230, 230, 0.85)';
    g.lineWidth = 3;
    g.beginPath();
    for (const [k, p] of race.track.centerline.entries()) {
      if (k === 0) g.moveTo(px(p[0]), pz(p[2]));
      else g.lineTo(px(p[0]), pz(p[2]));
    }
    g.closePath();
    g.stroke();
    for (const car of cars) {
      const mine = car.id === playerCarId;
      g.fillStyle = mine ? '#ffd54f' : '#4fc3f7';
      g.beginPath();
      g.arc(px(car.position[0]), pz(car.position[2]), mine ? 5 : 3.5, 0, 2 * Math.PI);
      g.fill();
    }
  }

  /** A name tag over each rival in view, placed by projecting a point above the car. */
  private placeNames({ cars, playerCarId, viewProjection: m, canvasWidth, canvasHeight }: RaceHudView): void {
    const seen = new Set<number>();
    for (const car of cars) {
      if (car.id === playerCarId || !m) continue;
      const [x, y, z] = [car.position[0], car.position[1] + 2, car.position[2]];
      const w = m[3] * x + m[7] * y + m[11] * z + m[15];
      if (w <= 0.1) continue;
      const nx = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
      const ny = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
      if (Math.abs(nx) > 1 || Math.abs(ny) > 1) continue;
      let tag = this.nameTags.get(car.id);
      if (!tag) {
        tag = this.element.ownerDocument.createElement('div');
        tag.className = 'race-hud-name';
        this.names.append(tag);
        this.nameTags.set(car.id, tag);
      }
      tag.textContent = car.name;
      tag.style.transform = `translate(${((nx + 1) / 2) * canvasWidth}px, ${((1 - ny) / 2) * canvasHeight}px) translate(-50%, -100%)`;
      tag.hidden = false;
      seen.add(car.id);
    }
    for (const [id, tag] of this.nameTags) if (!seen.has(id)) tag.hidden = true;
  }
}
