import type { ClientState } from './client-state';
import type { GLSelfTestReport } from './gl/self-test';
import type { CameraPathSpec } from './ui/camera-path';
import { cameraPathProblem } from './ui/camera-path';
import type { ClientTools, RenderStatsReport } from './ui/client-tools';

export { type ClientState, type RenderFigures, sessionState, type UiState } from './client-state';

/**
 * The Performance mark (`performance.mark`) the client sets when its first frame is drawn: what the page
 * requested before it is the start bundle (tests/e2e/helpers/start-bundle.ts, bench/bundle.bench.ts).
 */
export const firstFrameMark = 'nvmc:first-frame';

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
  /**
   * The lit scene's linear radiance at canvas pixel (x, y) (y down from the top) in the last frame, read
   * back from the half-float scene target before tone mapping (chapter 6's analytic tests).
   */
  readScenePixel(x: number, y: number): [number, number, number, number];
  /**
   * `readScenePixel` for many pixels at once: the scene target is read back once (one `readPixels`
   * of the whole target, where each single pixel costs a round trip to the GPU) and each pixel picked
   * from it, in the order given. `attachment` (default 0, the radiance) reads chapter 10's buffers
   * written with it: 1 the view-space normal, 2 the velocity, then the ambient share.
   */
  readScenePixels(
    pixels: readonly { x: number; y: number }[],
    attachment?: number,
  ): [number, number, number, number][];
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

/** A read-back of the lit scene's target: `width × height` RGBA floats, the top row first. */
export interface SceneImage {
  width: number;
  height: number;
  data: Float32Array;
}

/** Picks pixels out of a scene image, each checked to lie inside it. */
export function scenePixelsOf(
  image: SceneImage,
  pixels: readonly { x: number; y: number }[],
): [number, number, number, number][] {
  return pixels.map(({ x, y }) => {
    if (
      !Number.isInteger(x) ||
      !Number.isInteger(y) ||
      x < 0 ||
      y < 0 ||
      x >= image.width ||
      y >= image.height
    )
      throw new Error(
        `client: readScenePixels: (${x}, ${y}) is outside the ${image.width}×${image.height} scene`,
      );
    const i = (y * image.width + x) * 4;
    return [image.data[i], image.data[i + 1], image.data[i + 2], image.data[i + 3]];
  });
}

export interface TestHookSource {
  state(): ClientState;
  setTime(t: number): void;
  frames(): number;
  readScenePixel(x: number, y: number): [number, number, number, number];
  /** The whole scene target of the last frame, rows from the top, RGBA floats (when the client has one). */
  readSceneImage?(attachment?: number): SceneImage;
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
    readScenePixel: (x, y) => started().readScenePixel(x, y),
    readScenePixels: (pixels, attachment = 0) => {
      const found = started();
      if (!found.readSceneImage) {
        if (attachment !== 0)
          throw new Error(
            'client: readScenePixels: this client reads back the radiance alone (attachment 0)',
          );
        return pixels.map(({ x, y }) => found.readScenePixel(x, y));
      }
      return scenePixelsOf(found.readSceneImage(attachment), pixels);
    },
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
    // The self-test (400 lines of GL checks) is loaded only when called: it stays out of the start chunk.
    glSelfTest: async () => (await import('./gl/self-test')).runGLSelfTest(target.document),
  };
  // A rejected ready promise is reported by the page itself; don't also raise an unhandled rejection.
  hook.ready.catch(() => {});
  target.nvmc = hook;
  return hook;
}
