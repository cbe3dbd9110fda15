import type { BBox, CarInput, NetStatsFigures, RaceStatus, Vec3 } from '@nvmc/core';
import { type GLSelfTestReport, runGLSelfTest } from './gl/self-test';
import type { TargetFigures } from './render/frame-resources';
import type { ViewFigures } from './render/views';
import type { Session, SessionKind } from './session/session';
import type { Settings } from './settings/settings';
import type { CameraPathSpec } from './ui/camera-path';
import { cameraPathProblem } from './ui/camera-path';
import type { ClientTools, RenderStatsReport } from './ui/client-tools';

/** What `window.nvmc.state()` reports: plain values, safe to send out of the page. */
export interface ClientState {
  race: { id: string; name: string; bbox: BBox };
  seed: number;
  paused: boolean;
  tick: number;
  /** Simulation time, seconds. */
  time: number;
  car: {
    position: Vec3;
    /** Yaw θ, book convention. */
    orientation: number;
    /** [sin θ, 0, cos θ] */
    forward: Vec3;
    linearVelocity: Vec3;
    /** ‖v‖ · 3.6, as the book's speedometer. */
    speedKmh: number;
  };
  /** Every car shown (bots and other players included), in id order. */
  cars: {
    id: number;
    name: string;
    bot: boolean;
    position: Vec3;
    orientation: number;
    speedKmh: number;
    /** Laps completed. */
    lap: number;
  }[];
  session: { kind: SessionKind; playerCarId: number; laps: number; phase: RaceStatus['phase'] };
  /** Netcode figures of a remote session (null when playing locally). */
  net: NetStatsFigures | null;
  /** The player's input now (keys ramped, or the gamepad). */
  input: CarInput;
  /** The top camera's matrices of the last frame, column-major, so a test can project points itself. */
  camera: { view: number[]; projection: number[]; viewProjection: number[] };
  /** The background colour, linear RGB in [0, 1]: what a pixel with nothing drawn on it holds. */
  clearColor: [number, number, number];
  /** Drawing-buffer size of the canvas, pixels. */
  canvas: { width: number; height: number };
  frames: number;
  /** The settings the client draws with (chapter preset plus changes). */
  settings: Settings;
  /** What the renderer did in the last frame. */
  render: RenderFigures;
}

/** The renderer's figures of one frame (the HUD shows them; tests check them). */
/** The part of `state()` that comes from the session alone (the app and the book clients both report it). */
export function sessionState(
  session: Session,
): Pick<ClientState, 'race' | 'seed' | 'paused' | 'tick' | 'time' | 'car' | 'cars' | 'session' | 'net'> {
  const { race, playerCar: car } = session;
  return {
    race: { id: race.id, name: race.name, bbox: [...race.bbox] },
    seed: session.seed,
    paused: session.paused,
    tick: session.tick,
    time: session.time,
    car: {
      position: [...car.position],
      orientation: car.orientation,
      forward: [Math.sin(car.orientation), 0, Math.cos(car.orientation)],
      linearVelocity: [...car.linearVelocity],
      speedKmh: Math.hypot(...car.linearVelocity) * 3.6,
    },
    cars: session.cars().map((c) => ({
      id: c.id,
      name: c.name,
      bot: session.isBot(c.id),
      position: [...c.position],
      orientation: c.orientation,
      speedKmh: Math.hypot(...c.linearVelocity) * 3.6,
      lap: c.lap,
    })),
    session: {
      kind: session.kind,
      playerCarId: session.playerCarId,
      laps: session.laps,
      phase: session.raceStatus().phase,
    },
    net: session.stats(),
  };
}

export interface RenderFigures {
  drawCalls: number;
  triangles: number;
  /** Scene objects (each tree, lamp, car body, wheel…) drawn and skipped by frustum culling. */
  objectsDrawn: number;
  objectsCulled: number;
  /** The frame's passes, in order. */
  passes: string[];
  /** Name of the current camera. */
  camera: string;
  /** Every target of the last frame (ARCHITECTURE.md, "The renderer": the frame graph's resources). */
  targets: TargetFigures[];
  /** Every view culled in the last frame, with its own counts. */
  views: ViewFigures[];
  /** The program variants compiled so far (compiled on first use). */
  programs: string[];
  /** Draw calls of the inspector, counted apart from `drawCalls`. */
  inspectorDrawCalls: number;
}

/**
 * The small surface tests drive the client through (`window.nvmc`): wait for the first frame, read the
 * state, move the simulation clock, count frames. It exists in every build: it only reads state and
 * moves the clock of a local session, which the player could do by reloading with `?t=`.
 */
export interface TestHook {
  /** Resolves after the first frame is drawn; rejects with the client's error message if it fails. */
  ready: Promise<void>;
  state(): ClientState;
  /**
   * Moves the simulation to time t (seconds) and draws a frame: forward with the controls held now,
   * backward by replaying from the start with no input. Returns the state after it.
   */
  setTime(t: number): ClientState;
  /** Frames drawn so far. */
  frames(): number;
  /** Flies a scripted camera from now on simulation time (benchmarks); null gives the view back. */
  setCameraPath(path: CameraPathSpec | null): void;
  /** Simulation seconds the scripted camera has flown, null when none flies. */
  cameraPathTime(): number | null;
  /** Frame and CPU times (medians, 95th percentiles) since `clearRenderStats`, and the last frame's draws. */
  renderStats(): RenderStatsReport;
  clearRenderStats(): void;
  /**
   * Leaves the local race for a room on a server without reloading: `same` (default) is the page's
   * own host, or a ws:// address; room 0 (default) quick-joins. Resolves once the race shows.
   */
  connect(server?: string, room?: number): Promise<ClientState>;
  /** Leaves the server for a local race, without reloading. */
  playLocal(): Promise<ClientState>;
  /** The server room the client plays in (0 when local). */
  roomId(): number;
  /**
   * Exercises the WebGL2 wrappers (cube and 3D textures, samplers, renderbuffers) on a canvas of its own,
   * across a context loss (gl/self-test.ts); needs no started client.
   */
  glSelfTest(): Promise<GLSelfTestReport>;
}

/** Switching between local play and a server (session/session-owner.ts). */
export interface SessionControl {
  connect(server: string, room: number): Promise<unknown>;
  playLocal(): Promise<unknown>;
  roomId(): number;
}

declare global {
  interface Window {
    nvmc?: TestHook;
  }
}

export interface TestHookSource {
  state(): ClientState;
  setTime(t: number): void;
  frames(): number;
  /** The HUD and timing tools (ui/client-tools.ts), when the client has them. */
  readonly tools: ClientTools | null;
  /** Local/server switching, when the client has it. */
  readonly sessions?: SessionControl | null;
}

/**
 * Installs `window.nvmc`. `ready` is the client's start-up promise; the other calls fail with a clear
 * message until the client has started.
 */
export function installTestHook(target: Window, ready: Promise<TestHookSource>): TestHook {
  let source: TestHookSource | null = null;
  const started = () => {
    if (!source) throw new Error('client: window.nvmc is not ready yet (await window.nvmc.ready)');
    return source;
  };
  const tools = () => {
    const found = started().tools;
    if (!found) throw new Error('client: window.nvmc: this client has no HUD tools');
    return found;
  };
  const sessions = () => {
    const found = started().sessions;
    if (!found) throw new Error('client: window.nvmc: this client cannot switch sessions');
    return found;
  };
  const hook: TestHook = {
    ready: ready.then((s) => {
      source = s;
    }),
    state: () => started().state(),
    setTime: (t) => {
      if (!Number.isFinite(t) || t < 0) throw new Error(`client: setTime(${t}): time must be a number ≥ 0`);
      started().setTime(t);
      return started().state();
    },
    frames: () => (source ? source.frames() : 0),
    setCameraPath: (path) => {
      const problem = path === null ? null : cameraPathProblem(path);
      if (problem) throw new Error(`client: setCameraPath: ${problem}`);
      tools().setCameraPath(path);
    },
    cameraPathTime: () => tools().cameraPathTime(),
    renderStats: () => tools().report(),
    clearRenderStats: () => tools().clearStats(),
    connect: async (server = 'same', room = 0) => {
      if (!Number.isInteger(room) || room < 0)
        throw new Error(`client: connect: room must be an integer ≥ 0, got ${room}`);
      await sessions().connect(server, room);
      return started().state();
    },
    playLocal: async () => {
      await sessions().playLocal();
      return started().state();
    },
    roomId: () => sessions().roomId(),
    glSelfTest: () => runGLSelfTest(target.document),
  };
  // A rejected ready promise is reported by the page itself; don't also raise an unhandled rejection.
  hook.ready.catch(() => {});
  target.nvmc = hook;
  return hook;
}
