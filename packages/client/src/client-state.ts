// What the client reports of itself (`window.nvmc.state()`), apart from the test hook that serves it.
import type { BBox, CarInput, NetStatsFigures, RaceStatus, RoomSummary, Standing, Vec3 } from '@nvmc/core';
import type { AreaLight, DirectionalLight, Material, PointLight, SpotLight } from '@nvmc/scene';
import type { PhotoState } from './photo/photo-mode';
import type { TargetFigures } from './render/frame-resources';
import type { ViewFigures } from './render/views';
import type { Session, SessionKind } from './session/session';
import type { Settings } from './settings/settings';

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
  session: {
    kind: SessionKind;
    playerCarId: number;
    laps: number;
    phase: RaceStatus['phase'];
    /** The standings (lap times in ticks, DNFs) once the player has finished or the race is over; else null. */
    results: Standing[] | null;
  };
  /** What the player's screens show (the app; a book client has none). */
  ui?: UiState;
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
  /**
   * The car model drawn for every car (the app only): where it came from, the `?car=` address asked for
   * and why it did not load (null when it did, or none was asked for), its pieces.
   */
  /** The material lab (`?scene=lab`) only: what it shows. */
  lab?: {
    mode: 'samples' | 'patch';
    /** The patch's material (patch mode), else null. */
    patch: Material | null;
    /** The split screen's models, left and right, or null. */
    split: string[] | null;
    /** The car's turntable, radians. */
    turntableAngle: number;
    /** Every item's material name. */
    items: string[];
  };
  carModel?: {
    source: string;
    requested: string | null;
    error: string | null;
    bodyPieces: number;
    wheels: number;
  };
}

/** The player's screens: which one shows, the race HUD's countdown call and minimap, the autopilot. */
export interface UiState {
  screen: 'start' | 'race' | 'results' | 'replay';
  /** "3", "2", "1", "GO" or null, as the race HUD shows it. */
  countdown: string | null;
  /** True while the race HUD shows the minimap. */
  minimap: boolean;
  /** True while the core's bot drives the player's car. */
  autopilot: boolean;
  /** The photo mode (K): null while closed (photo/photo-mode.ts). */
  photo: PhotoState | null;
  // The game's extras (game/game-extras.ts) are a chunk loaded just after the first frame: until it
  // has arrived the fields below are absent.
  /** The sound (audio/sound.ts): no context before the first key or click, suspended while muted, running. */
  audio?: 'off' | 'suspended' | 'running';
  /** The sound graph's values read back from its AudioParams, and the volume and mute; null before it exists. */
  sound?: SoundFigures | null;
  /** The ghost lap (ghost/ghosts.ts): shown or not (G), the lap it replays, and where it is now. */
  ghost?: GhostState;
  /** The start screen's online lobby (lobby/online-lobby.ts, a chunk loaded after the first frame). */
  lobby?: LobbyState;
  /** The replay viewer (replay/replay-viewer.ts, a chunk of its own): null unless a replay is shown. */
  replay?: ReplayState | null;
}

/** `state().ui.lobby`: the page's game server's rooms, or why there are none. */
export interface LobbyState {
  /** Before the first answer, with an answer, or none (no server: local play only). */
  status: 'connecting' | 'online' | 'offline';
  rooms: RoomSummary[];
  /** The round trip of the last listing's ping, ms; null offline. */
  pingMs: number | null;
  /** Why the server did not answer, or why the last Join or Create failed; null if nothing failed. */
  problem: string | null;
}

/** `state().ui.replay`. */
export interface ReplayState {
  /** The tick shown and the recording's last tick. */
  tick: number;
  ticks: number;
  /** Playback speed, ×0.25 to ×4. */
  speed: number;
  paused: boolean;
  /** The car the cameras follow (the car picker). */
  following: number;
  /** The re-simulated world's hash at `tick` (World.hash), and the recording's at that tick (null where it holds none). */
  hash: string;
  recordedHash: string | null;
  /**
   * The first tick whose recorded hash the re-simulation reached and did not match (a replay recorded
   * by another JavaScript engine drifts in the last bits), or null.
   */
  mismatchTick: number | null;
}

/** `state().ui.ghost`. */
export interface GhostState {
  /** Whether the ghost is drawn (G, the start screen's box). */
  shown: boolean;
  /** The ghost's lap time, ticks, and where it came from (the stored best, or a loaded file); null for none. */
  lapTicks: number | null;
  source: 'best' | 'file' | null;
  /** Where the ghost car is drawn this frame (ground x, z and yaw); null when it is not drawn. */
  pose: { x: number; z: number; yaw: number } | null;
}

/** `state().ui.sound`: audio/race-audio.ts's figures and audio/sound-settings.ts's choices. */
export interface SoundFigures {
  engineHz: number;
  engineGain: number;
  squealGain: number;
  rivals: number;
  beeps: number;
  impacts: number;
  volume: number;
  muted: boolean;
}

/** The part of `state()` that comes from the session alone (the app and the book clients both report it). */
export function sessionState(
  session: Session,
): Pick<ClientState, 'race' | 'seed' | 'paused' | 'tick' | 'time' | 'car' | 'cars' | 'session' | 'net'> {
  const { race, playerCar: car } = session;
  const status = session.raceStatus();
  const over = status.phase === 'finished' || car.finishTick >= 0 || car.dnf;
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
      phase: status.phase,
      results: over ? status.standings : null,
    },
    net: session.stats(),
  };
}

/** The renderer's figures of one frame (the HUD shows them; tests check them). */
export interface RenderFigures {
  /**
   * The lights in the last frame's light list, world space, before any per-tile culling (chapter 6):
   * the sun or the moon, every lit lamp, the headlights that shine, the area lights; empty when unlit.
   */
  lights: {
    directional: DirectionalLight[];
    point: PointLight[];
    spot: SpotLight[];
    area: AreaLight[];
  };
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
  /** Texture reads per pixel of the post-processing passes (chapter 10), 0 without any (the
   * app's frames; a book client's have none). */
  postTapsPerPixel?: number;
  /** What the inspector's caption says (the buffer shown, its format, what the colours mean), or null. */
  inspectorCaption: string | null;
  /** Chapter 9's impostors in the last frame: tree billboards and billboard clouds drawn, the trees drawn
   * as meshes beside clouds (the forest's level of detail; counted by the cloud pass, 0 without it), and
   * pictures of far tree groups taken this frame (on-the-fly impostors, `impostorRefreshAngle`), and the cars drawn as
   * their billboard clouds (9.4.2 #2, `carImpostor`). */
  impostors: { billboards: number; clouds: number; meshes: number; cars: number; refreshedThisFrame: number };
  /** Particles alive in the last frame (chapter 10: raindrops and their splashes, smoke, sparks,
   * confetti); 0 without the `particles` setting (the app only). */
  particles?: number;
  /** Chapter 11's radiosity bake (`?radiosity=1`, radiosity/radiosity-bake.ts; the app only). */
  radiosity?: RadiosityFigures;
}

/** The radiosity bake: off, solving in its worker, or drawn; its patches, sweeps, last residual and time. */
export interface RadiosityFigures {
  status: 'off' | 'baking' | 'ready';
  patches: number;
  iterations: number;
  residual: number;
  ms: number;
}
