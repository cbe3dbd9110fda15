/**
 * Runs a book-style client (`?client=<name>`) in the page on a session, instead of the app's
 * renderer: `NvmcClientHost` calls the client's handlers (docs/chapters.md, "Writing a client"), this file adds
 * what the book's framework did around them: the session's clock advanced in fixed ticks each
 * animation frame, the canvas's drawing buffer kept at its size on the page, and the test hook's
 * ready / state / frames / setTime.
 */

import { type NvmcClient, NvmcClientHost, runNvmcClientInPage } from '../nvmc-client';
import type { Session } from '../session/session';
import type { Settings } from '../settings/settings';
import { type ClientState, sessionState, type TestHookSource } from '../test-hook';
import { type BookClientName, bookClients } from './index';

/** Most device pixels per CSS pixel, as the app's `devicePixelRatioCap` default. */
const pixelRatioCap = 2;

/** The host, plus the session's clock and the canvas's size before each of the client's frames. */
class PageHost extends NvmcClientHost {
  frameCount = 0;
  constructor(
    client: NvmcClient,
    private readonly page: { canvas: HTMLCanvasElement; session: Session },
    gl: WebGL2RenderingContext,
    log: (message: string) => void,
  ) {
    super(client, {
      gl,
      session: page.session,
      log,
      width: page.canvas.width,
      height: page.canvas.height,
    });
  }

  override frame(dt: number, timestampMs?: number): void {
    const { canvas, session } = this.page;
    const scale = Math.min(window.devicePixelRatio || 1, pixelRatioCap);
    const width = Math.max(1, Math.round(canvas.clientWidth * scale));
    const height = Math.max(1, Math.round(canvas.clientHeight * scale));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
      this.resize(width, height);
    }
    // Fixed ticks from real time (book: 60 a second); the controls set last frame drive them.
    if (!session.paused) session.advance(dt, timestampMs);
    super.frame(dt);
    this.frameCount++;
  }
}

export interface BookClientPage {
  name: BookClientName;
  canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  session: Session;
  /** The settings read from the URL (reported by `state()`; a book client draws without them). */
  settings: Settings;
  log: (message: string) => void;
}

/** The colour the client last cleared with (what a pixel with nothing drawn on it holds). */
function clearColorOf(gl: WebGL2RenderingContext): [number, number, number] {
  const [r, g, b] = gl.getParameter(gl.COLOR_CLEAR_VALUE) as Float32Array;
  return [r, g, b];
}

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Starts the client; resolves with the test hook's source once it has run its first frame. */
export async function runBookClient(page: BookClientPage): Promise<TestHookSource> {
  const { canvas, session } = page;
  const client = await bookClients[page.name]();
  const host = new PageHost(client, { canvas, session }, page.gl, page.log);
  runNvmcClientInPage(host, canvas);
  const source: TestHookSource = {
    frames: () => host.frameCount,
    setTime: (t) => {
      if (!session.canSeek)
        throw new Error(`client: setTime: a ${session.kind} session's clock cannot be moved`);
      session.seek(t);
      host.frame(0);
    },
    state: () => bookClientState(page, host.frameCount),
    readScenePixel: () => {
      throw new Error('client: readScenePixel: a book client draws on the canvas itself (no scene target)');
    },
    tools: null,
    sessions: null,
  };
  return new Promise((ready) => {
    const wait = () => (host.frameCount > 0 ? ready(source) : requestAnimationFrame(wait));
    requestAnimationFrame(wait);
  });
}

/**
 * `window.nvmc.state()` for a book client: the session's figures as the app reports them. The client
 * draws with its own camera and calls, which the host does not see: `camera` holds identity matrices
 * and `render` the name `book:<name>` with no passes and no counted calls.
 */
function bookClientState(page: BookClientPage, frames: number): ClientState {
  const { name, canvas, session, settings } = page;
  const car = session.playerCar;
  return {
    ...sessionState(session),
    input: { ...car.input },
    camera: { view: [...identity], projection: [...identity], viewProjection: [...identity] },
    clearColor: clearColorOf(page.gl),
    canvas: { width: canvas.width, height: canvas.height },
    frames,
    settings,
    render: {
      drawCalls: 0,
      triangles: 0,
      objectsDrawn: 0,
      objectsCulled: 0,
      passes: [],
      camera: `book:${name}`,
      // A book client draws on the canvas itself: no frame graph, no targets, no views.
      targets: [],
      views: [],
      programs: [],
      inspectorDrawCalls: 0,
      inspectorCaption: null,
      lights: { directional: [], point: [], spot: [], area: [] },
      impostors: { billboards: 0, clouds: 0, meshes: 0, cars: 0, refreshedThisFrame: 0 },
    },
  };
}
