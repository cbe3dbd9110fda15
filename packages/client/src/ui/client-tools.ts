import type { BBox } from '@nvmc/core';
import type { GLContext } from '../gl/context';
import { GpuTimer } from '../gl/gpu-timer';
import type { CameraMatrices } from '../render/frame';
import type { InspectorPass } from '../render/passes/inspector-pass';
import type { CameraChoice } from './camera-menu';
import { CameraPath, type CameraPathSpec } from './camera-path';
import { type FrameParts, FrameStats, type FrameSummary } from './frame-stats';
import { type HotkeyAction, listenForHotkeys } from './hotkeys';
import { emptyHudFigures, Hud, type HudFigures } from './hud';
import { downloadCanvasPng, screenshotFileName } from './screenshot';

/** What the tools need from the running client; main assembles it from the app, the session and the cameras. */
export interface ClientToolsHost {
  readonly raceName: string;
  /** The race's box, for the scripted camera's near and far planes. */
  readonly raceBox: BBox;
  /** Simulation time, seconds. */
  time(): number;
  isPaused(): boolean;
  setPaused(paused: boolean): void;
  /** Draws a frame even when paused (the inspector changed). */
  requestRedraw(): void;
  /** Told when the I key changes the inspected target (the settings and the URL follow). */
  onInspectorChange?(target: string | null): void;
  /** The cameras the HUD menu offers (none: no menu). */
  readonly cameras: readonly CameraChoice[];
  selectCamera(name: string): void;
  /**
   * Fills in the figures of the frame just drawn: draw calls and triangles (the renderer's counts),
   * objects drawn and culled, camera, speed, lap and place, netcode figures. Called with the same
   * object whenever the HUD's text is due (a few times a second) and for `report`; `paused` is set here.
   */
  fillFigures(figures: HudFigures): void;
  /** Told what the tools did (the log panel). */
  log(message: string): void;
}

export interface ClientToolsOptions {
  hudVisible?: boolean;
  /** Where the HUD goes; the page's body by default. */
  hudParent?: HTMLElement;
}

/** What the app calls in each animation frame (ClientApp's `frameHooks` option). */
export interface FrameHooks {
  /** At the start of the frame, before the simulation step. */
  frameStart(timestamp: number): void;
  /** At the end; `drew` says whether a frame was drawn (a paused client draws only on change), `parts`
   * how long the simulation step and the drawing took of it. */
  frameEnd(drew: boolean, parts?: FrameParts): void;
  /** A scripted camera's matrices that replace the player's camera this frame, or null. */
  cameraOverride(aspect: number): CameraMatrices | null;
}

/** The figures of the frames measured, for the benchmark and the browser tests. */
export interface RenderStatsReport extends FrameSummary {
  drawCalls: number;
  triangles: number;
  gpuTimer: boolean;
  hudVisible: boolean;
  inspector: string | null;
}

/**
 * Everything around the picture that helps a player and a learner, beyond the book's
 * clients: the HUD with its frame graph and camera menu (H), the inspector's picture-in-picture (I),
 * the screenshot key (P) and pause (Esc). The app calls `frameStart` and `frameEnd` around each
 * animation frame's simulation and drawing; the tools time them (CPU with performance.now, GPU with the
 * timer query where it exists) and update the HUD with the figures the host fills in.
 */
export class ClientTools implements FrameHooks {
  readonly hud: Hud;
  /** Up to 20 s at 60 Hz: the benchmark's 10-second flight fits whole. */
  readonly stats = new FrameStats({ capacity: 1200 });
  readonly inspector: InspectorPass;
  private readonly host: ClientToolsHost;
  private readonly context: GLContext;
  private readonly gpuTimer: GpuTimer | null;
  private readonly figures: HudFigures;
  private readonly detachKeys: () => void;
  private path: CameraPath | null = null;
  private pathStart = 0;
  private lastTimestamp: number | null = null;
  private frameStartedAt = 0;
  /** Time since the previous animation frame, recorded by `frameEnd` if this frame draws. */
  private pendingInterval = Number.NaN;
  private timestamp = 0;

  constructor(
    host: ClientToolsHost,
    context: GLContext,
    inspector: InspectorPass,
    { hudVisible = true, hudParent }: ClientToolsOptions = {},
  ) {
    this.host = host;
    this.context = context;
    this.inspector = inspector;
    this.gpuTimer = GpuTimer.create(context);
    this.figures = emptyHudFigures(host.cameras[0]?.name ?? '');
    const document = context.canvas.ownerDocument;
    this.hud = new Hud(document, hudParent ?? document.body, {
      cameras: host.cameras,
      onSelectCamera: (name) => {
        host.selectCamera(name);
        context.canvas.focus();
      },
      visible: hudVisible,
    });
    this.detachKeys = listenForHotkeys(document.defaultView ?? window, (action) => this.act(action));
    host.log(
      `HUD: H shows or hides it, I cycles the inspector, P saves a screenshot, Esc pauses; ` +
        `GPU timer ${this.gpuTimer ? 'available' : 'not available (CPU times only)'}`,
    );
  }

  /** Runs a hotkey's action (also callable from the settings panel). */
  act(action: HotkeyAction): void {
    switch (action) {
      case 'toggleHud':
        this.hud.toggle();
        return;
      case 'cycleInspector': {
        const shown = this.inspector.cycle();
        if (shown === 'stencil' && !this.inspector.hasStencil)
          this.host.log('inspector: stencil mask — this context has no stencil buffer, nothing to show');
        else this.host.log(`inspector: ${shown ?? 'off'}`);
        this.host.onInspectorChange?.(shown);
        this.host.requestRedraw();
        return;
      }
      case 'screenshot':
        this.screenshot().catch((error: Error) => this.host.log(error.message));
        return;
      case 'togglePause':
        this.host.setPaused(!this.host.isPaused());
        this.host.log(this.host.isPaused() ? 'paused' : 'running');
        return;
    }
  }

  /** Saves the canvas as a PNG download. */
  async screenshot(): Promise<Blob> {
    const name = screenshotFileName(this.host.raceName, this.host.time());
    const blob = await downloadCanvasPng(this.context.canvas, name);
    this.host.log(`screenshot: ${name} (${Math.round(blob.size / 1024)} KiB)`);
    return blob;
  }

  /** Flies the scripted camera from now (simulation time), or back to the player's cameras with null. */
  setCameraPath(spec: CameraPathSpec | null): void {
    this.path = spec ? new CameraPath(spec, this.host.raceBox) : null;
    this.pathStart = this.host.time();
  }

  /** Seconds of simulation time the scripted camera has flown, or null when none flies. */
  cameraPathTime(): number | null {
    return this.path ? this.host.time() - this.pathStart : null;
  }

  /** The scripted camera's matrices for this frame, or null when no path is flown (the app's cameras draw). */
  cameraOverride(aspect: number): CameraMatrices | null {
    return this.path ? this.path.matrices(this.host.time() - this.pathStart, aspect) : null;
  }

  frameStart(timestamp: number): void {
    this.frameStartedAt = performance.now();
    this.gpuTimer?.begin();
    this.pendingInterval = this.lastTimestamp === null ? Number.NaN : timestamp - this.lastTimestamp;
    this.lastTimestamp = timestamp;
    this.timestamp = timestamp;
  }

  frameEnd(drew: boolean, parts?: FrameParts): void {
    const cpuMs = performance.now() - this.frameStartedAt;
    this.gpuTimer?.end();
    const gpuMs = this.gpuTimer ? this.gpuTimer.poll() : null;
    if (drew && Number.isFinite(this.pendingInterval))
      this.stats.record(this.pendingInterval, cpuMs, gpuMs, parts ?? null);
    if (this.hud.wantsText(this.timestamp)) this.fillFigures();
    this.hud.update(this.timestamp, this.figures, this.stats);
  }

  /** The frames measured so far (since the last `clearStats`). */
  report(): RenderStatsReport {
    this.fillFigures();
    return {
      ...this.stats.summary(),
      drawCalls: this.figures.drawCalls,
      triangles: this.figures.triangles,
      gpuTimer: this.gpuTimer !== null,
      hudVisible: this.hud.visible,
      inspector: this.inspector.selected,
    };
  }

  private fillFigures(): void {
    this.figures.paused = this.host.isPaused();
    this.host.fillFigures(this.figures);
  }

  clearStats(): void {
    this.stats.clear();
  }

  dispose(): void {
    this.detachKeys();
    this.hud.dispose();
    this.gpuTimer?.dispose();
  }
}
