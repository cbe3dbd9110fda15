import type { NetStatsFigures } from '@nvmc/core';
import { type CameraChoice, CameraMenu } from './camera-menu';
import { FrameGraph } from './frame-graph';
import type { FrameStats } from './frame-stats';

/**
 * What the HUD shows, filled in by the client every frame. One object, reused: the HUD reads it and
 * never keeps it. A figure that does not exist (no culling yet, a local race with no laps, no network)
 * is null and its row is hidden.
 */
export interface HudFigures {
  drawCalls: number;
  triangles: number;
  objectsDrawn: number | null;
  objectsCulled: number | null;
  /** Name of the camera shown (the `Camera.name`). */
  camera: string;
  speedKmh: number;
  /** Lap now, 1-based, and laps of the race. */
  lap: number | null;
  laps: number | null;
  /** Place in the race, 1-based, among `cars`. */
  position: number | null;
  cars: number | null;
  /** Netcode figures when the session talks to a server. */
  net: NetStatsFigures | null;
  paused: boolean;
  /** Texture reads per pixel of the post-processing (chapter 10), 0 without. */
  postTaps: number;
  /** Chapter 9's trees drawn as meshes, billboard clouds and billboards, the cars drawn as their clouds,
   * the on-the-fly pictures taken this frame; null (hidden) without impostors. */
  trees?: { meshes: number; clouds: number; billboards: number; cars?: number; refreshed?: number } | null;
  /** Chapter 11's radiosity bake as one line (patches, sweeps, residual, time); null (hidden) when off. */
  radiosity?: string | null;
}

/** Figures before the first frame. */
export function emptyHudFigures(camera = ''): HudFigures {
  return {
    drawCalls: 0,
    triangles: 0,
    objectsDrawn: null,
    objectsCulled: null,
    camera,
    speedKmh: 0,
    lap: null,
    laps: null,
    position: null,
    cars: null,
    net: null,
    paused: false,
    postTaps: 0,
  };
}

export interface HudOptions {
  /** The cameras of the menu; none hides it. */
  cameras?: readonly CameraChoice[];
  onSelectCamera?: (name: string) => void;
  /** Shown at start. */
  visible?: boolean;
  /** How often the text rows change, ms: text formatting allocates, and nobody reads faster. */
  textIntervalMs?: number;
}

type RowName =
  | 'frame'
  | 'draws'
  | 'objects'
  | 'camera'
  | 'speed'
  | 'race'
  | 'net'
  | 'netRates'
  | 'radiosity'
  | 'paused';

const rowLabels: Record<RowName, string> = {
  frame: 'frame',
  draws: 'draws',
  objects: 'objects',
  camera: 'camera',
  speed: 'speed',
  race: 'race',
  net: 'net',
  netRates: 'net',
  radiosity: 'radiosity',
  paused: '',
};

const hudCss = `
.nvmc-hud-layer { position: fixed; inset: 0; z-index: 10; contain: strict; pointer-events: none; }
.nvmc-hud { position: fixed; top: 0.5rem; left: 0.5rem; z-index: 10; display: flex; flex-direction: column;
  gap: 0.25rem; padding: 0.4rem 0.5rem; background: rgb(10 12 16 / 0.72); border-radius: 4px; color: #e6e6e6;
  font: 12px / 1.35 ui-monospace, monospace; pointer-events: none; max-width: 22rem; }
.nvmc-hud[hidden] { display: none; }
.nvmc-hud .hud-row { display: flex; gap: 0.5rem; white-space: nowrap; }
.nvmc-hud .hud-row[hidden] { display: none; }
.nvmc-hud .hud-label { color: #8f9aa8; min-width: 4.5rem; }
.nvmc-hud .hud-paused { color: #ffd54f; font-weight: bold; }
.nvmc-hud .hud-camera-menu { display: flex; flex-wrap: wrap; gap: 0.2rem; pointer-events: auto; }
.nvmc-hud .hud-camera-menu button { font: inherit; padding: 0.05rem 0.35rem; border: 1px solid #3a404a;
  border-radius: 3px; background: #1d2127; color: inherit; cursor: pointer; }
.nvmc-hud .hud-camera-menu button[aria-pressed='true'] { background: #2f6f9f; border-color: #4fc3f7; }
`;

function installStyle(document: Document): void {
  if (document.getElementById('nvmc-hud-style')) return;
  const style = document.createElement('style');
  style.id = 'nvmc-hud-style';
  style.textContent = hudCss;
  document.head.append(style);
}

/** Frames the HUD's medians are taken over. */
const recentFrames = 120;

function fixed(value: number, digits: number): string {
  return Number.isFinite(value) ? value.toFixed(digits) : '–';
}

/** A count with thin-space thousands (12 345), readable at a glance. */
function count(value: number): string {
  return Math.round(value)
    .toString()
    .replace(/\B(?=(\d{3})+(?!\d))/g, '\u2009');
}

/**
 * The heads-up display: a DOM overlay over the canvas with the frame graph, the frame's figures
 * (draw calls, triangles, objects drawn and culled), the camera and its menu, speed, lap and place,
 * and the netcode figures when there is a server. Cheap to update: the graph redraws each frame from
 * ring buffers; the text rows change a few times a second, and only the rows whose text changed touch
 * the DOM. Everything shown is set as text (`textContent`), so a name from the network is never markup.
 */
export class Hud {
  readonly element: HTMLElement;
  /**
   * The page-sized box the HUD lies in: its size is never its text's (`contain: strict`), so a row's new
   * text lays out the HUD alone rather than the whole page.
   */
  private readonly layer: HTMLElement;
  readonly graph: FrameGraph;
  readonly cameraMenu: CameraMenu | null;
  private readonly rows = new Map<RowName, { row: HTMLElement; value: Text; text: string }>();
  private readonly textIntervalMs: number;
  private lastTextAt = Number.NEGATIVE_INFINITY;

  constructor(
    document: Document,
    parent: HTMLElement,
    { cameras = [], onSelectCamera = () => {}, visible = true, textIntervalMs = 250 }: HudOptions = {},
  ) {
    installStyle(document);
    this.textIntervalMs = textIntervalMs;
    this.element = document.createElement('aside');
    this.element.className = 'nvmc-hud';
    this.element.id = 'nvmc-hud';
    this.element.setAttribute('aria-label', 'Heads-up display');
    this.graph = new FrameGraph(document);
    this.element.append(this.graph.canvas);
    for (const name of Object.keys(rowLabels) as RowName[]) {
      const row = document.createElement('div');
      row.className = 'hud-row';
      row.dataset.row = name;
      const label = document.createElement('span');
      label.className = 'hud-label';
      label.textContent = rowLabels[name];
      const value = document.createElement('span');
      value.className = name === 'paused' ? 'hud-value hud-paused' : 'hud-value';
      // A text node of its own: changing its data relays the line out without replacing the node.
      const text = document.createTextNode('');
      value.append(text);
      row.append(label, value);
      row.hidden = true;
      this.element.append(row);
      this.rows.set(name, { row, value: text, text: '' });
    }
    this.cameraMenu =
      cameras.length > 0 ? new CameraMenu(document, cameras, { onSelect: onSelectCamera }) : null;
    if (this.cameraMenu) this.element.append(this.cameraMenu.element);
    this.element.hidden = !visible;
    this.layer = document.createElement('div');
    this.layer.className = 'nvmc-hud-layer';
    this.layer.append(this.element);
    parent.append(this.layer);
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  set visible(visible: boolean) {
    this.element.hidden = !visible;
    // Show fresh text at once rather than what was there when it was hidden.
    this.lastTextAt = Number.NEGATIVE_INFINITY;
  }

  /** Shows or hides the HUD (the H key); returns whether it is visible now. */
  toggle(): boolean {
    this.visible = !this.visible;
    return this.visible;
  }

  /** The text of one row now ('' when hidden): for tests and the log. */
  rowText(name: RowName): string {
    const row = this.rows.get(name);
    return row && !row.row.hidden ? row.text : '';
  }

  /** True when `update(now, …)` will rewrite the text rows: fill the figures only then. */
  wantsText(now: number): boolean {
    return this.visible && now - this.lastTextAt >= this.textIntervalMs;
  }

  /** Updates the HUD for this frame; `now` is the frame's timestamp in ms. Does nothing while hidden. */
  update(now: number, figures: HudFigures, stats: FrameStats): void {
    if (!this.visible) return;
    this.graph.draw(stats);
    if (now - this.lastTextAt < this.textIntervalMs) return;
    this.cameraMenu?.setCurrent(figures.camera);
    this.lastTextAt = now;

    // Medians of the last two seconds or so: steady enough to read, quick to follow a change.
    const cpu = stats.recentPercentile('cpuMs', 0.5, recentFrames);
    const frame = stats.recentPercentile('frameMs', 0.5, recentFrames);
    const gpu =
      stats.count('gpuMs') > 0
        ? ` · GPU ${fixed(stats.recentPercentile('gpuMs', 0.5, recentFrames), 2)} ms`
        : '';
    this.set('frame', `CPU ${fixed(cpu, 2)} ms${gpu} · ${fixed(frame > 0 ? 1000 / frame : 0, 0)} fps`);
    const taps = figures.postTaps > 0 ? ` · post ${figures.postTaps} taps/px` : '';
    this.set('draws', `${count(figures.drawCalls)} calls · ${count(figures.triangles)} triangles${taps}`);
    this.set(
      'objects',
      figures.objectsDrawn === null
        ? null
        : `${count(figures.objectsDrawn)} drawn · ${count(figures.objectsCulled ?? 0)} culled${treeLevels(figures)}`,
    );
    this.set('camera', figures.camera);
    this.set('speed', `${fixed(figures.speedKmh, 0)} km/h`);
    const lap =
      figures.lap !== null ? `lap ${figures.lap}${figures.laps !== null ? `/${figures.laps}` : ''}` : '';
    const place =
      figures.position !== null
        ? `P${figures.position}${figures.cars !== null ? `/${figures.cars}` : ''}`
        : '';
    this.set('race', lap || place ? [lap, place].filter(Boolean).join(' · ') : null);
    const net = figures.net;
    this.set(
      'net',
      net
        ? `RTT ${fixed(net.rttMs, 0)} ms · jitter ${fixed(net.jitterMs, 1)} ms · error ${fixed(net.predictionErrorMetres, 2)} m`
        : null,
    );
    this.set(
      'netRates',
      net
        ? `${fixed(net.snapshotsPerSecond, 0)} snap/s · in ${count(net.bytesInPerSecond)} B/s · out ${count(net.bytesOutPerSecond)} B/s`
        : null,
    );
    this.set('radiosity', figures.radiosity ?? null);
    this.set('paused', figures.paused ? 'PAUSED (Esc resumes)' : null);
  }

  /** Sets a row's text (null hides the row), touching the DOM only on change. */
  private set(name: RowName, text: string | null): void {
    const row = this.rows.get(name)!;
    const hidden = text === null;
    if (row.row.hidden !== hidden) row.row.hidden = hidden;
    if (text !== null && text !== row.text) {
      row.value.data = text;
      row.text = text;
    }
  }

  dispose(): void {
    this.layer.remove();
  }
}

/** The forest's levels for the HUD's objects row (chapter 9), empty without impostors. */
function treeLevels(figures: HudFigures): string {
  const trees = figures.trees;
  if (!trees) return '';
  const forest =
    trees.clouds + trees.billboards === 0
      ? ''
      : ` · trees ${trees.meshes} meshes, ${trees.clouds} clouds, ${trees.billboards} billboards`;
  // The car impostors (9.4.2 #2) and the on-the-fly pictures taken this frame, when there are any.
  const cars = trees.cars ? ` · ${trees.cars} car impostors` : '';
  const refreshed =
    trees.refreshed !== undefined && trees.refreshed > 0 ? ` · ${trees.refreshed} impostors refreshed` : '';
  return forest + cars + refreshed;
}
