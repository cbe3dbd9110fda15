import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  type CarModelName,
  defaultArcadeSpec,
  defaultClassicSpec,
  parseRace,
  type Race,
  type RaceWarning,
  type RoomSummary,
} from '@nvmc/core';
import type { ServerLimits } from '../limits';
import { Room, type WorldFactory } from './room';

/**
 * The rooms of one server process: lists them, creates them (within the room limit), finds one by id
 * or the best one to quick-join, and closes rooms nobody is in. Also holds the resources clients
 * fetch by hash: race files and car specs (content-addressed, so clients can cache them).
 */

export interface LoadedRace {
  raceId: string;
  race: Race;
  /** The file as served (what the client parses). */
  text: string;
  hash: string;
}

export interface CreateRoomRequest {
  name: string;
  raceId: string;
  laps: number;
  carModel: CarModelName;
  maxPlayers: number;
  bots: number;
  persistent?: boolean;
  /** The player creating it (counted against `maxRoomsPerPlayer`); absent for the server's own rooms. */
  creatorId?: number;
  /** The creator's IP address (counted against `maxRoomsPerAddress`). */
  creatorAddress?: string;
  /** An already loaded race (the v1 room's, from `--v1-race`). */
  loadedRace?: LoadedRace;
}

export interface LobbyOptions {
  racesDir: string;
  defaultRaceId: string;
  limits: ServerLimits;
  snapshotEveryTicks: number;
  createWorld: WorldFactory;
  /** Called for each new room (the server adds it to the loop). */
  onRoomCreated: (room: Room) => void;
  onRoomClosed: (room: Room) => void;
  seed?: number;
  /** Bots filling the empty places of quick-joined rooms. */
  quickJoinBots?: number;
  /**
   * Room ids `first`, `first + step`, …: each worker of a machine (`nvmc start --workers`) or node
   * (`--redis`) has its own series, so ids are unique across them. Default 1, 2, 3, …
   */
  roomIds?: { first: number; step: number };
}

/** Places of the rooms quick-join opens. */
export const quickRoomPlaces = 8;

export class LobbyError extends Error {
  constructor(
    readonly code: number,
    message: string,
  ) {
    super(message);
  }
}

const raceIdPattern = /^[a-z0-9][a-z0-9-]{0,39}$/;

/** Content hash used to address resources: first 16 hex digits of SHA-256. */
export function contentHash(text: string): string {
  return createHash('sha256').update(text).digest('hex').slice(0, 16);
}

/** Loads and checks a race file's text (book format or nvmc-race/2), with the reader's warnings. */
export function loadRaceText(
  raceId: string,
  text: string,
  fileName?: string,
): LoadedRace & { warnings: RaceWarning[] } {
  const { race, warnings } = parseRace(text, fileName ? { fileName } : {});
  return { raceId, race, text, hash: contentHash(text), warnings };
}

export class Lobby {
  private readonly options: LobbyOptions;
  private readonly rooms = new Map<number, Room>();
  private readonly races = new Map<string, LoadedRace>();
  private readonly resources = new Map<string, { kind: 'race' | 'carSpecs'; body: string }>();
  private readonly emptySince = new Map<number, number>();
  /** Creator (player id and address) of each open room a player created. */
  private readonly creators = new Map<number, { id: number; address?: string }>();
  private nextRoomId: number;
  private readonly roomIdStep: number;

  constructor(options: LobbyOptions) {
    this.options = options;
    this.nextRoomId = options.roomIds?.first ?? 1;
    this.roomIdStep = options.roomIds?.step ?? 1;
  }

  /** Takes the next id of this lobby's series (for a room the directory may ask it to open). */
  allocateRoomId(): number {
    const id = this.nextRoomId;
    this.nextRoomId += this.roomIdStep;
    return id;
  }

  get size(): number {
    return this.rooms.size;
  }

  /**
   * Car places the open rooms hold (each its `maxPlayers`: players and bots together never exceed
   * it), against `maxSimulatedCars`.
   */
  get reservedCars(): number {
    let cars = 0;
    for (const room of this.rooms.values()) cars += room.maxPlayers;
    return cars;
  }

  list(): RoomSummary[] {
    return [...this.rooms.values()].map((room) => room.summary());
  }

  all(): Room[] {
    return [...this.rooms.values()];
  }

  find(id: number): Room | undefined {
    return this.rooms.get(id);
  }

  /** A resource by content hash. */
  resource(hash: string): { kind: 'race' | 'carSpecs'; body: string } | undefined {
    return this.resources.get(hash);
  }

  /** Reads `<racesDir>/<raceId>.json` once and keeps it. */
  race(raceId: string): LoadedRace {
    const cached = this.races.get(raceId);
    if (cached) return cached;
    if (!raceIdPattern.test(raceId)) throw new LobbyError(4009, `race id "${raceId}" is not a race name`);
    let text: string;
    try {
      text = readFileSync(join(this.options.racesDir, `${raceId}.json`), 'utf8');
    } catch {
      throw new LobbyError(4009, `race "${raceId}" does not exist`);
    }
    const loaded = loadRaceText(raceId, text);
    this.addRace(loaded);
    return loaded;
  }

  private addRace(loaded: LoadedRace): void {
    this.races.set(loaded.raceId, loaded);
    this.resources.set(loaded.hash, { kind: 'race', body: loaded.text });
  }

  /** Opens a room; `id` is one `allocateRoomId` gave (default: the next of the series). */
  create(request: CreateRoomRequest, id?: number): Room {
    const { limits } = this.options;
    if (id !== undefined && this.rooms.has(id)) throw new Error(`room ${id} is open already`);
    if (this.rooms.size >= limits.maxRooms) {
      throw new LobbyError(4005, `the server has its maximum of ${limits.maxRooms} rooms`);
    }
    if (request.creatorId !== undefined) {
      let created = 0;
      let fromAddress = 0;
      for (const creator of this.creators.values()) {
        if (creator.id === request.creatorId) created++;
        if (request.creatorAddress !== undefined && creator.address === request.creatorAddress) fromAddress++;
      }
      if (created >= limits.maxRoomsPerPlayer) {
        throw new LobbyError(4005, `a player may have at most ${limits.maxRoomsPerPlayer} rooms open`);
      }
      if (fromAddress >= limits.maxRoomsPerAddress) {
        throw new LobbyError(4005, `one address may have at most ${limits.maxRoomsPerAddress} rooms open`);
      }
    }
    const maxPlayers = Math.min(request.maxPlayers, limits.maxPlayersPerRoom);
    if (this.reservedCars + maxPlayers > limits.maxSimulatedCars) {
      throw new LobbyError(
        4005,
        `the server simulates at most ${limits.maxSimulatedCars} cars and has ${limits.maxSimulatedCars - this.reservedCars} places left`,
      );
    }
    const loaded = request.loadedRace ?? this.race(request.raceId || this.options.defaultRaceId);
    if (request.loadedRace) this.addRace(loaded);
    const specsText = JSON.stringify(request.carModel === 'classic' ? defaultClassicSpec : defaultArcadeSpec);
    const carSpecsHash = contentHash(specsText);
    this.resources.set(carSpecsHash, { kind: 'carSpecs', body: specsText });
    id ??= this.allocateRoomId();
    const room = new Room({
      id,
      name: request.name || `Room ${id}`,
      raceId: loaded.raceId,
      race: loaded.race,
      raceHash: loaded.hash,
      carSpecsHash,
      laps: request.laps,
      carModel: request.carModel,
      maxPlayers,
      bots: Math.min(request.bots, limits.maxPlayersPerRoom),
      seed: ((this.options.seed ?? 1) * 1_000_003 + id) >>> 0,
      snapshotEveryTicks: this.options.snapshotEveryTicks,
      limits,
      createWorld: this.options.createWorld,
      persistent: request.persistent,
    });
    this.rooms.set(id, room);
    if (request.creatorId !== undefined) {
      this.creators.set(id, { id: request.creatorId, address: request.creatorAddress });
    }
    this.options.onRoomCreated(room);
    return room;
  }

  /** The fullest room with a free place (players stay together), or a new default room. */
  quickJoinRoom(): Room {
    let best: Room | undefined;
    for (const room of this.rooms.values()) {
      if (!room.hasPlace() || room.phase() === 'finished') continue;
      if (!best || room.players > best.players) best = room;
    }
    return best ?? this.createQuickRoom();
  }

  /** A new room as quick-join opens them: the default race, 3 laps, arcade, 8 places. */
  createQuickRoom(id?: number): Room {
    return this.create(
      {
        name: '',
        raceId: this.options.defaultRaceId,
        laps: 3,
        carModel: 'arcade',
        maxPlayers: quickRoomPlaces,
        bots: this.options.quickJoinBots ?? 0,
      },
      id,
    );
  }

  /** Closes rooms that have had no members and no waiting cars for `idleMs`. */
  closeIdleRooms(now: number, idleMs: number): void {
    for (const room of this.rooms.values()) {
      if (room.persistent || room.memberCount > 0 || room.players > 0) {
        this.emptySince.delete(room.id);
        continue;
      }
      const since = this.emptySince.get(room.id) ?? now;
      this.emptySince.set(room.id, since);
      if (now - since >= idleMs) this.close(room, 'empty');
    }
  }

  close(room: Room, reason: string): void {
    if (!this.rooms.delete(room.id)) return;
    this.emptySince.delete(room.id);
    this.creators.delete(room.id);
    room.dispose(reason);
    this.options.onRoomClosed(room);
  }

  closeAll(reason: string): void {
    for (const room of [...this.rooms.values()]) this.close(room, reason);
  }
}
