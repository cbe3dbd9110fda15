import {
  type AuthoritativePose,
  type CarInput,
  type CarModelName,
  type CarPose,
  type CarState,
  type ClientMessage,
  ClockSync,
  carFlags,
  carInputFromNet,
  carPose,
  copyCar,
  decodeServerMessage,
  encodeClientMessage,
  errorCodes,
  interpolationTick,
  type NetInput,
  type NetRaceEvent,
  type NetSnapshotState,
  NetStats,
  type NetStatsFigures,
  netInputFromCar,
  neutralInput,
  PROTOCOL_VERSION,
  Predictor,
  predictionLeadTicks,
  protocolLimits,
  type Race,
  type RaceEvent,
  type RaceStatus,
  type RosterEntry,
  type ServerMessage,
  SnapshotBuffer,
  snapshotState,
  World,
} from '@nvmc/core';
import { parseRace } from '@nvmc/core/race-reader';
import { DelayLine, type NetSimSettings } from './netsim';
import { ServerTickClock } from './server-tick-clock';
import { RaceEventHub, type RaceEventListener, type Session, ticksPerSecond } from './session';

/**
 * Playing on a game server over protocol v2 (`/ws`, docs/protocol.md): hello and welcome (with a
 * reconnection token kept in sessionStorage), quick-join or a room by id, the race fetched by hash,
 * then every animation frame: the own car predicted ahead with the player's inputs (sent tick-stamped,
 * sequence-numbered, the last few bundled, acknowledging the newest snapshot), reconciled on each
 * snapshot; the other cars interpolated 100 ms behind from the snapshot buffer; the clock kept in sync
 * with pings. A dropped socket reconnects with the token and resumes the same car.
 */

/** The WebSocket surface the session uses (the browser's; `ws` in Node tests). */
export interface SocketLike {
  binaryType: string;
  readonly readyState: number;
  send(data: Uint8Array): void;
  close(code?: number, reason?: string): void;
  onopen: ((event: unknown) => void) | null;
  onmessage: ((event: { data: unknown }) => void) | null;
  onclose: ((event: { code: number; reason: string }) => void) | null;
  onerror: ((event: unknown) => void) | null;
}

export interface TokenStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

export interface RemoteSessionOptions {
  /** The server's `/ws` address. */
  url: string;
  name?: string;
  /** The car colour the player picked (`#rrggbb`), sent in the hello so the others see it; null: none. */
  colour?: string | null;
  /** Room to join; 0 quick-joins (default). */
  roomId?: number;
  /** A room to create and join instead (the lobby's Create room); null: join `roomId`. */
  create?: NewRoom | null;
  /** Simulated latency and jitter on both directions (`?netsim=`). */
  netsim?: NetSimSettings | null;
  /** Where the reconnection token is kept (sessionStorage in the browser). */
  storage?: TokenStorage | null;
  createSocket?: (url: string) => SocketLike;
  /** Milliseconds, monotonic (performance.now in the browser). */
  now?: () => number;
  log?: (message: string) => void;
  /** How far behind the newest snapshots other cars are shown, ms (default 100, Source's cl_interp). */
  interpolationDelayMs?: number;
  /** Gives up connecting (or reconnecting) after this long, ms. */
  connectTimeoutMs?: number;
}

/** A room the player creates (protocol v2's createRoom, docs/protocol.md). */
export type NewRoom = Omit<Extract<ClientMessage, { type: 'createRoom' }>, 'type'>;

/** The sessionStorage key of the reconnection token. */
export const tokenStorageKey = 'nvmc.reconnectToken';

/** Inputs bundled in each input message: the newest and the few before, so a lost frame costs nothing. */
const inputsPerMessage = 4;
/** Pings at the start (to sync the clock fast), then one a second. */
const initialPings = 5;
const pingIntervalMs = 1000;
/** Full snapshots kept as delta baselines. */
const baselinesKept = 64;
/** Longest catch-up of prediction in one frame, ticks. */
const maxStepsPerAdvance = 15;
/** Most of the jitter figure the prediction lead allows for, ms. */
const maxJitterMarginMs = 25;
/** Longest prediction lead, ticks (the server refuses inputs more than 60 ticks ahead of it). */
const maxLeadTicks = 30;
/** Reconnection attempts after a dropped socket, one a second (the server keeps the car 20 s). */
const maxReconnects = 15;

const socketOpen = 1;

/** Close codes after which reconnecting is pointless: another tab took over, the server stops, a bad name. */
const finalCloseCodes: readonly number[] = [
  errorCodes.replaced,
  errorCodes.serverShutdown,
  errorCodes.badName,
];

function toHex(bytes: Uint8Array): string {
  return [...bytes].map((b) => b.toString(16).padStart(2, '0')).join('');
}

function fromHex(text: string | null): Uint8Array | undefined {
  if (!text || !/^[0-9a-f]+$/.test(text) || text.length !== protocolLimits.tokenBytes * 2) return undefined;
  const bytes = new Uint8Array(text.length / 2);
  for (let i = 0; i < bytes.length; i++) bytes[i] = Number.parseInt(text.slice(2 * i, 2 * i + 2), 16);
  return bytes;
}

function messageBytes(data: unknown): Uint8Array | null {
  if (data instanceof ArrayBuffer) return new Uint8Array(data);
  if (ArrayBuffer.isView(data)) return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  return null;
}

/** Race files by content hash, kept across sessions of the page (switching back costs no download). */
const raceCache = new Map<string, Race>();

/** A protocol v2 race event as the World's own event type. */
function raceEventOf(event: NetRaceEvent): RaceEvent {
  const { carId, tick, value } = event;
  switch (event.kind) {
    case 'start':
      return { kind: 'start', tick };
    case 'lap':
      return { kind: 'lap', tick, carId, lap: value, lapTicks: 0 };
    case 'checkpoint':
      return { kind: 'checkpoint', tick, carId, checkpoint: value };
    case 'finish':
      return { kind: 'finish', tick, carId, rank: value, totalTicks: 0 };
    case 'wrongWay':
      return { kind: 'wrongWay', tick, carId, wrongWay: value !== 0 };
    case 'reset':
      return { kind: 'reset', tick, carId };
    case 'dnf':
      return { kind: 'dnf', tick, carId };
  }
}

export class RemoteSession implements Session {
  readonly kind = 'remote' as const;
  readonly canSeek = false;
  readonly paused = false;
  readonly seed = 0;

  private readonly options: Required<Omit<RemoteSessionOptions, 'netsim' | 'storage'>> & {
    netsim: NetSimSettings | null;
    storage: TokenStorage | null;
  };
  private readonly events = new RaceEventHub();
  private readonly clock = new ClockSync();
  /**
   * The newest snapshot tick to expect now, from when snapshots arrive (local time, the least
   * delayed of the last 16): the other cars are shown behind it, and the server's tick now is it
   * plus half a round trip. Timing by arrivals, not by the server's clock, stays right when the
   * server drops ticks under load (its tick then falls behind its clock).
   */
  private readonly arrivalClock = new ServerTickClock({ tickRate: ticksPerSecond, keep: 16 });
  private readonly stats_ = new NetStats();
  private readonly buffer = new SnapshotBuffer({ capacity: 64 });
  private readonly baselines = new Map<number, NetSnapshotState>();
  private socket: SocketLike | null = null;
  private outgoing: DelayLine | null = null;
  private incoming: DelayLine | null = null;
  private timers: ReturnType<typeof setTimeout>[] = [];
  private pingTimer: ReturnType<typeof setInterval> | null = null;
  private disposed = false;
  private reconnects = 0;
  private token: Uint8Array | undefined;

  // The room.
  private joined: {
    roomId: number;
    carId: number;
    laps: number;
    carModel: CarModelName;
    raceHash: string;
  } | null = null;
  private currentRace: Race | null = null;
  private roster = new Map<number, RosterEntry>();
  private latest: NetSnapshotState | null = null;
  private predictor: Predictor | null = null;
  /** What each car looks like when shown (full CarState, pose from the network). */
  private shown = new Map<number, CarState>();
  private template: CarState | null = null;
  private input: CarInput = { ...neutralInput };
  private nextSeq = 1;
  private unacked: NetInput[] = [];
  private lastAckSent = -1;
  /** The newest tick an input was stamped with: the server accepts only increasing ticks. */
  private lastStampedTick = -1;
  private joinedOnThisSocket = false;
  /** How far the predicted tick is past the moment this frame shows, ticks in [0, 1]. */
  private ownTickFraction = 0;
  private readyWaiters: { resolve: () => void; reject: (error: Error) => void } | null = null;

  private constructor(options: RemoteSessionOptions) {
    this.options = {
      name: 'Player',
      colour: null,
      roomId: 0,
      create: null,
      createSocket: (url) => new WebSocket(url) as unknown as SocketLike,
      now: () => performance.now(),
      log: () => {},
      interpolationDelayMs: 100,
      connectTimeoutMs: 10_000,
      ...options,
      netsim: options.netsim ?? null,
      storage: options.storage ?? null,
    };
    this.token = fromHex(this.options.storage?.getItem(tokenStorageKey) ?? null);
  }

  /** Connects, joins a room, loads its race and waits for the first snapshot. */
  static async connect(options: RemoteSessionOptions): Promise<RemoteSession> {
    const session = new RemoteSession(options);
    try {
      await session.start();
    } catch (error) {
      session.dispose();
      throw error;
    }
    return session;
  }

  // ── Session ───────────────────────────────────────────────────────────────────

  get race(): Race {
    if (!this.currentRace) throw new Error('session: the remote race is not loaded yet');
    return this.currentRace;
  }

  get laps(): number {
    return this.joined?.laps ?? 0;
  }

  get roomId(): number {
    return this.joined?.roomId ?? 0;
  }

  get playerCarId(): number {
    return this.joined?.carId ?? 0;
  }

  get tick(): number {
    return this.predictor?.isStarted ? this.predictor.tick : (this.latest?.tick ?? 0);
  }

  get time(): number {
    return this.tick / ticksPerSecond;
  }

  cars(): readonly CarState[] {
    return [...this.shown.values()].sort((a, b) => a.id - b.id);
  }

  get playerCar(): CarState {
    const car = this.shown.get(this.playerCarId);
    if (!car) throw new Error(`session: car ${this.playerCarId} is not in the room's snapshot`);
    return car;
  }

  /** Whether a car is driven by the server (bots), from the room's roster. */
  isBot(carId: number): boolean {
    return this.roster.get(carId)?.bot ?? false;
  }

  /** The colour the room's roster gives a car (its player's hello); the own car's before the roster comes. */
  carColour(carId: number): string | null {
    const listed = this.roster.get(carId);
    if (listed) return listed.colour ?? null;
    return carId === this.joined?.carId ? this.options.colour : null;
  }

  raceStatus(): RaceStatus {
    const status = this.latest?.status;
    const phase = status?.phase === 'racing' || status?.phase === 'finished' ? status.phase : 'countdown';
    const cars = [...(this.latest?.cars ?? [])].sort(
      (a, b) => (a.rank || 999) - (b.rank || 999) || a.id - b.id,
    );
    return {
      phase,
      tick: this.latest?.tick ?? 0,
      laps: this.laps,
      raceStartTick: (this.latest?.tick ?? 0) + (status?.countdownTicks ?? 0),
      countdownTicksLeft: status?.countdownTicks ?? 0,
      standings: cars.map((car, k) => ({
        carId: car.id,
        name: this.roster.get(car.id)?.name ?? `Car ${car.id}`,
        rank: car.rank || k + 1,
        lap: car.lap,
        checkpoint: car.checkpoint,
        distanceToNext: 0,
        finished: (car.flags & carFlags.finished) !== 0,
        dnf: (car.flags & carFlags.dnf) !== 0,
        finishTick: -1,
        totalTicks: -1,
        lapTicks: [],
        bestLapTicks: 0,
      })),
    };
  }

  setInput(input: CarInput): void {
    this.input = { ...input };
  }

  setPaused(paused: boolean): void {
    if (paused) this.options.log('session: a server race cannot be paused');
  }

  seek(): void {
    throw new Error('session: a server race cannot seek (the server owns the clock)');
  }

  stats(): NetStatsFigures {
    this.stats_.setRoundTrip(this.clock.rttMs, this.clock.jitterMs);
    return this.stats_.figures(this.options.now());
  }

  onEvent(listener: RaceEventListener): () => void {
    return this.events.add(listener);
  }

  /**
   * Predicts the own car up to where the server will be when an input sent now arrives, sends the
   * inputs, and places every car for this frame. Returns the ticks predicted.
   */
  advance(dtSeconds: number, frameTimeMs?: number): number {
    if (!this.latest || !this.joined || !this.predictor) return 0;
    const now = frameTimeMs ?? this.options.now();
    const serverTick = this.estimatedServerTick(now);
    let steps = 0;
    if (this.latest.status.phase === 'racing' || this.latest.status.phase === 'finished') {
      // The jitter figure counts every round trip of the last ten, stalls of the page included: cap its
      // share of the lead, and the lead itself below the server's limit on inputs ahead of its tick.
      const lead = predictionLeadTicks(this.clock.rttMs, Math.min(this.clock.jitterMs, maxJitterMarginMs));
      const shownTick = serverTick + Math.min(lead, maxLeadTicks);
      const target = Math.ceil(shownTick);
      if (!this.predictor.isStarted || target - this.predictor.tick > 60) {
        // Far behind (a stalled tab): start again from the newest snapshot.
        this.restartPrediction();
      }
      while (this.predictor.tick < target && steps < maxStepsPerAdvance) {
        this.predictStep();
        steps++;
      }
      if (steps > 0) this.sendInputs();
      // The prediction runs in whole ticks; the car is drawn at the fraction of a tick this frame is at.
      this.ownTickFraction = Math.max(0, Math.min(1, this.predictor.tick - shownTick));
    } else {
      this.ownTickFraction = 0;
      if (this.lastAckSent < this.latest.tick) {
        this.send({ type: 'ack', tick: this.latest.tick });
        this.lastAckSent = this.latest.tick;
      }
    }
    this.predictor.decay(dtSeconds);
    this.placeCars(now);
    return steps;
  }

  /** Closes the socket for good (no reconnection) and stops every timer. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.stopTimers();
    this.outgoing?.clear();
    this.incoming?.clear();
    const socket = this.socket;
    this.socket = null;
    if (socket && socket.readyState <= socketOpen) {
      if (socket.readyState === socketOpen) socket.send(encodeClientMessage({ type: 'leaveRoom' }));
      socket.close(1000, 'left');
    }
    this.events.clear();
    this.readyWaiters?.reject(new Error('session: closed before the race started'));
    this.readyWaiters = null;
  }

  /** Drops the socket as if the network failed (tests of reconnection). */
  simulateDrop(): void {
    this.socket?.close(4999, 'simulated drop');
  }

  // ── connection ───────────────────────────────────────────────────────────────

  private start(): Promise<void> {
    return new Promise<void>((resolve, reject) => {
      this.readyWaiters = { resolve, reject };
      this.later(() => {
        if (this.readyWaiters)
          this.fail(
            new Error(`session: ${this.options.url}: no race after ${this.options.connectTimeoutMs} ms`),
          );
      }, this.options.connectTimeoutMs);
      this.open();
    });
  }

  private fail(error: Error): void {
    this.options.log(error.message);
    const waiters = this.readyWaiters;
    this.readyWaiters = null;
    waiters?.reject(error);
  }

  private open(): void {
    let socket: SocketLike;
    try {
      socket = this.options.createSocket(this.options.url);
    } catch (error) {
      this.fail(new Error(`session: cannot open ${this.options.url}: ${(error as Error).message}`));
      return;
    }
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    this.outgoing = this.options.netsim ? new DelayLine(this.options.netsim, this.options.now) : null;
    this.incoming = this.options.netsim ? new DelayLine(this.options.netsim, this.options.now) : null;
    this.baselines.clear();
    this.lastAckSent = -1;
    socket.onopen = () => {
      this.reconnects = 0;
      const colour = this.options.colour;
      this.send({
        type: 'hello',
        protocol: PROTOCOL_VERSION,
        name: this.options.name,
        token: this.token,
        ...(colour ? { colour } : {}),
      });
    };
    socket.onmessage = (event) => {
      const bytes = messageBytes(event.data);
      if (!bytes) return;
      const arrivedAt = this.options.now();
      if (this.incoming) this.incoming.push(() => this.receive(bytes, this.options.now()));
      else this.receive(bytes, arrivedAt);
    };
    socket.onerror = () => {};
    socket.onclose = (event) => {
      if (this.socket !== socket) return;
      this.socket = null;
      this.stopTimers();
      this.outgoing?.clear();
      this.incoming?.clear();
      if (this.disposed) return;
      this.options.log(`session: connection closed (${event.code} ${event.reason})`);
      const final = finalCloseCodes.includes(event.code);
      if (final || this.reconnects >= maxReconnects || (this.readyWaiters && !this.joined)) {
        this.fail(
          new Error(`session: ${this.options.url}: closed (${event.code} ${event.reason || 'no reason'})`),
        );
        return;
      }
      this.reconnects++;
      this.options.log(`session: reconnecting (try ${this.reconnects})…`);
      this.later(() => {
        if (!this.disposed) this.open();
      }, 1000);
    };
  }

  private send(message: Parameters<typeof encodeClientMessage>[0]): void {
    const socket = this.socket;
    if (!socket) return;
    const bytes = encodeClientMessage(message);
    this.stats_.sent(this.options.now(), bytes.length);
    const deliver = () => {
      if (socket.readyState === socketOpen) socket.send(bytes);
    };
    if (this.outgoing) this.outgoing.push(deliver);
    else deliver();
  }

  private later(fn: () => void, ms: number): void {
    this.timers.push(setTimeout(fn, ms));
  }

  private stopTimers(): void {
    for (const timer of this.timers) clearTimeout(timer);
    this.timers = [];
    if (this.pingTimer !== null) clearInterval(this.pingTimer);
    this.pingTimer = null;
  }

  private ping(): void {
    this.send({ type: 'ping', clientTime: this.options.now() });
  }

  private startPings(): void {
    for (let i = 0; i < initialPings; i++) this.later(() => this.ping(), i * 100);
    this.pingTimer = setInterval(() => this.ping(), pingIntervalMs);
  }

  // ── messages ─────────────────────────────────────────────────────────────────

  private receive(bytes: Uint8Array, now: number): void {
    if (this.disposed) return;
    let message: ServerMessage;
    try {
      message = decodeServerMessage(bytes, (tick) => this.baselines.get(tick));
    } catch (error) {
      this.options.log(`session: bad message from the server: ${(error as Error).message}`);
      this.stats_.received(now, bytes.length, false);
      return;
    }
    this.stats_.received(now, bytes.length, message.type === 'snapshot');
    switch (message.type) {
      case 'welcome':
        this.onWelcome(message.token);
        return;
      case 'joined':
        this.onJoined(message);
        return;
      case 'resource':
        this.onResource(message.hash, message.kind, message.body);
        return;
      case 'roster':
        this.roster = new Map(message.cars.map((car) => [car.carId, car]));
        return;
      case 'snapshot':
        this.onSnapshot(snapshotState(message), message.events, message.lastInputSeq, now);
        return;
      case 'pong':
        this.clock.addSample(message.clientTime, message.serverTime, now);
        return;
      case 'error':
        this.options.log(`session: server error ${message.code}: ${message.message}`);
        if (message.code === errorCodes.roomNotFound && this.joined && !this.joinedOnThisSocket) {
          // Reconnected to a server that no longer has our room (it restarted): quick-join instead.
          this.send({ type: 'joinRoom', roomId: 0, spectate: false });
          return;
        }
        if (this.readyWaiters && !this.joined) this.fail(new Error(`session: server: ${message.message}`));
        return;
      case 'left':
        this.options.log('session: the server took us out of the room');
        return;
      case 'roomList':
        return;
      case 'redirect':
        this.followRedirect(message.url, message.roomId);
        return;
    }
  }

  /**
   * The room is on another worker or node (docs/scaling.md): open a socket there; the hello with
   * the token carries the player over and the server there puts us in the room.
   */
  private followRedirect(url: string, roomId: number): void {
    let target: string;
    try {
      target = new URL(url, this.options.url).href;
    } catch {
      this.options.log(`session: the server redirected to "${url}", which is not an address`);
      return;
    }
    this.options.log(`session: room ${roomId} is at ${target}`);
    this.options.url = target;
    this.options.roomId = roomId;
    const previous = this.socket;
    // Forgotten first, so its close is not taken for a dropped connection.
    this.socket = null;
    this.stopTimers();
    previous?.close(1000, 'redirected');
    if (this.readyWaiters) {
      // Still connecting: the give-up timer stopped with the old socket's; the new one gets its own.
      this.later(() => {
        if (this.readyWaiters)
          this.fail(new Error(`session: ${target}: no race after ${this.options.connectTimeoutMs} ms`));
      }, this.options.connectTimeoutMs);
    }
    this.open();
  }

  private onWelcome(token: Uint8Array): void {
    const resuming = this.token !== undefined && this.joined !== null;
    const hadToken = this.token !== undefined;
    this.token = token;
    this.options.storage?.setItem(tokenStorageKey, toHex(token));
    this.startPings();
    if (resuming) {
      this.options.log('session: reconnected; resuming the car');
    }
    // A known token may resume a room the server kept for us: it then sends `joined` at once.
    // Otherwise (or if it does not), join the room asked for.
    // Back into the room we were in (the car is gone if the grace period passed), else the one asked for.
    const join = () => {
      if (this.joinedOnThisSocket) return;
      // A room asked to be created is created once, the first time; a reconnection goes back into it.
      if (this.options.create && this.joined === null)
        this.send({ type: 'createRoom', ...this.options.create });
      else
        this.send({ type: 'joinRoom', roomId: this.joined?.roomId ?? this.options.roomId, spectate: false });
    };
    this.joinedOnThisSocket = false;
    if (hadToken) this.later(join, 300);
    else join();
  }

  private onJoined(message: Extract<ServerMessage, { type: 'joined' }>): void {
    const sameRoom = this.joined?.roomId === message.roomId && this.joined.carId === message.carId;
    this.joinedOnThisSocket = true;
    this.joined = {
      roomId: message.roomId,
      carId: message.carId,
      laps: message.laps,
      carModel: message.carModel,
      raceHash: message.raceHash,
    };
    this.options.log(
      `session: in room ${message.roomId} as car ${message.carId} (${message.carModel}, ${message.laps} laps)`,
    );
    if (!sameRoom) {
      this.latest = null;
      this.buffer.clear();
      this.arrivalClock.reset();
      this.predictor = null;
      this.shown.clear();
      this.unacked = [];
      // A new car: its room counts input ticks afresh.
      this.lastStampedTick = -1;
    }
    const cached = raceCache.get(message.raceHash);
    if (cached) this.useRace(cached);
    else this.send({ type: 'resourceRequest', hash: message.raceHash });
  }

  private onResource(hash: string, kind: string, body: string): void {
    if (kind !== 'race' || hash !== this.joined?.raceHash) return;
    let race: Race;
    try {
      race = parseRace(body, { fileName: `race ${hash}` }).race;
    } catch (error) {
      this.fail(new Error(`session: the server's race ${hash} does not parse: ${(error as Error).message}`));
      return;
    }
    raceCache.set(hash, race);
    this.useRace(race);
  }

  private useRace(race: Race): void {
    const joined = this.joined;
    if (!joined) return;
    if (this.currentRace === race && this.predictor) return;
    this.currentRace = race;
    const world = new World({
      race,
      seed: 1,
      laps: joined.laps,
      carModel: joined.carModel,
      countdownTicks: 0,
    });
    this.template = copyCar(world.addCar({ id: joined.carId, name: this.options.name }));
    this.predictor = new Predictor({ world, carId: joined.carId });
  }

  private onSnapshot(
    state: NetSnapshotState,
    events: readonly NetRaceEvent[],
    lastInputSeq: number,
    now: number,
  ): void {
    if (!this.joined || (this.latest && state.tick <= this.latest.tick)) return;
    this.baselines.set(state.tick, state);
    for (const tick of this.baselines.keys())
      if (tick < state.tick - baselinesKept * 3) this.baselines.delete(tick);
    this.latest = state;
    this.buffer.push(state);
    this.arrivalClock.addSample({ serverTime: now, serverTick: state.tick });
    // Inputs the server has applied need not be sent again.
    this.unacked = this.unacked.filter((input) => input.seq > lastInputSeq);
    this.reconcileOwnCar(state);
    if (events.length) this.events.emit(events.map(raceEventOf));
    if (this.readyWaiters && this.predictor && this.clock.ready) {
      this.placeCars(now);
      const waiters = this.readyWaiters;
      this.readyWaiters = null;
      waiters.resolve();
    }
  }

  // ── prediction ───────────────────────────────────────────────────────────────

  private ownPose(state: NetSnapshotState): AuthoritativePose | null {
    const own = state.cars.find((car) => car.id === this.joined?.carId);
    if (!own) return null;
    const pose = carPose(own);
    return { position: pose.position, yaw: pose.yaw, velocity: pose.velocity, yawRate: pose.yawRate };
  }

  private reconcileOwnCar(state: NetSnapshotState): void {
    const predictor = this.predictor;
    const pose = this.ownPose(state);
    if (!predictor || !pose) return;
    if (state.status.phase !== 'racing' && state.status.phase !== 'finished') {
      // Held on the grid: show the server's car; prediction starts with the race.
      predictor.reset(state.tick, pose);
      return;
    }
    if (!predictor.isStarted || state.tick > predictor.tick) {
      predictor.reset(state.tick, pose);
      return;
    }
    const result = predictor.reconcile(state.tick, pose);
    this.stats_.setPredictionError(result.errorMetres);
  }

  private restartPrediction(): void {
    if (!this.latest || !this.predictor) return;
    const pose = this.ownPose(this.latest);
    if (pose) this.predictor.reset(this.latest.tick, pose);
  }

  /** One predicted tick with the player's input, as the server will apply it (quantised to bytes). */
  private predictStep(): void {
    const predictor = this.predictor!;
    const net = netInputFromCar(this.input, this.nextSeq, predictor.tick);
    predictor.step(carInputFromNet(net));
    // After a restart of the prediction the first ticks were stamped already: those stay unsent.
    if (net.tick <= this.lastStampedTick) return;
    this.lastStampedTick = net.tick;
    this.nextSeq++;
    this.unacked.push(net);
    if (this.unacked.length > 120) this.unacked.shift();
  }

  private sendInputs(): void {
    const inputs = this.unacked.slice(-inputsPerMessage);
    if (inputs.length === 0) return;
    const ackTick = this.latest?.tick ?? 0;
    this.send({ type: 'input', ackTick, inputs });
    this.lastAckSent = ackTick;
  }

  /** The newest snapshot tick to expect at local time `now` (fractional). */
  private arrivalTick(now: number): number {
    return this.arrivalClock.ready ? this.arrivalClock.tickAt(now) : (this.latest?.tick ?? 0);
  }

  /** The server's tick at local time `now`: a snapshot left it half a round trip before it arrived. */
  private estimatedServerTick(now: number): number {
    return this.arrivalTick(now) + (this.clock.rttMs / 2000) * ticksPerSecond;
  }

  // ── what is shown ────────────────────────────────────────────────────────────

  /**
   * Other cars are shown at the tick the snapshots' own arrival times point to, minus the
   * interpolation delay. Timing them by arrival rather than by the server's clock keeps them right
   * when the server drops ticks under load, and includes the snapshots' travel time by itself.
   */
  private placeCars(now: number): void {
    if (!this.template || !this.latest) return;
    const poses = this.buffer.sample(
      interpolationTick(this.arrivalTick(now), this.options.interpolationDelayMs),
    );
    const seen = new Set<number>();
    for (const pose of poses) {
      seen.add(pose.id);
      if (pose.id === this.joined?.carId) continue;
      this.showCar(pose.id, pose);
    }
    const own = this.predictor;
    if (own && this.joined) {
      seen.add(this.joined.carId);
      const car = this.showCar(this.joined.carId, null);
      const source = own.car;
      const pose = own.shownPose();
      Object.assign(car, copyCar(source), { name: this.nameOf(source.id) });
      // Back from the whole predicted tick to this frame's moment, along the car's motion.
      const back = this.ownTickFraction / ticksPerSecond;
      car.position = [
        pose.position[0] - pose.velocity[0] * back,
        pose.position[1] - pose.velocity[1] * back,
        pose.position[2] - pose.velocity[2] * back,
      ];
      car.orientation = pose.yaw - pose.yawRate * back;
    }
    for (const id of [...this.shown.keys()]) if (!seen.has(id)) this.shown.delete(id);
  }

  private nameOf(id: number): string {
    return this.roster.get(id)?.name ?? (id === this.joined?.carId ? this.options.name : `Car ${id}`);
  }

  private showCar(id: number, pose: CarPose | null): CarState {
    let car = this.shown.get(id);
    if (!car) {
      car = { ...copyCar(this.template!), id, name: this.nameOf(id), bot: null };
      this.shown.set(id, car);
    }
    if (pose) {
      car.name = this.nameOf(id);
      car.position = [...pose.position];
      car.orientation = pose.yaw;
      car.linearVelocity = [...pose.velocity];
      car.angularVelocity = pose.yawRate;
      car.speed = Math.hypot(...pose.velocity);
      car.lap = pose.lap;
      car.checkpoint = pose.checkpoint;
      car.finishRank = pose.flags & carFlags.finished ? pose.rank : 0;
      car.wrongWay = (pose.flags & carFlags.wrongWay) !== 0;
      car.dnf = (pose.flags & carFlags.dnf) !== 0;
    }
    return car;
  }
}
