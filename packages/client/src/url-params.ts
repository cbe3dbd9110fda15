import { type BookClientName, bookClientNames, isBookClientName } from './book-clients';

/**
 * The client's URL parameters, validated. They make a frame reproducible for tests and goldens:
 * `?race=countryside&seed=7&t=2.5&paused=1` loads that race, seeds the session, steps the simulation
 * from the start to t = 2.5 s with no input and holds it there.
 */
export interface ClientParams {
  /** Race file name under /races/, without `.json`. */
  race: string;
  /** Seed of the session's random streams (the World's PRNG). */
  seed: number;
  /** Simulation time to start at, seconds; reached by fixed ticks from t = 0 with no input. */
  time: number;
  /** When true the simulation does not advance by itself (only through the test hook or input-free reloads). */
  paused: boolean;
  /** Car model of a local race: the game's `arcade` or the book's `classic` (`?model=`). */
  model: 'arcade' | 'classic';
  /** Bots in a local race (`?bots=`). */
  bots: number;
  /** Laps of a local race (`?laps=`). */
  laps: number;
  /** The strongest bot's skill in [0, 1] in a local race (`?botSkill=`); the others spread down from it. */
  botSkill: number;
  /** Countdown of a local race, seconds (`?countdown=`; 0 starts at once). */
  countdown: number;
  /**
   * A game server to play on instead of locally: `?server=1` is the page's own host (`/ws`), or a
   * `ws://` / `wss://` address. Null plays locally.
   */
  server: string | null;
  /** Room to join on the server (`?room=ID`); 0 quick-joins. */
  room: number;
  /**
   * Simulated network for tests and teaching (`?netsim=LATENCY,JITTER`): every message each way is
   * held LATENCY ms, give or take JITTER percent of it, in order (as TCP delivers). Null: none.
   */
  netsim: { latencyMs: number; jitterPercent: number } | null;
  /**
   * A client written in the book's `NVMCClient` shape to run instead of the app's renderer
   * (`?client=chapter2-triangle`; book-clients/index.ts lists the names). Null: the app.
   */
  client: BookClientName | null;
  /**
   * A car model to drive instead of the built-in one (`?car=URL`): a glTF 2.0 file (.glb or .gltf) or
   * an OBJ (.obj, with the .mtl its `mtllib` names), fetched relative to the page. Null: the built-in car.
   */
  car: string | null;
  /** The core's bot drives the player's car (`?autopilot=1`; the O key toggles it): demos and tests. */
  autopilot: boolean;
  /**
   * A recorded race to watch in the replay viewer (`?replay=URL`): an `nvmc-replay/1` file fetched
   * relative to the page. Null: none.
   */
  replay: string | null;
  /**
   * Frames a second of race time (`?frameClock=60`): each animation frame then advances the race, the
   * cameras and the controls by 1/frameClock s however long it took, as a video capture does, so a frame
   * does what a frame of a client at that rate does even on a machine that draws slower (bench:render on
   * SwiftShader). Null: real time, the game's way.
   */
  frameClock: number | null;
}

export const defaultParams: Readonly<ClientParams> = {
  race: 'city',
  seed: 1,
  time: 0,
  paused: false,
  model: 'arcade',
  bots: 3,
  laps: 3,
  botSkill: 0.9,
  countdown: 3,
  server: null,
  room: 0,
  netsim: null,
  client: null,
  car: null,
  autopilot: false,
  replay: null,
  frameClock: null,
};

/** Most bots a local race takes (as LocalSession). */
export const maxUrlBots = 15;

/** Longest start time accepted, seconds: stepping there from zero at 60 Hz must stay quick. */
export const maxStartTime = 3600;

export type ParamsResult = { ok: true; params: ClientParams } | { ok: false; errors: string[] };

function isUrl(text: string): boolean {
  try {
    new URL(text);
    return true;
  } catch {
    return false;
  }
}

const raceName = /^[a-z0-9][a-z0-9_-]{0,63}$/;

/** Parses and validates the query string; every bad parameter gets its own message naming it. */
export function parseClientParams(search: string): ParamsResult {
  const query = new URLSearchParams(search);
  const params: ClientParams = { ...defaultParams };
  const errors: string[] = [];

  const race = query.get('race');
  if (race !== null) {
    if (raceName.test(race)) params.race = race;
    else
      errors.push(
        `url: ?race=${JSON.stringify(race)} is not a race name (lower-case letters, digits, - and _, at most 64)`,
      );
  }

  const seed = query.get('seed');
  if (seed !== null) {
    const value = /^\d{1,10}$/.test(seed) ? Number(seed) : Number.NaN;
    if (Number.isInteger(value) && value <= 0xffffffff) params.seed = value;
    else errors.push(`url: ?seed=${JSON.stringify(seed)} is not an integer in [0, 4294967295]`);
  }

  const time = query.get('t');
  if (time !== null) {
    const value = /^\d+(\.\d+)?$/.test(time) ? Number(time) : Number.NaN;
    if (value >= 0 && value <= maxStartTime) params.time = value;
    else errors.push(`url: ?t=${JSON.stringify(time)} is not a number of seconds in [0, ${maxStartTime}]`);
  }

  const paused = query.get('paused');
  if (paused !== null) {
    if (paused === '1' || paused === 'true') params.paused = true;
    else if (paused === '0' || paused === 'false') params.paused = false;
    else errors.push(`url: ?paused=${JSON.stringify(paused)} is not one of 1, 0, true, false`);
  }

  const botSkill = query.get('botSkill');
  if (botSkill !== null) {
    const value = /^\d(\.\d+)?$/.test(botSkill) ? Number(botSkill) : Number.NaN;
    if (value >= 0 && value <= 1) params.botSkill = value;
    else errors.push(`url: ?botSkill=${JSON.stringify(botSkill)} is not a number in [0, 1]`);
  }

  const autopilot = query.get('autopilot');
  if (autopilot !== null) {
    if (autopilot === '1' || autopilot === 'true') params.autopilot = true;
    else if (autopilot === '0' || autopilot === 'false') params.autopilot = false;
    else errors.push(`url: ?autopilot=${JSON.stringify(autopilot)} is not one of 1, 0, true, false`);
  }

  const frameClock = query.get('frameClock');
  if (frameClock !== null) {
    const value = /^\d+(\.\d+)?$/.test(frameClock) ? Number(frameClock) : Number.NaN;
    if (value >= 1 && value <= 240) params.frameClock = value;
    else
      errors.push(
        `url: ?frameClock=${JSON.stringify(frameClock)} is not a number of frames a second in [1, 240]`,
      );
  }

  const model = query.get('model');
  if (model !== null) {
    if (model === 'arcade' || model === 'classic') params.model = model;
    else errors.push(`url: ?model=${JSON.stringify(model)} is not one of arcade, classic`);
  }

  const integer = (name: string, min: number, max: number): number | undefined => {
    const text = query.get(name);
    if (text === null) return undefined;
    const value = /^\d{1,10}$/.test(text) ? Number(text) : Number.NaN;
    if (value >= min && value <= max) return value;
    errors.push(`url: ?${name}=${JSON.stringify(text)} is not an integer in [${min}, ${max}]`);
    return undefined;
  };
  params.bots = integer('bots', 0, maxUrlBots) ?? params.bots;
  params.laps = integer('laps', 1, 99) ?? params.laps;
  params.countdown = integer('countdown', 0, 10) ?? params.countdown;
  params.room = integer('room', 0, 0xffffffff) ?? params.room;

  const server = query.get('server');
  if (server !== null) {
    if (server === '1' || server === 'true') params.server = 'same';
    else if (server === '0' || server === 'false') params.server = null;
    else if (/^wss?:\/\/[^\s]+$/.test(server) && isUrl(server)) params.server = server;
    else errors.push(`url: ?server=${JSON.stringify(server)} is not 1, 0 or a ws:// or wss:// address`);
  }

  const netsim = query.get('netsim');
  if (netsim !== null) {
    const match = /^(\d{1,4}(?:\.\d+)?),(\d{1,3}(?:\.\d+)?)$/.exec(netsim);
    const latencyMs = match ? Number(match[1]) : Number.NaN;
    const jitterPercent = match ? Number(match[2]) : Number.NaN;
    if (latencyMs >= 0 && latencyMs <= 2000 && jitterPercent >= 0 && jitterPercent <= 100)
      params.netsim = { latencyMs, jitterPercent };
    else
      errors.push(
        `url: ?netsim=${JSON.stringify(netsim)} is not LATENCY,JITTER (ms in [0, 2000], percent in [0, 100])`,
      );
  }

  const client = query.get('client');
  if (client !== null) {
    if (isBookClientName(client)) params.client = client;
    else
      errors.push(
        `url: ?client=${JSON.stringify(client)} is not a book client; the names are: ${bookClientNames.join(', ')}`,
      );
  }

  const car = query.get('car');
  if (car !== null) {
    if (car.trim() !== '' && !/\s/.test(car)) params.car = car;
    else errors.push(`url: ?car=${JSON.stringify(car)} is not the address of a .glb, .gltf or .obj file`);
  }

  const replay = query.get('replay');
  if (replay !== null) {
    if (replay.trim() !== '' && !/\s/.test(replay)) params.replay = replay;
    else errors.push(`url: ?replay=${JSON.stringify(replay)} is not the address of a replay file`);
  }

  return errors.length > 0 ? { ok: false, errors } : { ok: true, params };
}
