/**
 * The book's client shape, kept for learners (docs/chapters.md, "Writing a client"). Every client of
 * the book ("Introduction to Computer Graphics: A Practical Learning Approach", Ganovelli, Corsini,
 * Pattanaik, Di Benedetto; chapter 2 onwards, e.g. Listing 4.2) is one object, `NVMCClient`, whose
 * handlers the framework calls:
 *
 *   NVMCClient.onInitialize = function () { var gl = this.ui.gl; NVMC.log("…"); … };
 *   NVMCClient.onKeyDown = function (keyCode, event) { this.carMotionKey[keyCode] && …(true); };
 *   NVMCClient.onAnimate = function (dt) { this.ui.postDrawEvent(); };
 *   NVMCClient.onDraw = function () { var gl = this.ui.gl; this.drawScene(gl); };
 *
 * `NvmcClientHost` calls those handlers, in the book's order, on top of our session (a local game now,
 * a server's when the session is remote): `this.ui` holds the WebGL2 context and `postDrawEvent`;
 * `this.game` the race, the player and the opponents (each with the book's car `frame`) and the four
 * controls `playerAccelerate`, `playerBrake`, `playerSteerLeft`, `playerSteerRight`, which drive the
 * player's car; `this.log` is the book's `NVMC.log`. A learner's client written for the book runs with
 * the few changes the move from SpiderGL to plain WebGL2 asks for.
 */
import type { CarInput, Race } from '@nvmc/core';

/** A car as the book's client sees it. */
export interface NvmcPlayer {
  readonly id: string;
  name: string;
  /** Colour the client chose (`this.game.player.color = [1, 0, 0, 1]`); the host does not read it. */
  color: number[];
  /** The book's car frame: 4×4 column-major, columns −x, y, −z and position. */
  frame: number[];
  speedKmh: number;
}

/** `this.game`: the race and the cars, and the player's controls. */
export interface NvmcGame {
  readonly race: Race;
  readonly player: NvmcPlayer;
  /** Every other car, by id (`this.game.opponents[playerID]`). */
  readonly opponents: Record<string, NvmcPlayer>;
  playerAccelerate: boolean;
  playerBrake: boolean;
  playerSteerLeft: boolean;
  playerSteerRight: boolean;
}

/** `this.ui`: the canvas's context and size, and the request to draw. */
export interface NvmcUi {
  readonly gl: WebGL2RenderingContext;
  width: number;
  height: number;
  /** Asks for `onDraw` after this `onAnimate` (the book's clients call it every frame). */
  postDrawEvent(): void;
}

/**
 * The book's client object. Every handler is optional; `this` is the client, with `ui`, `game` and
 * `log` set by the host before `onInitialize`.
 */
export interface NvmcClient {
  ui?: NvmcUi;
  game?: NvmcGame;
  log?: (message: string) => void;
  onInitialize?(): void;
  onTerminate?(): void;
  onPlayerJoin?(playerId: string): void;
  onPlayerLeave?(playerId: string): void;
  /** dt: seconds since the last animation frame. */
  onAnimate?(dt: number): void;
  onDraw?(): void;
  /** keyCode as the book's framework gives it: the key's letter or digit ("W", "1"), else its code ("ArrowUp"). */
  onKeyDown?(keyCode: string, event: unknown): void;
  onKeyUp?(keyCode: string, event: unknown): void;
  onMouseButtonDown?(button: number, x: number, y: number, event: unknown): void;
  onMouseButtonUp?(button: number, x: number, y: number, event: unknown): void;
  onMouseMove?(x: number, y: number, event: unknown): void;
  onMouseWheel?(delta: number, x: number, y: number, event: unknown): void;
  onResize?(width: number, height: number, event: unknown): void;
}

/** A car of the session, as far as the book's client needs it (the core `CarState` has these fields). */
export interface NvmcSessionCar {
  id: number;
  name: string;
  frame: ArrayLike<number>;
  speed: number;
}

/** What the host needs of the session (the `Session` of session/session.ts fits). */
export interface NvmcSession {
  readonly race: Race;
  readonly playerCarId: number;
  cars(): readonly NvmcSessionCar[];
  setInput(input: CarInput): void;
}

export interface NvmcClientHostOptions {
  gl: WebGL2RenderingContext;
  session: NvmcSession;
  /** The book's `NVMC.log`: the client's log panel. */
  log: (message: string) => void;
  width: number;
  height: number;
}

/** The book framework's key name for a `KeyboardEvent.code`: "KeyW" → "W", "Digit1" → "1", others as they are. */
export function bookKeyCode(code: string): string {
  const match = /^(?:Key([A-Z])|Digit([0-9]))$/.exec(code);
  return match ? (match[1] ?? match[2]) : code;
}

function player(id: string, name: string): NvmcPlayer {
  return { id, name, color: [1, 1, 1, 1], frame: new Array<number>(16).fill(0), speedKmh: 0 };
}

/**
 * Runs a book-style client on a session: `start` gives it `ui`, `game` and `log` and calls
 * `onInitialize`, then `onPlayerJoin` for the cars already there; each `frame(dt)` reports cars that
 * joined or left, refreshes the cars' frames, calls `onAnimate(dt)`, then `onDraw` if a draw was posted,
 * and drives the player's car with the four controls; input events are passed on as they come; `stop`
 * calls `onTerminate`. Calls before `start` or after `stop` are errors naming the call.
 */
export class NvmcClientHost {
  readonly client: NvmcClient;
  private readonly session: NvmcSession;
  private readonly ui: NvmcUi;
  private readonly game: NvmcGame;
  private readonly known = new Set<number>();
  private drawPosted = false;
  private phase: 'new' | 'running' | 'stopped' = 'new';

  constructor(client: NvmcClient, { gl, session, log, width, height }: NvmcClientHostOptions) {
    this.client = client;
    this.session = session;
    this.ui = {
      gl,
      width,
      height,
      postDrawEvent: () => {
        this.drawPosted = true;
      },
    };
    const self = session.cars().find((car) => car.id === session.playerCarId);
    if (!self) throw new Error(`client: NVMCClient: the session has no player car ${session.playerCarId}`);
    this.game = {
      race: session.race,
      player: player(String(self.id), self.name),
      opponents: {},
      playerAccelerate: false,
      playerBrake: false,
      playerSteerLeft: false,
      playerSteerRight: false,
    };
    client.ui = this.ui;
    client.game = this.game;
    client.log = log;
  }

  /** Initialises the client and announces the cars already in the race. */
  start(): void {
    if (this.phase !== 'new') throw new Error(`client: NVMCClient: start() when already ${this.phase}`);
    this.phase = 'running';
    this.known.add(this.session.playerCarId);
    this.refreshCars();
    this.client.onInitialize?.();
    this.syncPlayers();
  }

  /** One animation frame: joins and leaves, the cars' frames, onAnimate(dt), onDraw if posted, controls. */
  frame(dt: number): void {
    this.running('frame');
    this.syncPlayers();
    this.refreshCars();
    this.drawPosted = false;
    this.client.onAnimate?.(dt);
    if (this.drawPosted) this.client.onDraw?.();
    const game = this.game;
    this.session.setInput({
      throttle: game.playerAccelerate ? 1 : 0,
      brake: game.playerBrake ? 1 : 0,
      // CarInput: −1 full left, +1 full right.
      steer: (game.playerSteerRight ? 1 : 0) - (game.playerSteerLeft ? 1 : 0),
      handbrake: false,
      reset: false,
    });
  }

  keyDown(code: string, event: unknown = null): void {
    this.running('keyDown');
    this.client.onKeyDown?.(bookKeyCode(code), event);
  }

  keyUp(code: string, event: unknown = null): void {
    this.running('keyUp');
    this.client.onKeyUp?.(bookKeyCode(code), event);
  }

  mouseButtonDown(button: number, x: number, y: number, event: unknown = null): void {
    this.running('mouseButtonDown');
    this.client.onMouseButtonDown?.(button, x, y, event);
  }

  mouseButtonUp(button: number, x: number, y: number, event: unknown = null): void {
    this.running('mouseButtonUp');
    this.client.onMouseButtonUp?.(button, x, y, event);
  }

  mouseMove(x: number, y: number, event: unknown = null): void {
    this.running('mouseMove');
    this.client.onMouseMove?.(x, y, event);
  }

  mouseWheel(delta: number, x: number, y: number, event: unknown = null): void {
    this.running('mouseWheel');
    this.client.onMouseWheel?.(delta, x, y, event);
  }

  /** The canvas changed size: `ui.width`/`ui.height` follow, then `onResize`, and a draw is due. */
  resize(width: number, height: number, event: unknown = null): void {
    this.running('resize');
    this.ui.width = width;
    this.ui.height = height;
    this.client.onResize?.(width, height, event);
  }

  /** Ends the client: `onTerminate`, and no more calls. */
  stop(): void {
    if (this.phase !== 'running') return;
    this.phase = 'stopped';
    this.client.onTerminate?.();
  }

  private running(call: string): void {
    if (this.phase !== 'running')
      throw new Error(
        `client: NVMCClient: ${call}() ${this.phase === 'new' ? 'before start()' : 'after stop()'}`,
      );
  }

  /** onPlayerJoin for each car new to the session, onPlayerLeave for each one gone (ids as strings, as the book). */
  private syncPlayers(): void {
    const present = new Set<number>();
    for (const car of this.session.cars()) {
      present.add(car.id);
      if (this.known.has(car.id)) continue;
      this.known.add(car.id);
      const id = String(car.id);
      this.game.opponents[id] = player(id, car.name);
      this.copyCar(this.game.opponents[id], car);
      this.client.onPlayerJoin?.(id);
    }
    for (const id of [...this.known]) {
      if (present.has(id) || id === this.session.playerCarId) continue;
      this.known.delete(id);
      this.client.onPlayerLeave?.(String(id));
      delete this.game.opponents[String(id)];
    }
  }

  private refreshCars(): void {
    for (const car of this.session.cars()) {
      const target =
        car.id === this.session.playerCarId ? this.game.player : this.game.opponents[String(car.id)];
      if (target) this.copyCar(target, car);
    }
  }

  private copyCar(target: NvmcPlayer, car: NvmcSessionCar): void {
    for (let i = 0; i < 16; i++) target.frame[i] = car.frame[i];
    target.speedKmh = car.speed * 3.6;
  }
}

/**
 * Connects a host to the page: keys on the window, mouse on the canvas, the canvas's size, and an
 * animation loop calling `frame(dt)`. Returns the function that disconnects it and stops the client.
 */
export function runNvmcClientInPage(host: NvmcClientHost, canvas: HTMLCanvasElement): () => void {
  const window = canvas.ownerDocument.defaultView!;
  const keyDown = (event: KeyboardEvent) => host.keyDown(event.code, event);
  const keyUp = (event: KeyboardEvent) => host.keyUp(event.code, event);
  const mouseDown = (event: MouseEvent) =>
    host.mouseButtonDown(event.button, event.offsetX, event.offsetY, event);
  const mouseUp = (event: MouseEvent) =>
    host.mouseButtonUp(event.button, event.offsetX, event.offsetY, event);
  const mouseMove = (event: MouseEvent) => host.mouseMove(event.offsetX, event.offsetY, event);
  const wheel = (event: WheelEvent) => host.mouseWheel(event.deltaY, event.offsetX, event.offsetY, event);
  window.addEventListener('keydown', keyDown);
  window.addEventListener('keyup', keyUp);
  canvas.addEventListener('mousedown', mouseDown);
  canvas.addEventListener('mouseup', mouseUp);
  canvas.addEventListener('mousemove', mouseMove);
  canvas.addEventListener('wheel', wheel, { passive: true });
  const resize = new ResizeObserver(() => host.resize(canvas.width, canvas.height, null));
  resize.observe(canvas);
  host.start();
  let last: number | null = null;
  let handle = window.requestAnimationFrame(function tick(timestamp) {
    host.frame(last === null ? 0 : (timestamp - last) / 1000);
    last = timestamp;
    handle = window.requestAnimationFrame(tick);
  });
  return () => {
    window.cancelAnimationFrame(handle);
    resize.disconnect();
    window.removeEventListener('keydown', keyDown);
    window.removeEventListener('keyup', keyUp);
    canvas.removeEventListener('mousedown', mouseDown);
    canvas.removeEventListener('mouseup', mouseUp);
    canvas.removeEventListener('mousemove', mouseMove);
    canvas.removeEventListener('wheel', wheel);
    host.stop();
  };
}
