import type { CarState, Race } from '@nvmc/core';
import { carHeadlights, type SpotLight } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { CameraRig } from './cameras/camera-rig';
import type { RadiosityFigures } from './client-state';
import type { GLContext } from './gl/context';
import type { PlayerInput } from './input/player-input';
import type { CarDrawItems, CarPose, PlacedCar } from './render/car-hierarchy';
import { pickedPaint } from './render/car-paint';
import { nearFarFromBoxes } from './render/culling/near-far';
import type { CameraMatrices, DrawItem, Pass } from './render/frame';
import { describeFrame } from './render/frame-description';
import {
  drawsMirror,
  framePasses,
  framePassNames,
  frameViews,
  type PassRegistry,
  plainerWhileLoading,
  shadowViews,
} from './render/frame-plan';
import { CarImpostorHysteresis } from './render/impostors/car-impostor-hysteresis';
import { FrameLightBuilder, type FrameLights, headlightsOn } from './render/lighting/frame-lights';
import { type MirrorViews, mirrorViews } from './render/mirror/rear-mirror';
import { carFocusDistance } from './render/post/car-focus';
import { jitteredCamera, taaJitter } from './render/post/taa-jitter';
import type { FrameInput, Renderer } from './render/renderer';
import { SceneCuller } from './render/scene-culler';
import { type Session, ticksPerSecond } from './session/session';
import type { Settings } from './settings/settings';
import type { SceneImage } from './test-hook';
import {
  type ClientState,
  type RenderFigures,
  type SessionControl,
  sessionState,
  type TestHookSource,
  type UiState,
} from './test-hook';
import type { ClientTools } from './ui/client-tools';

export interface ClientAppOptions {
  context: GLContext;
  renderer: Renderer;
  /** The client's passes, made on first use; the settings choose which run each frame. */
  passes: PassRegistry;
  session: Session;
  /** The player's controls (keyboard, touch, gamepad), read once a frame. */
  input: PlayerInput;
  /** The race's static geometry. */
  raceItems: readonly DrawItem[];
  /** Every car of the session, placed each frame as a hierarchy on the matrix stack. */
  cars: CarDrawItems;
  /** The book's cameras; the settings' `camera` is the current one. */
  cameras: CameraRig;
  settings: Settings;
  paused: boolean;
  /** HUD, inspector and frame timing (ui/client-tools.ts): called around each animation frame. */
  tools?: ClientTools | null;
  /** Background colour, linear RGB. */
  clearColor?: readonly [number, number, number];
  /** With the `frameGraph` setting on, told the frame's passes (one line each) whenever they change. */
  onFrameGraph?: ((lines: string[]) => void) | null;
  /** The `?car=` model asked for and why it did not load (null: none asked for, or it loaded). */
  carRequest?: { requested: string | null; error: string | null };
  /** The player's screens (race HUD, results): told each animation frame, asked for `state().ui`. */
  screens?: AppScreens | null;
  /** `?frameClock`: milliseconds of race time each animation frame advances (null: the real time between frames). */
  frameClockMs?: number | null;
}

/** The player's screens over the canvas (main.ts makes them): updated once a frame after the draw. */
export interface AppScreens {
  update(session: Session, viewProjection: ArrayLike<number> | null): void;
  state(): UiState;
}

/** Chapter 9's impostors drawn by the frame's passes (a pass that draws them says how many it drew). */
function impostorCounts(passes: readonly Pass[]): RenderFigures['impostors'] {
  let billboards = 0;
  let clouds = 0;
  let meshes = 0;
  let cars = 0;
  let refreshedThisFrame = 0;
  for (const pass of passes) {
    if (pass.name === 'tree-groups')
      refreshedThisFrame += (pass as Pass & { refreshedThisFrame: number }).refreshedThisFrame;
    if (pass.name === 'car-impostors') cars += (pass as Pass & { carsDrawn: number }).carsDrawn;
    if (pass.name === 'billboard-trees')
      billboards += (pass as Pass & { impostorsDrawn: number }).impostorsDrawn;
    if (pass.name === 'cloud-trees') {
      const cloudPass = pass as Pass & { cloudsDrawn: number; meshesDrawn: number };
      clouds += cloudPass.cloudsDrawn;
      meshes += cloudPass.meshesDrawn;
    }
  }
  return { billboards, clouds, meshes, cars, refreshedThisFrame };
}

/** Particles alive in the frame's particle pass (chapter 10), 0 without one. */
function particleCount(passes: readonly Pass[]): number {
  const pass = passes.find((p) => p.name === 'particles') as (Pass & { liveParticles: number }) | undefined;
  return pass?.liveParticles ?? 0;
}

/** True when both poses put the car in the same place (or both are none); compares the frames' numbers. */
function sameCarPose(a: CarPose | null, b: CarPose | null): boolean {
  if (a === b) return true;
  if (a === null || b === null || a.frame.length !== b.frame.length) return false;
  for (let i = 0; i < a.frame.length; i++) if (a.frame[i] !== b.frame[i]) return false;
  return true;
}

/** Time the cameras are given to settle after a jump of the clock (setTime): long enough for every follow. */
const settleSeconds = 10;

/**
 * The running client: advances the session at fixed ticks from real time (unless paused), resizes the
 * canvas to its box at the device's pixel ratio (capped by the settings), and draws each animation
 * frame as the ordered list of passes the settings choose (`render/frame-plan.ts`).
 */
export class ClientApp implements TestHookSource {
  private readonly options: Required<ClientAppOptions>;
  private race: Race;
  private session: Session;
  private culler: SceneCuller;
  private lightBuilder: FrameLightBuilder;
  private readonly headlights: SpotLight[];
  private lastLights: FrameLights | null = null;
  private currentSettings: Settings;
  private lastCamera: CameraMatrices | null = null;
  private readonly figures: RenderFigures = {
    drawCalls: 0,
    triangles: 0,
    objectsDrawn: 0,
    objectsCulled: 0,
    passes: [],
    camera: '',
    targets: [],
    views: [],
    programs: [],
    inspectorDrawCalls: 0,
    inspectorCaption: null,
    postTapsPerPixel: 0,
    lights: { directional: [], point: [], spot: [], area: [] },
    impostors: { billboards: 0, clouds: 0, meshes: 0, cars: 0, refreshedThisFrame: 0 },
    particles: 0,
  };
  /** Where chapter 11's radiosity bake stands (main.ts sets it when the `radiosity` setting loads it). */
  radiosity: () => RadiosityFigures = () => ({
    status: 'off',
    patches: 0,
    iterations: 0,
    residual: 0,
    ms: 0,
  });
  /** The frame graph last described by `onFrameGraph` (its lines); null while the frame graph is off. */
  private describedPasses: string | null = null;
  private frameCount = 0;
  /** True once a frame has been drawn with all of its passes; before, frames may go without some. */
  private wholeFrameDrawn = false;
  /** A whole frame with every pass settled (`Pass.settled`) was drawn: `ready` has resolved. */
  private settledFrameDrawn = false;
  /** Frames drawn with TAA so far: the index of the next jitter offset. */
  private taaFrame = 0;
  /** Which cars are drawn as their impostors, kept from frame to frame (chapter 9, 9.4.2 #2, hysteresis). */
  private readonly carImpostorSwitch = new CarImpostorHysteresis();
  private onWholeFrame: () => void = () => {};
  private onWholeFrameFailed: (error: unknown) => void = () => {};
  private readonly wholeFramePromise = new Promise<void>((done, failed) => {
    this.onWholeFrame = done;
    this.onWholeFrameFailed = failed;
  });
  private lastTimestamp: number | null = null;
  private dirty = true;
  /** Where the ghost car is drawn (ghost/ghosts.ts), null for none. */
  private ghost: CarPose | null = null;
  /** The cars as placed each frame, one object per car kept from frame to frame (no allocation per frame). */
  private readonly placedCars: PlacedCar[] = [];
  /** The cars' ids in the session's order, for the car impostors; kept from frame to frame. */
  private readonly carIds: number[] = [];
  /** Picked paints (`pickedPaint`) by colour: a colour is parsed once, not every frame. */
  private readonly paints = new Map<string, ReturnType<typeof pickedPaint>>();
  /** Called after each animation frame's work (`onEveryFrame`): the page's one animation-frame callback. */
  private readonly frameListeners: (() => void)[] = [];

  constructor(options: ClientAppOptions) {
    this.options = {
      clearColor: [0.114, 0.129, 0.153],
      tools: null,
      frameClockMs: null,
      onFrameGraph: null,
      carRequest: { requested: null, error: null },
      screens: null,
      ...options,
    };
    this.session = options.session;
    this.session.setPaused(options.paused);
    this.race = options.session.race;
    this.currentSettings = { ...options.settings };
    this.culler = new SceneCuller([...options.raceItems, ...options.cars.items]);
    this.lightBuilder = new FrameLightBuilder(this.race);
    this.headlights = carHeadlights(options.cars.model.box);
    options.cameras.select(this.currentSettings.camera, { immediately: true });
    // A restored context starts blank: draw again even when paused.
    options.context.onRestored(() => {
      this.dirty = true;
    });
  }

  get tools(): ClientTools | null {
    return this.options.tools;
  }

  /** Local/server switching for window.nvmc (main.ts sets it). */
  sessions: SessionControl | null = null;

  /**
   * Shows another session from the next frame on (local play ↔ a server, without reloading). A
   * session on another race comes with that race's geometry and cameras.
   */
  replaceSession(session: Session, scene?: { raceItems: readonly DrawItem[]; cameras: CameraRig }): void {
    this.session = session;
    if (session.race !== this.race) this.lightBuilder = new FrameLightBuilder(session.race);
    this.race = session.race;
    if (scene) {
      this.options.raceItems = scene.raceItems;
      this.options.cameras = scene.cameras;
      this.culler = new SceneCuller([...scene.raceItems, ...this.options.cars.items]);
      scene.cameras.select(this.currentSettings.camera, { immediately: true });
    }
    this.dirty = true;
  }

  /** New geometry for the same race (the normals setting changed): drawn from the next frame on. */
  replaceRaceItems(raceItems: readonly DrawItem[]): void {
    this.options.raceItems = raceItems;
    this.culler = new SceneCuller([...raceItems, ...this.options.cars.items]);
    this.dirty = true;
  }

  /** Draws a frame at the next animation frame even when paused (the inspector changed). */
  redraw(): void {
    this.dirty = true;
  }

  /** The settings the client draws with now. */
  get settings(): Settings {
    return { ...this.currentSettings };
  }

  /** Applies new settings (panel, URL, camera keys); the next frame uses them. */
  setSettings(settings: Settings): void {
    const rig = this.options.cameras;
    rig.setTransitionSeconds(settings.cameraTransitionSeconds);
    if (settings.camera !== rig.current.name) rig.select(settings.camera);
    for (const camera of rig.cameras)
      if ('fovY' in camera) camera.fovY = (settings.fovDegrees * Math.PI) / 180;
    this.currentSettings = { ...settings };
    this.dirty = true;
  }

  /** A key for the cameras (number keys switch, Q/E/L/U/W/A/S/D drive the current one); true when used. */
  onKeyDown(code: string): boolean {
    const used = this.options.cameras.onKeyDown(code);
    if (used) this.dirty = true;
    return used;
  }

  onKeyUp(code: string): void {
    this.options.cameras.onKeyUp(code);
  }

  /** A drag over the canvas (photographer looks around, observer's trackball). */
  onMouseDrag(dx: number, dy: number, x: number, y: number, width: number, height: number): void {
    this.options.cameras.onMouseDrag(dx, dy, x, y, width, height);
    this.dirty = true;
  }

  readScenePixel(x: number, y: number): [number, number, number, number] {
    const { context, renderer } = this.options;
    const scene = renderer.pool.get('scene');
    if (!scene)
      throw new Error(
        'client: readScenePixel: the last frame had no lit scene target (chapter 6, lighting on)',
      );
    if (
      !Number.isInteger(x) ||
      !Number.isInteger(y) ||
      x < 0 ||
      y < 0 ||
      x >= scene.width ||
      y >= scene.height
    )
      throw new Error(
        `client: readScenePixel(${x}, ${y}) is outside the ${scene.width}×${scene.height} scene`,
      );
    const gl = context.gl;
    context.state.bindFramebuffer(scene.framebuffer().framebuffer);
    const texel = new Float32Array(4);
    gl.readPixels(x, scene.height - 1 - y, 1, 1, gl.RGBA, gl.FLOAT, texel);
    return [texel[0], texel[1], texel[2], texel[3]];
  }

  /** The whole scene target of the last frame, read back at once (rows from the top); `attachment` 1 and
   * on are chapter 10's normal, velocity and ambient buffers (render/post/scene-buffers.ts). */
  readSceneImage(attachment = 0): SceneImage {
    const { context, renderer } = this.options;
    const scene = renderer.pool.get('scene');
    if (!scene)
      throw new Error(
        'client: readScenePixels: the last frame had no lit scene target (chapter 6, lighting on)',
      );
    const { width, height } = scene;
    if (!Number.isInteger(attachment) || attachment < 0 || attachment >= scene.colors.length)
      throw new Error(
        `client: readScenePixels: the scene target has ${scene.colors.length} colour attachments, not ${attachment + 1}`,
      );
    const gl = context.gl;
    context.state.bindFramebuffer(scene.framebuffer().framebuffer);
    const bottomUp = new Float32Array(width * height * 4);
    gl.readBuffer(gl.COLOR_ATTACHMENT0 + attachment);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, bottomUp);
    gl.readBuffer(gl.COLOR_ATTACHMENT0);
    const data = new Float32Array(bottomUp.length);
    const row = width * 4;
    for (let y = 0; y < height; y++)
      data.set(bottomUp.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    return { width, height, data };
  }

  /** True when the headlights shone in the last frame (the F key switches them to the other state). */
  headlightsShining(): boolean {
    return this.lastLights !== null && headlightsOn(this.currentSettings, this.lastLights.night);
  }

  /**
   * Calls `listener` once every animation frame, after the frame is drawn (the sound and the ghost
   * follow the race so): one animation-frame callback for the whole page rather than one each. A
   * listener that throws is reported as an uncaught error would be, and the frames go on.
   */
  onEveryFrame(listener: () => void): void {
    this.frameListeners.push(listener);
  }

  /** Starts the animation loop; resolves once the first frame is on the canvas. */
  start(): Promise<void> {
    return new Promise((firstFrame, failed) => {
      const tick = (timestamp: number) => {
        try {
          this.animate(timestamp);
        } catch (error) {
          // Programs compile on first use: a shader error shows up in the first frame that draws it.
          failed(error);
          this.onWholeFrameFailed(error);
          throw error;
        }
        if (this.frameCount > 0) firstFrame();
        requestAnimationFrame(tick);
        for (const listener of this.frameListeners) {
          try {
            listener();
          } catch (error) {
            reportError(error);
          }
        }
      };
      requestAnimationFrame(tick);
    });
  }

  frames(): number {
    return this.frameCount;
  }

  /** Resolves once a frame has been drawn with every pass its settings ask for, each settled (see `draw`). */
  wholeFrame(): Promise<void> {
    return this.wholeFramePromise;
  }

  setTime(time: number): void {
    if (!this.session.canSeek)
      throw new Error(`client: setTime: a ${this.session.kind} session's clock cannot be moved`);
    const input = this.options.input;
    const target = Math.round(time * ticksPerSecond);
    if (input.autopiloted && target > this.session.tick) {
      // The autopilot decides every tick, as the world's bots do: a fast-forward is raced, not coasted.
      while (this.session.tick < target) {
        this.session.setInput(input.update(1 / ticksPerSecond));
        this.session.seek((this.session.tick + 1) / ticksPerSecond);
      }
    } else {
      this.session.setInput(input.input());
      this.session.seek(time);
    }
    this.options.cameras.update(settleSeconds, this.cameraTarget());
    this.draw();
    this.options.screens?.update(this.session, this.lastCamera?.viewProjection ?? null);
  }

  /** Tells the player's screens the race as it is now, without waiting for the next frame (one was added). */
  updateScreens(): void {
    this.options.screens?.update(this.session, this.lastCamera?.viewProjection ?? null);
  }

  /** What the renderer did in the last frame: draw calls, triangles, objects drawn and culled, passes. */
  renderFigures(): RenderFigures {
    return {
      ...this.figures,
      radiosity: this.radiosity(),
      passes: [...this.figures.passes],
      targets: this.figures.targets.map((t) => ({ ...t, formats: [...t.formats] })),
      views: this.figures.views.map((v) => ({ ...v })),
      programs: [...this.figures.programs],
      impostors: { ...this.figures.impostors },
      lights: {
        directional: this.figures.lights.directional.map((l) => ({ ...l })),
        point: this.figures.lights.point.map((l) => ({ ...l })),
        spot: this.figures.lights.spot.map((l) => ({ ...l })),
        area: this.figures.lights.area.map((l) => ({ ...l })),
      },
    };
  }

  state(): ClientState {
    const { input, context } = this.options;
    const session = this.session;
    const camera = this.lastCamera ?? this.cameraMatrices();
    return {
      ...sessionState(session),
      input: input.input(),
      camera: {
        view: [...camera.view],
        projection: [...camera.projection],
        viewProjection: [...camera.viewProjection],
      },
      clearColor: [...this.options.clearColor],
      canvas: { width: context.canvas.width, height: context.canvas.height },
      frames: this.frameCount,
      settings: this.settings,
      render: this.renderFigures(),
      carModel: {
        source: this.options.cars.model.source,
        ...this.options.carRequest,
        bodyPieces: this.options.cars.model.body.length,
        wheels: this.options.cars.model.wheels.length,
      },
      ...(this.options.screens ? { ui: this.options.screens.state() } : {}),
    };
  }

  private animate(timestamp: number): void {
    this.options.tools?.frameStart(timestamp);
    const realElapsed = this.lastTimestamp === null ? 0 : timestamp - this.lastTimestamp;
    const elapsed = this.lastTimestamp === null ? 0 : (this.options.frameClockMs ?? realElapsed);
    this.lastTimestamp = timestamp;
    if (this.resizeCanvas()) this.dirty = true;
    // The key ramps follow real time even when paused, so a test can hold a key and then seek.
    this.session.setInput(this.options.input.update(elapsed / 1000));
    const simulationStart = performance.now();
    if (!this.session.paused) {
      // Fixed ticks from real time (book: 60 steps a second); the session keeps the remainder.
      this.session.advance(elapsed / 1000, timestamp);
      this.dirty = true;
    }
    const simulationMs = performance.now() - simulationStart;
    const rig = this.options.cameras;
    const wasGliding = rig.transitioning;
    rig.update(elapsed / 1000, this.cameraTarget());
    if (wasGliding || rig.transitioning) this.dirty = true;
    // TAA's picture changes every frame (another jitter, one more frame in its average), paused or not.
    if (this.currentSettings.antialiasing === 'taa') this.dirty = true;
    // Paused, the picture only changes on resize, input or setTime: don't redraw the same frame.
    const drawStart = performance.now();
    const drew = this.dirty && this.draw();
    const drawMs = performance.now() - drawStart;
    this.options.screens?.update(this.session, this.lastCamera?.viewProjection ?? null);
    this.options.tools?.frameEnd(drew, { simulationMs, drawMs });
  }

  /** What the cameras follow: the player's car. */
  private cameraTarget(): { frame: ArrayLike<number> } {
    return { frame: this.session.playerCar.frame };
  }

  /** Matches the drawing buffer to the canvas's size on the page (HiDPI, capped); true if it changed. */
  private resizeCanvas(): boolean {
    const canvas = this.options.context.canvas;
    const scale = Math.min(window.devicePixelRatio || 1, this.currentSettings.devicePixelRatioCap);
    const width = Math.max(1, Math.round(canvas.clientWidth * scale));
    const height = Math.max(1, Math.round(canvas.clientHeight * scale));
    if (canvas.width === width && canvas.height === height) return false;
    canvas.width = width;
    canvas.height = height;
    return true;
  }

  /** The current camera's matrices for the canvas's aspect, near and far from the scene's bounds. */
  private cameraMatrices(): CameraMatrices {
    const { width, height } = this.options.context.canvas;
    const sceneBox = this.culler.sceneBounds;
    return this.options.cameras.matrices(width / height, (view) => nearFarFromBoxes(view, [sceneBox]));
  }

  /**
   * Shows the ghost car there (a translucent car in the scene: blended after the opaque, depth-tested,
   * casting no shadow), or none; the next animation frame draws it, paused or not.
   */
  setGhost(pose: CarPose | null): void {
    if (sameCarPose(pose, this.ghost)) return;
    this.ghost = pose;
    this.dirty = true;
  }

  /** Draws the frame; false when it could not (context lost, or its passes still loading). */
  private draw(): boolean {
    const { context, renderer, cars } = this.options;
    if (context.isLost) return false;
    const cameraName = this.options.cameras.current.name;
    // A pass is loaded the first time a frame needs it (render/frame-plan.ts): draw once it is here.
    const registry = this.options.passes;
    const onLoaded = () => {
      this.dirty = true;
    };
    let settings = this.currentSettings;
    const wanted = framePassNames(settings, cameraName);
    // At start-up the race shows before the passes that only embellish it are here: the first frame
    // asks only for its plain picture's passes (what the page loads before it is the start bundle), the
    // next ones for all, drawn plain until they are in.
    const whole =
      this.frameCount > 0 || wanted.every(registry.has) ? registry.ready(wanted, onLoaded) : false;
    if (!whole) {
      if (this.wholeFrameDrawn) return false;
      settings = plainerWhileLoading(settings, registry.has);
      if (!registry.ready(framePassNames(settings, cameraName), onLoaded)) return false;
    }
    this.resizeCanvas();
    const { width, height } = context.canvas;
    const camera = this.options.tools?.cameraOverride(width / height) ?? this.cameraMatrices();
    // TAA (beyond the book): the scene's camera shifted by a sub-pixel Halton offset, another each frame.
    const jitter = settings.antialiasing === 'taa' && settings.lighting ? taaJitter(this.taaFrame++) : null;
    const drawn = jitter ? jitteredCamera(camera, jitter, width, height) : camera;
    const sessionCars = this.session.cars();
    cars.place(this.placeCars(sessionCars), { animateWheels: settings.carHierarchy }, this.ghost);
    const lit = settings.lighting && settings.scene === 'race';
    const lights = lit
      ? this.lightBuilder.build(settings, camera.view, {
          bodies: cars.bodyMatrices,
          headlights: this.headlights,
        })
      : null;
    this.lastLights = lights;
    const passes: Pass[] = framePasses(this.options.passes.get, settings, cameraName);
    if (this.options.tools) passes.push(this.options.tools.inspector);
    renderer.render(
      {
        width,
        height,
        settings,
        clearColor: this.options.clearColor,
        lights,
        // Depth of field keeps the player's car sharp in every camera (book 10.1.2); the setting's
        // distance in the driver's seat.
        jitter: jitter ?? undefined,
        focusDistance:
          carFocusDistance(camera.view, this.session.playerCar.frame) ??
          this.options.cameras.current.focusDistance?.() ??
          undefined,
        player: { speedKmh: Math.hypot(...this.session.playerCar.linearVelocity) * 3.6, cameraName },
        // The running text (chapter 7) scrolls by the race's clock, which comes with the effects' input.
        effects: settings.particles || settings.runningText ? this.particleInput(settings) : null,
        views: [
          ...frameViews(settings, cameraName, drawn, {
            mirror: this.mirrorViews(settings),
            carPosition: this.session.playerCar.frame.slice(12, 15),
            cars: {
              bodies: cars.bodyMatrices,
              ids: this.carIds,
              hysteresis: this.carImpostorSwitch,
              box: cars.model.box,
              heightPixels: height,
            },
          }),
          ...shadowViews(passes, settings, camera, lights, this.culler.sceneBounds),
        ],
        culler: settings.scene === 'race' ? this.culler : null,
      },
      passes,
    );
    this.describeFrameOnChange();
    const figures = renderer.lastFrame;
    const cameraView = figures.views.find((view) => view.name === 'camera');
    Object.assign(this.figures, {
      drawCalls: figures.drawCalls,
      triangles: figures.triangles,
      objectsDrawn: cameraView?.objectsDrawn ?? 0,
      objectsCulled: cameraView?.objectsCulled ?? 0,
      passes: passes.map((pass) => pass.name),
      camera: cameraName,
      targets: figures.targets,
      views: figures.views,
      programs: figures.programs,
      inspectorDrawCalls: figures.toolDrawCalls,
      inspectorCaption: this.options.tools?.inspector.caption ?? null,
      postTapsPerPixel: passes.reduce((sum, pass) => sum + (pass.tapsPerPixel ?? 0), 0),
      lights: lights ? lights.list : { directional: [], point: [], spot: [], area: [] },
      impostors: impostorCounts(passes),
      particles: particleCount(passes),
    });
    this.lastCamera = camera;
    // The first whole frame ends start-up; `ready` waits on for the passes that build their picture
    // over frames (the image-based light's first complete pre-filter), so what it shows is final.
    if (whole) this.wholeFrameDrawn = true;
    const settled = whole && passes.every((pass) => pass.settled?.() ?? true);
    if (settled && !this.settledFrameDrawn) {
      this.settledFrameDrawn = true;
      this.onWholeFrame();
    }
    this.frameCount++;
    // A plain start-up frame is drawn again until the whole one can be, and until it is settled.
    this.dirty = !settled;
    return true;
  }

  /** The session's cars as the car hierarchy places them (and their ids in `carIds`), in reused objects. */
  private placeCars(sessionCars: readonly CarState[]): readonly PlacedCar[] {
    const playerId = this.session.playerCarId;
    const placed = this.placedCars;
    placed.length = sessionCars.length;
    this.carIds.length = sessionCars.length;
    for (let k = 0; k < sessionCars.length; k++) {
      const car = sessionCars[k];
      const colour = this.session.carColour(car.id);
      let paint = colour ? this.paints.get(colour) : null;
      if (colour && !paint) {
        paint = pickedPaint(colour);
        this.paints.set(colour, paint);
      }
      const into = placed[k] ?? {
        id: 0,
        player: false,
        paint: null,
        frame: car.frame,
        steerAngle: 0,
        wheelSpin: 0,
      };
      into.id = car.id;
      into.player = car.id === playerId;
      into.paint = paint ?? null;
      into.frame = car.frame;
      into.steerAngle = car.steerAngle;
      into.wheelSpin = car.wheelSpin;
      placed[k] = into;
      this.carIds[k] = car.id;
    }
    return placed;
  }

  /** What the particles are made from (chapter 10): the clock, the rain, the cars. */
  private particleInput(settings: Settings): FrameInput['effects'] {
    const session = this.session;
    return {
      time: session.time,
      seed: session.seed,
      rain: settings.rain >= 0 ? settings.rain : this.race.environment.weather.rainStrength,
      playerCarId: session.playerCarId,
      cars: session.cars(),
    };
  }

  /** The rear mirror's views from the driver's eye in the player's car (book 7.6), when the frame has it. */
  private mirrorViews(settings: Settings): MirrorViews | null {
    if (!drawsMirror(settings)) return null;
    const driver = this.options.cameras.cameras.find((c) => c.name === 'driver');
    if (!driver) return null;
    return mirrorViews(driver.viewMatrix(mat4.create()), this.cameraTarget().frame);
  }

  /** Prints the frame graph when the `frameGraph` setting is on and the passes differ from the last print. */
  private describeFrameOnChange(): void {
    if (!this.currentSettings.frameGraph) {
      this.describedPasses = null;
      return;
    }
    const declarations = this.options.renderer.lastDeclarations;
    if (!declarations) return;
    const lines = describeFrame(declarations);
    const names = lines.join('\n');
    if (names === this.describedPasses) return;
    this.describedPasses = names;
    this.options.onFrameGraph?.(lines);
  }
}
