import {
  Autopilot,
  type CarInput,
  type DrivingKeys,
  loadPhysics,
  neutralInput,
  type Race,
  RaceError,
  raceIssueLines,
} from '@nvmc/core';
import { type AppScreens, ClientApp } from './app';
import { createBookCameras } from './cameras/book-cameras';
import { CameraRig } from './cameras/camera-rig';
import { chooseCar } from './car/choose-car';
import type { GameExtras } from './game/game-extras';
import { GLContext, NoWebGL2Error } from './gl/context';
import { ShaderError } from './gl/program';
import { readGamepad } from './input/gamepad';
import { drivingKeysFrom, drivingKeysOfControls, Keyboard } from './input/keyboard';
import { PlayerInput } from './input/player-input';
import { hasTouchScreen, TouchControls } from './input/touch-controls';
import type { OnlineLobby } from './lobby/online-lobby';
import type { PhotoMode } from './photo/photo-mode';
import { readRaceFile } from './race/read-race-file';
import { CarDrawItems } from './render/car-hierarchy';
import type { DrawItem } from './render/frame';
import { PassRegistry } from './render/frame-plan';
import { InspectorPass } from './render/passes/inspector-pass';
import { type RaceNormals, raceDrawItems } from './render/race-draw-items';
import { Renderer } from './render/renderer';
import type { ReplayViewer } from './replay/replay-viewer';
import { LocalSession, type LocalSessionOptions } from './session/local-session';
import type { Session } from './session/session';
import { connectRemote, roomIdOf, SessionOwner, serverAddress } from './session/session-owner';
import { rememberSettings, startSettings } from './settings/remembered-settings';
import type { Settings } from './settings/settings';
import type { SettingsPanel } from './settings/settings-panel';
import { writeSettingsTo } from './settings/url-settings';
import { firstFrameMark, installTestHook, type TestHookSource } from './test-hook';
import { showCarWarning } from './ui/car-warning';
import { ChapterCard } from './ui/chapter-card';
import { ClientTools } from './ui/client-tools';
import { type ClientErrorKind, showErrorOverlay } from './ui/error-overlay';
import { autopilotKey, isClientKey, logPanelKey, photoKey } from './ui/hotkeys';
import { fillHudFigures } from './ui/hud-figures';
import { InspectorCaption } from './ui/inspector-caption';
import { LogPanel } from './ui/log-panel';
import { pickedColour, readProfile, rememberProfile } from './ui/player-profile';
import type { RaceHud } from './ui/race-hud';
import { ResultsScreen } from './ui/results-screen';
import { screenshotFileName } from './ui/screenshot';
import { StartScreen } from './ui/start-screen';
import { parseClientParams } from './url-params';

/** A repository viewer's address for the chapter card's source files (vite.config.ts, NVMC_SOURCE_URL). */
declare const __NVMC_SOURCE_URL__: string;

/** The page's localStorage, or null where the browser refuses it. */
function pageStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** A start-up failure with the kind the error overlay shows. */
class ClientFailure extends Error {
  readonly kind: ClientErrorKind;
  constructor(kind: ClientErrorKind, message: string) {
    super(message);
    this.kind = kind;
  }
}

function element<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new ClientFailure('internal', `client: the page has no #${id}`);
  return found as T;
}

/** Fetches and parses `races/<name>.json` from the server that served the page. */
async function loadRace(name: string): Promise<Race> {
  const url = `races/${name}.json`;
  let response: Response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new ClientFailure('race', `race: ${url}: ${(error as Error).message}`);
  }
  if (!response.ok)
    throw new ClientFailure(
      'race',
      `race: ${url}: HTTP ${response.status} (is there a race named "${name}"?)`,
    );
  try {
    return (await readRaceFile(await response.text(), { fileName: name })).race;
  } catch (error) {
    throw new ClientFailure('race', `${url}:\n${(error as Error).message}`);
  }
}

/** The book's client 4.0: the race from above, the player's car driven with W/A/S/D or the arrows. */
async function start(log: LogPanel): Promise<TestHookSource> {
  const parsed = parseClientParams(window.location.search);
  if (!parsed.ok) throw new ClientFailure('url', parsed.errors.join('\n'));
  const params = parsed.params;
  // A page opened with no parameters is a new player's: the start screen over a live race. Any
  // parameter (a chapter, a race, a test's fixed time) jumps straight into the race, as links always did.
  const startScreenFirst = window.location.search === '';
  // The URL's settings when it names any, else those the player left last time (settings/remembered-settings.ts).
  const storage = pageStorage();
  const initial = startSettings(new URLSearchParams(window.location.search), storage);
  if (!initial.result.ok) throw new ClientFailure('url', initial.result.errors.join('\n'));
  const settings: Settings = initial.result.settings;
  // The log panel shows in the chapter presets that teach with it and under a book client (its
  // this.log); the game opens without it (` toggles it).
  log.element.hidden = !settings.logPanel && params.client === null;
  if (initial.dropped)
    log.log(`settings: the remembered settings no longer read, dropped: ${initial.dropped}`);
  if (initial.source === 'remembered') {
    const query = writeSettingsTo(new URLSearchParams(window.location.search), settings);
    history.replaceState(null, '', query ? `?${query}` : window.location.pathname);
    log.log(`settings: as you left them${query ? ` (?${query})` : ''}; a URL naming settings wins`);
  }
  log.log(
    `chapter ${settings.chapter}: ${settings.scene === 'triangle' ? 'the first triangle' : 'the race'}`,
  );

  let context: GLContext;
  try {
    context = new GLContext(element<HTMLCanvasElement>('nvmc-canvas'));
  } catch (error) {
    if (error instanceof NoWebGL2Error) throw new ClientFailure('webgl2', error.message);
    throw error;
  }
  log.log(`WebGL2: ${context.gl.getParameter(context.gl.VERSION)}`);

  const renderer = new Renderer(context);
  // Passes are made, and their programs compiled, the first frame that uses them.
  const passes = new PassRegistry(context);

  log.log(`loading race "${params.race}"…`);
  // The race a local session is made on: the URL's, or a race file opened from the start screen.
  let race = await loadRace(params.race);
  let profile = readProfile(storage);
  log.log(
    `race "${race.name}" loaded: ${race.track.leftCurb.length} curb points, ${race.tunnels.length} tunnels, ` +
      `${race.buildings.length} buildings, ${race.trees.length} trees, ${race.lamps.length} lamps`,
  );

  const localOptions = (): LocalSessionOptions => ({
    race,
    seed: params.seed,
    carModel: params.model,
    bots: params.bots,
    laps: params.laps,
    botSkill: params.botSkill,
    countdownTicks: params.countdown * 60,
    playerName: profile.name,
    playerColour: pickedColour(storage),
  });
  const remoteOptions = () => ({
    // The name the start screen remembers (ui/player-profile.ts); the server cleans and cuts it.
    name: profile.name.trim() || 'Player',
    colour: pickedColour(storage),
    netsim: params.netsim,
    storage: window.sessionStorage,
    log: (message: string) => log.log(message),
  });
  if (params.netsim)
    log.log(
      `netsim: ${params.netsim.latencyMs} ms ± ${params.netsim.jitterPercent} % each way on the server socket`,
    );
  // The session the frame shows; switching (window.nvmc.connect / playLocal) replaces it.
  let session: Session;
  if (params.server) {
    const url = serverAddress(params.server, window.location);
    log.log(`connecting to ${url}${params.room ? ` room ${params.room}` : ' (quick join)'}…`);
    try {
      session = await connectRemote({ ...remoteOptions(), url, roomId: params.room });
    } catch (error) {
      throw new ClientFailure('race', `server: ${(error as Error).message}`);
    }
  } else {
    const local = new LocalSession(localOptions());
    log.log(`local race: ${params.model} cars, ${params.bots} bots, ${params.laps} laps`);
    // A start later than 0 is simulated now, so the physics library is needed before the first frame.
    if (params.time > 0) await loadPhysics();
    local.seek(params.time);
    if (params.time > 0)
      log.log(`simulated to t = ${local.time.toFixed(3)} s (${local.tick} ticks, no input)`);
    if (params.paused)
      log.log('paused (?paused=1): the simulation advances only through window.nvmc.setTime');
    session = local;
  }

  if (params.client) {
    // ?client=<name>: a client in the book's NVMCClient shape draws instead of the app (book-clients/).
    log.log(`book client "${params.client}" (book-clients/${params.client}.ts) runs on the session`);
    try {
      // The book clients and their host are loaded only for ?client= (a chunk of their own); they step
      // the session from their first frame, so the physics library comes with them.
      const [{ runBookClient }] = await Promise.all([
        import('./book-clients/run-book-client'),
        loadPhysics(),
      ]);
      return await runBookClient({
        name: params.client,
        canvas: element<HTMLCanvasElement>('nvmc-canvas'),
        gl: context.gl,
        session,
        settings,
        log: (message) => log.log(message),
      });
    } catch (error) {
      // The client's own shader or handler failed: its message names the client and the stage.
      const message = (error as Error).message;
      throw new ClientFailure(/does not (compile|link)/.test(message) ? 'shader' : 'internal', message);
    }
  }

  // The car every car of the race wears: ?car=URL's model, or the built-in one (with a banner saying why).
  const car = await chooseCar(params.car, window.location.href, (line) => log.log(line));
  if (car.error !== null) {
    log.log(car.error, 'error');
    if (car.requested !== null) showCarWarning(document, car.error);
  }
  log.log(`car: ${car.model.source}`);
  if (settings.scene === 'lab') {
    // ?scene=lab: the material lab (chapter 6) draws instead of the race (a chunk of its own).
    const { runLab } = await import('./lab/run-lab');
    return await runLab({
      canvas: element<HTMLCanvasElement>('nvmc-canvas'),
      context,
      renderer,
      passes,
      session,
      carModel: car.model,
      settings,
      paused: params.paused,
      log: (message) => log.log(message),
      onSettings: (next) => {
        const query = writeSettingsTo(new URLSearchParams(window.location.search), next);
        // Leaving the lab for the race (or the triangle) is a page of its own.
        if (next.scene !== 'lab') window.location.assign(`?${query}`);
        else history.replaceState(null, '', `?${query}`);
      },
    });
  }

  const keyboard = new Keyboard(window, {
    onKey: (code, down, control) => log.log(`key ${down ? 'down' : 'up'}: ${code} (${control})`),
  });
  const canvas = element<HTMLCanvasElement>('nvmc-canvas');
  const touch =
    hasTouchScreen(window) && canvas.parentElement ? new TouchControls(canvas.parentElement) : null;
  const cameraKeys = new Set<string>();
  // ?autopilot=1 and the O key: the core's bot drives the player's car through the input path of the keys.
  const autopilot = {
    // The start screen's race behind it is an attract mode: the bot drives the player's car too.
    on: params.autopilot || startScreenFirst,
    pilot: null as { session: Session; driver: Autopilot } | null,
    decide(): CarInput {
      if (session.raceStatus().phase !== 'racing') return { ...neutralInput };
      // A fresh mind for each race (Race again makes a new session).
      if (this.pilot?.session !== session)
        this.pilot = { session, driver: new Autopilot(session.race, { seed: params.seed }) };
      return this.pilot.driver.input(session.playerCar, session.cars());
    },
  };
  if (params.autopilot) log.log('autopilot (?autopilot=1): the bot drives your car; O gives it back');
  window.addEventListener('keydown', (event) => {
    if (event.code !== autopilotKey || !isClientKey(event)) return;
    autopilot.on = !autopilot.on;
    log.log(autopilot.on ? 'autopilot on: the bot drives your car' : 'autopilot off: you drive');
  });
  const input = new PlayerInput({
    autopilot,
    // Keys the current camera took (the observer flies with W/A/S/D) do not drive the car as well.
    keys: () => withoutKeys(keyboard.keys(), cameraKeys),
    touch: touch ? () => drivingKeysOfControls(touch.held()) : undefined,
    gamepad: () => readGamepad(navigator),
  });
  window.addEventListener('blur', () => {
    input.release();
    cameraKeys.clear();
  });
  // Set once the app exists: the rig reports its first selection while the app is being made.
  let started: ClientApp | undefined;
  // The settings panel (lil-gui) is made after the first frame (below): the start bundle does not hold it.
  let panel: SettingsPanel | null = null;
  let photo: PhotoMode | null = null;
  // The chapter card (C): what this preset is, its book sections, keys, switches and source files.
  const card = new ChapterCard(document, {
    sourceBaseUrl: typeof __NVMC_SOURCE_URL__ === 'string' ? __NVMC_SOURCE_URL__ : '',
    storage,
  });
  card.showChapter(settings.chapter);
  const cameraRig = (shown: Race) =>
    new CameraRig(
      createBookCameras(shown, {
        fovY: (settings.fovDegrees * Math.PI) / 180,
        // With depth of field (chapter 10) the lens focuses on the car: the photographer stands by the start, on it.
        photographerLocked: settings.depthOfField,
      }),
      {
        transitionSeconds: settings.cameraTransitionSeconds,
        // Number keys and the HUD menu switch cameras: the settings, the panel and the URL follow.
        onSelect: (camera) => {
          if (started && started.settings.camera !== camera.name)
            applySettings({ ...started.settings, camera: camera.name as Settings['camera'] });
        },
      },
    );
  const cameras = cameraRig(session.race);
  // The inspector's caption over its picture: the buffer, its format, what the colours mean.
  const inspectorCaption = new InspectorCaption(canvas);
  // HUD (H), inspector (I), screenshot (P), pause (Esc): ui/client-tools.ts.
  const tools = new ClientTools(
    {
      raceName: session.race.id,
      raceBox: session.race.bbox,
      time: () => session.time,
      isPaused: () => session.paused,
      setPaused: (paused) => {
        session.setPaused(paused);
        app.redraw();
      },
      requestRedraw: () => app.redraw(),
      onInspectorChange: (target) => {
        if (target === null || target === 'depth' || target === 'stencil' || target === 'color')
          applySettings({ ...app.settings, inspector: target ?? 'none' });
      },
      cameras: cameras.cameras,
      selectCamera: (name) => cameras.select(name),
      fillFigures: (figures) => fillHudFigures(figures, session, app.renderFigures()),
      log: (message) => log.log(message),
    },
    context,
    new InspectorPass({
      selected: settings.inspector === 'none' ? null : settings.inspector,
      onCaption: (text) => inspectorCaption.show(text),
      onPictureReady: () => app.redraw(),
    }),
    { hudVisible: settings.hud },
  );
  // The player's screens over the race: the race HUD, and the results once the player has finished.
  const screensParent = element<HTMLElement>('nvmc-client');
  // The race HUD (ui/race-hud.ts, with its minimap) is a chunk of its own, in place just after the first
  // frame (before `ready`), so the start bundle does not carry it.
  let raceHud: RaceHud | null = null;
  const results = new ResultsScreen(screensParent, {
    raceAgain: () => {
      void owner.playLocal().catch((error: Error) => log.log(error.message, 'error'));
    },
    watchReplay: () => {
      if (!(session instanceof LocalSession)) return;
      const recorded = session.replay();
      void replayViewerNow().then((viewer) => viewer.watch(recorded, `${session.race.id} race`));
    },
    // The page without its parameters: the start of the game, as a new player opens it.
    backToStart: () => window.location.assign(window.location.pathname),
  });
  const startScreen = new StartScreen(screensParent, profile, {
    raceNow: (choice, chosen) => {
      rememberProfile(storage, chosen);
      const query = new URLSearchParams({
        race: choice.race,
        laps: String(choice.laps),
        bots: String(choice.bots),
        botSkill: String(choice.botSkill),
        model: choice.model,
      });
      window.location.assign(`${window.location.pathname}?${query}`);
    },
    openRaceFile: (file) => void openRaceFile(file),
    openReplayFile: (file) => void openReplayFile(file),
    profileChanged: (changed) => {
      rememberProfile(storage, changed);
      profile = readProfile(storage);
      // The car behind the start screen takes the colour at once.
      if (session instanceof LocalSession) session.setPlayerColour(pickedColour(storage));
    },
  });
  startScreen.visible = startScreenFirst;
  /** A race file from the picker or dropped on the page: validated as `nvmc validate` does, then raced. */
  async function openRaceFile(file: File): Promise<void> {
    let opened: Race;
    try {
      opened = (await readRaceFile(await file.text(), { fileName: file.name })).race;
    } catch (error) {
      const message =
        error instanceof RaceError ? raceIssueLines(file.name, error.issues) : (error as Error).message;
      startScreen.showProblem(message.trimEnd());
      log.log(message.trimEnd(), 'error');
      return;
    }
    startScreen.showProblem(null);
    race = opened;
    autopilot.on = params.autopilot;
    await owner.playLocal();
    startScreen.visible = false;
    log.log(`race file ${file.name}: racing "${opened.name}" locally`);
  }
  // The replay viewer (replay/replay-viewer.ts) is a chunk of its own, loaded the first time a replay is opened.
  let replayViewer: ReplayViewer | null = null;
  let lobby: OnlineLobby | null = null;
  async function replayViewerNow(): Promise<ReplayViewer> {
    if (replayViewer) return replayViewer;
    const { ReplayViewer: Viewer } = await import('./replay/replay-viewer');
    replayViewer = new Viewer({
      parent: screensParent,
      session: () => session,
      loadRace,
      show: async (replay) => {
        replay.setPaused(params.paused);
        await owner.show(replay);
        startScreen.showProblem(null);
        startScreen.visible = false;
      },
      problem: (message) => {
        startScreen.showProblem(message);
        startScreen.visible = true;
        log.log(message, 'error');
      },
      close: () => window.location.assign(window.location.pathname),
      log: (message) => log.log(message),
    });
    return replayViewer;
  }
  /** A replay file from the start screen's picker or dropped on the page. */
  async function openReplayFile(file: File): Promise<void> {
    await (await replayViewerNow()).openFile(file);
  }
  window.addEventListener('dragover', (event) => {
    if (startScreen.visible) event.preventDefault();
  });
  window.addEventListener('drop', (event) => {
    if (!startScreen.visible) return;
    event.preventDefault();
    const file = event.dataTransfer?.files[0];
    if (file && /\.nvrp$/i.test(file.name)) void openReplayFile(file);
    else if (file) void openRaceFile(file);
  });
  const screens: AppScreens = {
    update: (shown, viewProjection) => {
      const status = shown.raceStatus();
      const player = shown.playerCar;
      const over = status.phase === 'finished' || player.finishTick >= 0 || player.dnf;
      const watching = shown.kind === 'replay';
      replayViewer?.update(shown);
      results.show(over && !startScreen.visible && !watching ? status.standings : null, shown.playerCarId);
      if (!raceHud) return;
      raceHud.visible = app.settings.scene === 'race' && !results.visible && !startScreen.visible;
      if (!raceHud.visible) return;
      raceHud.update({
        race: shown.race,
        status,
        cars: shown.cars(),
        playerCarId: shown.playerCarId,
        viewProjection,
        canvasWidth: canvas.clientWidth,
        canvasHeight: canvas.clientHeight,
      });
    },
    state: () => ({
      screen: startScreen.visible
        ? 'start'
        : session.kind === 'replay'
          ? 'replay'
          : results.visible
            ? 'results'
            : 'race',
      countdown: raceHud?.visible ? raceHud.state.countdown : null,
      minimap: raceHud?.state.minimap ?? false,
      autopilot: autopilot.on,
      photo: photo?.state ?? null,
      ...extras?.ui(),
      replay: replayViewer?.state(session) ?? null,
      ...(lobby ? { lobby: lobby.state() } : {}),
    }),
  };
  /**
   * The race's draw items; with chapter 7's textures, the textured ones (their code is the textured lit
   * pass's chunk, not the start bundle's) take their place as soon as it loads, before the pass draws.
   */
  function raceItemsFor(race: typeof session.race, s: Settings) {
    const items = withGlassPanel(race, raceDrawItems(context, race, raceNormals(s)), s);
    if (s.textures)
      void import('./render/texturing/textured-lit-pass').then(({ texturedRaceItems }) => {
        if (session.race === race && app.settings.textures)
          app.replaceRaceItems(withBake(race, texturedRaceItems(context, race, items), app.settings));
      });
    return withBake(race, items, s);
  }
  // Chapter 8's glass panel (exercise 8.6.2 #2, `glassPanel`): its item is a chunk of its own with its
  // picture fetched; until it has loaded the race goes without it, then the items are made again with it.
  let glassPanel: {
    race: typeof session.race;
    item: Promise<DrawItem | null>;
    loaded: DrawItem | null;
  } | null = null;
  function withGlassPanel(race: typeof session.race, items: DrawItem[], s: Settings): DrawItem[] {
    if (!s.glassPanel) return items;
    if (glassPanel?.race !== race) {
      const item = import('./render/glass-panel/glass-panel-item').then(({ glassPanelItem }) =>
        glassPanelItem(context, race),
      );
      const entry: NonNullable<typeof glassPanel> = { race, item, loaded: null };
      glassPanel = entry;
      void item.then(
        (loaded) => {
          entry.loaded = loaded;
          if (loaded && glassPanel === entry && session.race === race && app.settings.glassPanel)
            app.replaceRaceItems(raceItemsFor(race, app.settings));
        },
        (error: unknown) => log.log(`glass panel: ${error instanceof Error ? error.message : String(error)}`),
      );
    }
    return glassPanel.loaded ? [...items, glassPanel.loaded] : items;
  }
  /** Settles once the glass panel asked for has loaded (or failed: its error is in the log). */
  function glassPanelLoading(): Promise<unknown> {
    return glassPanel ? glassPanel.item.catch(() => null) : Promise.resolve();
  }
  // Chapter 11's radiosity bake (`?radiosity=1`): its code and worker load only with the setting on.
  let radiosity: import('./radiosity/radiosity-bake').RadiosityFollower | null = null;
  function withBake(race: typeof session.race, items: DrawItem[], s: Settings): DrawItem[] {
    return radiosity ? radiosity.apply(race, items, s) : items;
  }
  async function followRadiosity(s: Settings): Promise<void> {
    if (!radiosity && !s.radiosity) return;
    if (!radiosity) {
      const { RadiosityFollower } = await import('./radiosity/radiosity-bake');
      radiosity ??= new RadiosityFollower(context, app, log, () => raceItemsFor(session.race, app.settings));
    }
    radiosity.follow(session.race, app.settings);
  }
  // Sound, ghosts and the replay viewer (game/game-extras.ts): a chunk of its own, loaded after the first frame.
  let extras: GameExtras | undefined;
  const app: ClientApp = new ClientApp({
    screens,
    context,
    renderer,
    passes,
    session,
    input,
    raceItems: raceItemsFor(session.race, settings),
    cars: new CarDrawItems(context, car.model),
    carRequest: { requested: car.requested, error: car.error },
    cameras,
    settings,
    onFrameGraph: (lines) => {
      log.log('frame graph (the passes of this frame, in order):');
      for (const line of lines) log.log(`  ${line}`);
    },
    paused: params.paused,
    tools,
    frameClockMs: params.frameClock === null ? null : 1000 / params.frameClock,
  });
  started = app;
  // Local play ↔ a server without reloading: a session on another race brings its geometry and cameras.
  const owner = new SessionOwner({
    initial: session,
    localOptions,
    remoteOptions,
    install: (next, previousRace) => {
      const sameRace = next.race === previousRace || next.race.id === previousRace.id;
      app.replaceSession(
        next,
        sameRace
          ? undefined
          : {
              raceItems: raceItemsFor(next.race, app.settings),
              cameras: cameraRig(next.race),
            },
      );
      session = next;
      if (!sameRace && app.settings.radiosity) void followRadiosity(app.settings);
    },
    log: (message) => log.log(message),
  });
  app.sessions = {
    connect: (server, room) => owner.connect(server, room),
    playLocal: () => owner.playLocal(),
    roomId: () => roomIdOf(owner.current),
  };
  /** The one place settings change: the app draws with them, the panel shows them, the URL carries them. */
  function applySettings(next: Settings): void {
    // The panel's inspector choice (the I key cycles the same targets: depth, stencil, colour).
    if (next.inspector !== app.settings.inspector)
      tools.inspector.select(next.inspector === 'none' ? null : next.inspector);
    const before = app.settings;
    if (next.scene === 'lab' && before.scene !== 'lab') {
      // The material lab is a page of its own.
      window.location.assign(`?${writeSettingsTo(new URLSearchParams(window.location.search), next)}`);
      return;
    }
    if (
      before.normals !== next.normals ||
      before.creaseAngle !== next.creaseAngle ||
      before.textures !== next.textures ||
      before.glassPanel !== next.glassPanel ||
      before.radiosityView !== next.radiosityView
    )
      app.replaceRaceItems(raceItemsFor(session.race, next));
    app.setSettings(next);
    if (
      before.radiosity !== next.radiosity ||
      (next.radiosity &&
        (before.radiosityPatchArea !== next.radiosityPatchArea ||
          before.timeOfDay !== next.timeOfDay ||
          before.textures !== next.textures))
    )
      void followRadiosity(next);
    tools.hud.visible = next.hud;
    log.element.hidden = !next.logPanel;
    panel?.set(next);
    card.showChapter(next.chapter);
    const query = writeSettingsTo(new URLSearchParams(window.location.search), next);
    history.replaceState(null, '', query ? `?${query}` : window.location.pathname);
    rememberSettings(storage, next);
  }
  listenForCameraInput(canvas, app, cameraKeys);
  // F switches the headlights (book 6.7.5 Spotlights; `auto` turns them on at night): the panel and the
  // URL follow.
  window.addEventListener('keydown', (event) => {
    if (event.code !== 'KeyF' || !isClientKey(event) || !app.settings.lighting) return;
    applySettings({ ...app.settings, headlights: app.headlightsShining() ? 'off' : 'on' });
  });
  window.addEventListener('keydown', (event) => {
    if (event.code !== logPanelKey || !isClientKey(event)) return;
    applySettings({ ...app.settings, logPanel: !app.settings.logPanel });
  });
  // K or the button: the photo mode (issue 17, item 9) freezes the frame and path-traces it in Web
  // Workers over the raster frame; closing it lets the race run on (unless it was paused before).
  let photoOpening = false;
  async function togglePhoto(): Promise<void> {
    if (photo) {
      photo.close();
      return;
    }
    if (photoOpening) return;
    photoOpening = true;
    const wasPaused = session.paused;
    session.setPaused(true);
    try {
      const { openPhotoMode } = await import('./photo/open-photo');
      const shown = app.state();
      photo = openPhotoMode({
        canvas,
        race: session.race,
        carModel: car.model,
        cars: session.cars(),
        carColour: (carId) => session.carColour(carId),
        camera: shown.camera,
        settings: app.settings,
        fileName: screenshotFileName(session.race.id, session.time).replace(/\.png$/, '-photo.png'),
        onClose: () => {
          photo = null;
          if (!wasPaused) session.setPaused(false);
          log.log('photo mode closed');
        },
      });
      log.log(
        `photo mode: path tracing ${photo.state.width}×${photo.state.height} in ${photo.state.workers} workers`,
      );
    } catch (error) {
      session.setPaused(wasPaused);
      log.log((error as Error).message, 'error');
    } finally {
      photoOpening = false;
    }
  }
  window.addEventListener('keydown', (event) => {
    if (event.code !== photoKey || !isClientKey(event)) return;
    void togglePhoto();
  });
  const photoButton = document.createElement('button');
  photoButton.type = 'button';
  photoButton.className = 'nvmc-photo-button';
  photoButton.textContent = 'Photo (K)';
  photoButton.title = 'Path-trace this frame (book chapter 11)';
  photoButton.addEventListener('click', () => void togglePhoto());
  document.body.append(photoButton);
  await app.start();
  if (settings.radiosity) void followRadiosity(settings);
  // What the page requested before this mark is the start bundle (bench/bundle.bench.ts measures it).
  performance.mark(firstFrameMark);
  log.log('first frame drawn; drive with W/A/S/D or the arrow keys');
  // The physics library is not needed to draw the grid: it loads now, and the race runs once it is
  // here (window.nvmc.ready waits for it, so tests can step the world).
  const physics = loadPhysics();
  const { RaceHud: LoadedRaceHud } = await import('./ui/race-hud');
  raceHud = new LoadedRaceHud(screensParent);
  // Where it was before it became a chunk: under the results and the start screen.
  screensParent.insertBefore(raceHud.element, results.element);
  app.updateScreens();
  extras = (await import('./game/game-extras')).installGameExtras({
    session: () => session,
    app,
  });
  const { SettingsPanel: Panel } = await import('./settings/settings-panel');
  panel = new Panel(app.settings, { closed: true, onChange: (next) => applySettings(next) });
  await physics;
  // The glass panel (chapter 8's exercise), when asked for, is among the race's items before tests read.
  await glassPanelLoading();
  // Ready once the frame is whole: the first frames may go without the passes still loading.
  await app.wholeFrame();
  // The start screen's Online part (lobby/online-lobby.ts): the rooms of the server that served the page.
  if (startScreen.visible) {
    const { OnlineLobby: Lobby } = await import('./lobby/online-lobby');
    const online = async (make: () => Promise<Session>) => {
      await make();
      autopilot.on = params.autopilot;
      startScreen.visible = false;
      lobby?.stop();
    };
    lobby = new Lobby(startScreen.element, serverAddress('same', window.location), {
      join: (roomId) => online(() => owner.connect('same', roomId)),
      create: (room) => online(() => owner.connect('same', 0, window.location, room)),
      newRoom: () => {
        const choice = startScreen.choice();
        return {
          name: `${profile.name.trim() || 'Player'}'s room`,
          raceId: choice.race,
          laps: choice.laps,
          carModel: choice.model,
          maxPlayers: 8,
          bots: choice.bots,
        };
      },
    });
    lobby.start(() => startScreen.visible);
  }
  // ?replay=URL: the recorded race is watched in the replay viewer once the page is up.
  if (params.replay) await (await replayViewerNow()).openUrl(params.replay, window.location.href);
  element<HTMLCanvasElement>('nvmc-canvas').focus();
  return app;
}

/** The driving keys held, less those whose keys (`KeyboardEvent.code`) are in `taken`. */
function withoutKeys(held: DrivingKeys, taken: ReadonlySet<string>): DrivingKeys {
  if (taken.size === 0) return held;
  const lost = drivingKeysFrom(taken);
  return {
    accelerate: held.accelerate && !lost.accelerate,
    brake: held.brake && !lost.brake,
    left: held.left && !lost.left,
    right: held.right && !lost.right,
    handbrake: held.handbrake && !lost.handbrake,
    reset: held.reset && !lost.reset,
  };
}

/** Camera keys (number keys switch; Q/E, L/U, W/A/S/D drive the current camera) and mouse drags on the canvas. */
function listenForCameraInput(canvas: HTMLCanvasElement, app: ClientApp, cameraKeys: Set<string>): void {
  window.addEventListener('keydown', (event) => {
    if (event.repeat) return;
    if (!app.onKeyDown(event.code)) return;
    cameraKeys.add(event.code);
    if (/^(Digit|Numpad)\d$/.test(event.code)) event.preventDefault();
  });
  window.addEventListener('keyup', (event) => {
    cameraKeys.delete(event.code);
    app.onKeyUp(event.code);
  });
  canvas.addEventListener('pointermove', (event) => {
    if (event.buttons === 0) return;
    app.onMouseDrag(
      event.movementX,
      event.movementY,
      event.offsetX,
      event.offsetY,
      canvas.clientWidth,
      canvas.clientHeight,
    );
  });
}

const log = new LogPanel(element('nvmc-log'));
const starting = start(log).catch((error: unknown) => {
  const failure =
    error instanceof ClientFailure
      ? error
      : error instanceof ShaderError
        ? new ClientFailure('shader', error.message)
        : new ClientFailure('internal', (error as Error).stack ?? String(error));
  log.log(failure.message, 'error');
  showErrorOverlay(document, failure.kind, failure.message);
  throw failure;
});
installTestHook(window, starting);

/** The race meshes' normals as the settings ask (book chapter 6, computing the surface normal). */
function raceNormals(settings: Settings): RaceNormals {
  return { weighting: settings.normals, creaseAngle: settings.creaseAngle };
}
