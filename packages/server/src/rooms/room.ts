import {
  type CarInput,
  type CarModelName,
  type CarState,
  carInputFromNet,
  type NetCarState,
  type NetInput,
  type NetRaceEvent,
  type NetSnapshotState,
  netCarState,
  neutralInput,
  type Race,
  type RoomPhase,
  type RoomSummary,
  type RosterEntry,
} from '@nvmc/core';
import type { ServerLimits } from '../limits';
import { type RaceEventLike, toNetRaceEvents } from './race-events';
import { SnapshotFrames } from './snapshot-frames';

/**
 * One race, run authoritatively: a `World` stepped by the room loop, the cars of the players in it
 * (and bots filling the empty places), their inputs, and the snapshots the endpoints send.
 * Lifecycle hooks, Colyseus-style: `onCreate` (constructor), `onJoin`, `onLeave`, `onTick`,
 * `onDispose`; the endpoints (v2 binary, v1 book JSON) are `RoomMember`s and never touch the World.
 */

/** The part of the core's `World` a room drives (the real World in production, anything alike in tests). */
export interface RoomWorld {
  readonly tick: number;
  addCar(options: { id: number; name?: string; bot?: { skill: number } }): CarState;
  removeCar(id: number): void;
  setInput(id: number, input: CarInput): void;
  step(): void;
  cars(): readonly CarState[];
  car(id: number): CarState | undefined;
  /** The race's phase and countdown (the World's `racePhase()`: no standings, which the room never reads). */
  racePhase(): { phase: string; countdownTicksLeft?: number };
  drainEvents(): RaceEventLike[];
}

export interface WorldFactoryOptions {
  race: Race;
  seed: number;
  laps: number;
  carModel: CarModelName;
}

export type WorldFactory = (options: WorldFactoryOptions) => RoomWorld;

/** What a room tells the connections in it. */
export interface RoomMember {
  /**
   * A snapshot is due (every `snapshotEveryTicks`); `events` happened since the previous one;
   * `frames` encodes it once per baseline for all members.
   */
  onSnapshot(
    room: Room,
    state: NetSnapshotState,
    events: readonly NetRaceEvent[],
    frames: SnapshotFrames,
  ): void;
  /** Cars came or went, or a player dropped or came back. */
  onRoster(room: Room): void;
  /** The room is closing (server shutdown or empty). */
  onRoomClosed(room: Room, reason: string): void;
  /**
   * One of the calls above threw: the room goes on with its other members, and this one (its
   * connection's error boundary) logs the error and closes its connection with 1011.
   */
  onFailure?(what: string, error: unknown): void;
}

export interface RoomOptions {
  id: number;
  name: string;
  raceId: string;
  race: Race;
  /** Hashes of the race file and car specs the clients fetch as resources. */
  raceHash: string;
  carSpecsHash: string;
  laps: number;
  carModel: CarModelName;
  maxPlayers: number;
  /** Bot cars filling empty places (fewer as players join). */
  bots: number;
  botSkill?: number;
  seed: number;
  snapshotEveryTicks: number;
  limits: ServerLimits;
  createWorld: WorldFactory;
  /** Kept open when empty (the v1 room). */
  persistent?: boolean;
  /** Ticks after the finish before a new race starts. */
  restartAfterTicks?: number;
}

interface CarSlot {
  carId: number;
  name: string;
  /** The car colour its player picked (`#rrggbb`, from their hello); null: the paint of its id. */
  colour: string | null;
  bot: boolean;
  connected: boolean;
  /** Inputs received and not applied yet, in sequence order. */
  queue: NetInput[];
  lastReceivedSeq: number;
  lastReceivedTick: number;
  lastAppliedSeq: number;
  /** Input set directly (v1 clients, disconnected cars). */
  directInput: CarInput | null;
}

/** Snapshots kept as delta baselines (1.6 s at 20 Hz). */
const HISTORY = 32;

export type InputVerdict = { accepted: number; duplicates: number; rejected: number; reason?: string };

export class Room {
  readonly id: number;
  readonly name: string;
  readonly raceId: string;
  readonly race: Race;
  readonly raceHash: string;
  readonly carSpecsHash: string;
  readonly laps: number;
  readonly carModel: CarModelName;
  readonly maxPlayers: number;
  readonly persistent: boolean;
  private readonly options: RoomOptions;
  private world: RoomWorld;
  private readonly slots = new Map<number, CarSlot>();
  private readonly members = new Set<RoomMember>();
  private readonly history: NetSnapshotState[] = [];
  private pendingEvents: NetRaceEvent[] = [];
  private queuedSnapshots: { state: NetSnapshotState; events: NetRaceEvent[] }[] = [];
  private nextCarId = 1;
  private raceNumber = 0;
  private finishedAtTick = -1;
  /** Ticks of the races before this one: room ticks keep increasing when a new race (World) starts. */
  private tickOffset = 0;
  private disposed = false;
  spectators = 0;
  /** Ticks stepped since the room opened (for the achieved-rate figures). */
  ticksRun = 0;

  constructor(options: RoomOptions) {
    this.options = options;
    this.id = options.id;
    this.name = options.name;
    this.raceId = options.raceId;
    this.race = options.race;
    this.raceHash = options.raceHash;
    this.carSpecsHash = options.carSpecsHash;
    this.laps = options.laps;
    this.carModel = options.carModel;
    this.maxPlayers = options.maxPlayers;
    this.persistent = options.persistent ?? false;
    this.world = this.newWorld();
    this.onCreate();
  }

  // ── lifecycle hooks ──────────────────────────────────────────────────────────────

  /** The room opens: bots take their places. */
  protected onCreate(): void {
    this.balanceBots();
  }

  /**
   * A player took a car (or a spectator came): the others get the new roster; the joiner gets its
   * own after `joined` (docs/protocol.md), from its endpoint.
   */
  protected onJoin(member: RoomMember, _carId: number | null): void {
    this.broadcastRoster(member);
  }

  /** A player's car left the race. */
  protected onLeave(_carId: number): void {
    this.broadcastRoster();
  }

  /** After each simulation step. */
  protected onTick(): void {
    // The finish check runs on snapshot ticks: a race's end is only seen in snapshots anyway.
    if (this.world.tick % this.options.snapshotEveryTicks !== 0) return;
    const phase = this.world.racePhase().phase;
    if (phase === 'finished') {
      if (this.finishedAtTick < 0) this.finishedAtTick = this.world.tick;
      if (this.world.tick - this.finishedAtTick >= (this.options.restartAfterTicks ?? 600))
        this.restartRace();
    }
  }

  /** The room closes. */
  protected onDispose(reason: string): void {
    for (const member of this.members)
      this.tell(member, 'onRoomClosed', () => member.onRoomClosed(this, reason));
    this.members.clear();
  }

  // ── membership ───────────────────────────────────────────────────────────────────

  /** The room's tick: the World's tick plus the ticks of earlier races. */
  get currentTick(): number {
    return this.tickOffset + this.world.tick;
  }

  /** Human players with a car (connected or waiting for a reconnection). */
  get players(): number {
    let count = 0;
    for (const slot of this.slots.values()) if (!slot.bot) count++;
    return count;
  }

  get bots(): number {
    return this.slots.size - this.players;
  }

  get memberCount(): number {
    return this.members.size;
  }

  get isDisposed(): boolean {
    return this.disposed;
  }

  phase(): RoomPhase {
    return roomPhase(this.world.racePhase().phase);
  }

  summary(): RoomSummary {
    return {
      id: this.id,
      name: this.name,
      raceId: this.raceId,
      players: this.players,
      maxPlayers: this.maxPlayers,
      bots: this.bots,
      spectators: this.spectators,
      phase: this.phase(),
      laps: this.laps,
      carModel: this.carModel,
    };
  }

  /** True when a player could take a car now. */
  hasPlace(): boolean {
    return this.players < this.maxPlayers;
  }

  /** Adds a member that receives snapshots; with a name, also gives it a car (returns its id). */
  /**
   * Adds a member that receives snapshots; with a name, also gives it a car (returns its id). Atomic:
   * when adding the car or rebalancing the bots throws, the room is as before and the error goes on.
   */
  join(member: RoomMember, driver?: { name: string; colour?: string | null }): number | null {
    if (this.disposed) throw new Error(`room ${this.id} is closed`);
    if (this.members.has(member)) throw new Error(`room ${this.id}: this member is in the room already`);
    if (driver && !this.hasPlace()) return null;
    let carId: number | null = null;
    try {
      if (driver) {
        carId = this.addCarSlot(driver.name, false, driver.colour ?? null);
        this.balanceBots();
      } else {
        this.spectators++;
      }
      this.members.add(member);
    } catch (error) {
      this.members.delete(member);
      if (carId !== null) {
        this.slots.delete(carId);
        if (this.world.car(carId)) this.world.removeCar(carId);
        this.balanceBots();
      } else if (!driver) {
        this.spectators--;
      }
      throw error;
    }
    this.onJoin(member, carId);
    return carId;
  }

  /** A returning player's member takes its old car back. */
  rejoin(member: RoomMember, carId: number): boolean {
    const slot = this.slots.get(carId);
    if (!slot || slot.bot) return false;
    slot.connected = true;
    slot.directInput = null;
    slot.queue.length = 0;
    this.members.add(member);
    this.onJoin(member, carId);
    return true;
  }

  /** The member stops receiving snapshots; its car (if any) stays until `removeCar`. */
  detach(member: RoomMember, carId: number | null): void {
    if (!this.members.delete(member)) return;
    if (carId === null) {
      this.spectators = Math.max(0, this.spectators - 1);
      return;
    }
    const slot = this.slots.get(carId);
    if (slot) {
      slot.connected = false;
      slot.queue.length = 0;
      slot.directInput = { ...neutralInput, brake: 1 };
      this.broadcastRoster();
    }
  }

  /** A player's car leaves the race for good. */
  removeCar(carId: number): void {
    if (this.disposed || !this.slots.has(carId)) return;
    this.world.removeCar(carId);
    this.slots.delete(carId);
    this.balanceBots();
    this.onLeave(carId);
  }

  /** Cars and who drives them, for the roster message. */
  roster(): RosterEntry[] {
    return [...this.slots.values()].map((slot) => ({
      carId: slot.carId,
      name: slot.name,
      bot: slot.bot,
      connected: slot.connected,
      ...(slot.colour === null ? {} : { colour: slot.colour }),
    }));
  }

  cars(): readonly CarState[] {
    return this.world.cars();
  }

  car(carId: number): CarState | undefined {
    return this.world.car(carId);
  }

  // ── inputs ───────────────────────────────────────────────────────────────────────

  /**
   * Queues tick-stamped inputs of a car. Sequence numbers at or below the last received are the
   * bundled repeats (ignored); ticks must increase and may not run more than `maxInputLeadTicks`
   * ahead of the server (more is a speed hack: rejected and counted).
   */
  submitInputs(carId: number, inputs: readonly NetInput[]): InputVerdict {
    const slot = this.slots.get(carId);
    const verdict: InputVerdict = { accepted: 0, duplicates: 0, rejected: 0 };
    if (!slot || slot.bot) return { ...verdict, rejected: inputs.length, reason: 'no such car' };
    const { maxInputLeadTicks, maxQueuedInputs } = this.options.limits;
    for (const input of inputs) {
      if (input.seq <= slot.lastReceivedSeq) {
        verdict.duplicates++;
        continue;
      }
      if (input.tick > this.currentTick + maxInputLeadTicks) {
        verdict.rejected++;
        verdict.reason = `input tick ${input.tick} is more than ${maxInputLeadTicks} ticks ahead of ${this.currentTick}`;
        continue;
      }
      if (input.tick <= slot.lastReceivedTick) {
        verdict.rejected++;
        verdict.reason = `input tick ${input.tick} does not increase (last ${slot.lastReceivedTick})`;
        continue;
      }
      if (slot.queue.length >= maxQueuedInputs) {
        verdict.rejected++;
        verdict.reason = 'input queue full';
        continue;
      }
      slot.lastReceivedSeq = input.seq;
      slot.lastReceivedTick = input.tick;
      slot.queue.push(input);
      verdict.accepted++;
    }
    return verdict;
  }

  /** Sets a car's input directly from now on (the book's clients send no tick stamps). */
  setDirectInput(carId: number, input: CarInput): void {
    const slot = this.slots.get(carId);
    if (slot && !slot.bot) slot.directInput = { ...input };
  }

  /** The sequence number of the last input applied to a car (0 = none). */
  lastAppliedSeq(carId: number): number {
    return this.slots.get(carId)?.lastAppliedSeq ?? 0;
  }

  /** A snapshot kept as a delta baseline, when still in the history. */
  baseline(tick: number): NetSnapshotState | undefined {
    for (let i = this.history.length - 1; i >= 0; i--)
      if (this.history[i].tick === tick) return this.history[i];
    return undefined;
  }

  // ── the tick ─────────────────────────────────────────────────────────────────────

  /**
   * One simulation step (called by the room loop); a snapshot every `snapshotEveryTicks`, which
   * `flush` sends.
   */
  tick(): void {
    if (this.disposed) return;
    const tick = this.currentTick;
    for (const slot of this.slots.values()) {
      if (slot.bot) continue;
      if (slot.directInput) {
        this.world.setInput(slot.carId, slot.directInput);
        if (slot.directInput.reset) slot.directInput = { ...slot.directInput, reset: false };
        continue;
      }
      // The newest input meant for this tick or earlier; later ones wait for their tick.
      let applied: NetInput | undefined;
      while (slot.queue.length > 0 && slot.queue[0].tick <= tick) applied = slot.queue.shift();
      if (applied) {
        this.world.setInput(slot.carId, carInputFromNet(applied));
        slot.lastAppliedSeq = applied.seq;
      }
    }
    this.world.step();
    this.ticksRun++;
    for (const event of toNetRaceEvents(this.world.drainEvents(), this.tickOffset, this.currentTick)) {
      if (this.pendingEvents.length < 512) this.pendingEvents.push(event);
    }
    this.onTick();
    if (this.currentTick % this.options.snapshotEveryTicks === 0) this.queueSnapshot();
  }

  /** Takes the snapshot of this tick; `flush` sends it. */
  private queueSnapshot(): void {
    const state = this.snapshotState();
    this.history.push(state);
    if (this.history.length > HISTORY) this.history.shift();
    this.queuedSnapshots.push({ state, events: this.pendingEvents });
    this.pendingEvents = [];
  }

  /**
   * Sends the snapshots the ticks since the last flush took (the room loop flushes every room once a
   * pass, after all the rooms' ticks, so the simulation runs without socket writes in between).
   */
  flush(): void {
    const queued = this.queuedSnapshots;
    if (queued.length === 0) return;
    this.queuedSnapshots = [];
    if (this.disposed) return;
    for (const { state, events } of queued) {
      const frames = new SnapshotFrames(state, events);
      for (const member of this.members) {
        // `tell`'s boundary, without a closure per member and snapshot (this is the hottest call).
        try {
          member.onSnapshot(this, state, events, frames);
        } catch (error) {
          member.onFailure?.('onSnapshot', error);
        }
      }
    }
  }

  /** The quantised state of every car now, sorted by id, with live race positions. */
  snapshotState(): NetSnapshotState {
    const cars = [...this.world.cars()];
    const ranks = liveRanks(cars);
    const netCars: NetCarState[] = cars
      .map((car) => netCarState(car, ranks.get(car.id) ?? 0, this.slots.get(car.id)?.connected === false))
      .sort((a, b) => a.id - b.id);
    const status = this.world.racePhase();
    return {
      tick: this.currentTick,
      status: {
        phase: roomPhase(status.phase),
        countdownTicks: Math.max(0, Math.round(status.countdownTicksLeft ?? 0)),
      },
      cars: netCars,
    };
  }

  /** Closes the room: members are told, the World dropped. */
  dispose(reason: string): void {
    if (this.disposed) return;
    this.disposed = true;
    this.onDispose(reason);
  }

  // ── internals ────────────────────────────────────────────────────────────────────

  private get botSkill(): number {
    return this.options.botSkill ?? 0.8;
  }

  private newWorld(): RoomWorld {
    const { race, seed, laps, carModel, createWorld } = this.options;
    return createWorld({ race, seed: (seed + this.raceNumber * 7919) >>> 0, laps, carModel });
  }

  private addCarSlot(name: string, bot: boolean, colour: string | null = null): number {
    const carId = this.nextCarId++;
    this.world.addCar(bot ? { id: carId, name, bot: { skill: this.botSkill } } : { id: carId, name });
    this.slots.set(carId, {
      carId,
      name,
      colour,
      bot,
      connected: true,
      queue: [],
      lastReceivedSeq: 0,
      lastReceivedTick: -1,
      lastAppliedSeq: 0,
      directInput: null,
    });
    return carId;
  }

  /** Bots fill the places players leave empty, up to the room's bot count. */
  private balanceBots(): void {
    const wanted = Math.max(0, Math.min(this.options.bots, this.maxPlayers - this.players));
    let bots = this.bots;
    while (bots > wanted) {
      const last = [...this.slots.values()].reverse().find((slot) => slot.bot);
      if (!last) break;
      // The World first: if it throws, the slot and the car are both still there (join rolls back).
      this.world.removeCar(last.carId);
      this.slots.delete(last.carId);
      bots--;
    }
    while (bots < wanted) {
      const carId = this.nextCarId;
      this.addCarSlot(`Bot ${carId}`, true);
      bots++;
    }
  }

  /** A new race on the same track with the same cars (players keep their car ids). */
  private restartRace(): void {
    this.raceNumber++;
    this.finishedAtTick = -1;
    this.tickOffset += this.world.tick;
    this.world = this.newWorld();
    for (const slot of this.slots.values()) {
      this.world.addCar(
        slot.bot
          ? { id: slot.carId, name: slot.name, bot: { skill: this.botSkill } }
          : { id: slot.carId, name: slot.name },
      );
    }
    this.broadcastRoster();
  }

  /** Every member (but `except`) gets the roster; one member's failure does not stop the others'. */
  private broadcastRoster(except?: RoomMember): void {
    for (const member of this.members) {
      if (member !== except) this.tell(member, 'onRoster', () => member.onRoster(this));
    }
  }

  /** Calls one member; a throw is that member's failure (its connection closes), never the room's. */
  private tell(member: RoomMember, what: string, call: () => void): void {
    try {
      call();
    } catch (error) {
      member.onFailure?.(what, error);
    }
  }
}

function roomPhase(phase: string): RoomPhase {
  return phase === 'countdown' || phase === 'racing' || phase === 'finished' ? phase : 'waiting';
}

/** Live positions: finished cars by finishing place, then laps, checkpoints passed, distance to the next. */
export function liveRanks(cars: readonly CarState[]): Map<number, number> {
  const order = [...cars].sort((a, b) => {
    const af = a.finishRank > 0 ? a.finishRank : Number.POSITIVE_INFINITY;
    const bf = b.finishRank > 0 ? b.finishRank : Number.POSITIVE_INFINITY;
    if (af !== bf) return af - bf;
    if (a.gatesPassed !== b.gatesPassed) return b.gatesPassed - a.gatesPassed;
    if (a.distanceToNext !== b.distanceToNext) return a.distanceToNext - b.distanceToNext;
    return a.id - b.id;
  });
  return new Map(order.map((car, i) => [car.id, i + 1]));
}
