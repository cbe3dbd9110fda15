/**
 * Protocol v2 messages (docs/protocol.md): every frame is one binary WebSocket message
 * `[version byte][type byte][fields…]`. Client → server types are 0x01–0x0f, server → client 0x81–0x8f.
 * These are the decoded values; `v2-codec.ts` turns them into bytes and back.
 */

export const PROTOCOL_VERSION = 2;

export const ClientMessageType = {
  hello: 0x01,
  listRooms: 0x02,
  createRoom: 0x03,
  joinRoom: 0x04,
  leaveRoom: 0x05,
  input: 0x06,
  ping: 0x07,
  ack: 0x08,
  resourceRequest: 0x09,
} as const;

export const ServerMessageType = {
  welcome: 0x81,
  roomList: 0x82,
  joined: 0x83,
  resource: 0x84,
  roster: 0x85,
  snapshot: 0x86,
  pong: 0x87,
  error: 0x88,
  left: 0x89,
  redirect: 0x8a,
} as const;

/** Field limits both ends enforce. */
export const protocolLimits = {
  /** Player and room names, UTF-8 bytes. */
  nameBytes: 48,
  raceIdBytes: 64,
  hashBytes: 64,
  /** A reconnection token is exactly this many bytes (or absent). */
  tokenBytes: 16,
  /** Inputs bundled in one input message. */
  inputsPerMessage: 8,
  roomsPerList: 256,
  carsPerSnapshot: 64,
  eventsPerSnapshot: 128,
  errorMessageBytes: 256,
  /** The address in a `redirect` (UTF-8 bytes). */
  redirectUrlBytes: 512,
  /** A race file or car specs sent as a resource (server → client only). */
  resourceBytes: 8 * 1024 * 1024,
} as const;

export type CarModelName = 'arcade' | 'classic';
export const carModelCodes: readonly CarModelName[] = ['arcade', 'classic'];

export type RoomPhase = 'waiting' | 'countdown' | 'racing' | 'finished';
export const roomPhaseCodes: readonly RoomPhase[] = ['waiting', 'countdown', 'racing', 'finished'];

export type ResourceKind = 'race' | 'carSpecs';
export const resourceKindCodes: readonly ResourceKind[] = ['race', 'carSpecs'];

/** One tick of driver input as it travels: throttle/brake 0–255, steer −127…127. */
export interface NetInput {
  /** Monotonic per connection, starting at 1. */
  seq: number;
  /** The server tick this input is meant for. */
  tick: number;
  throttle: number;
  brake: number;
  steer: number;
  handbrake: boolean;
  reset: boolean;
}

export type ClientMessage =
  /** `colour`: the car colour the player picked, `#rrggbb` (optional, ours only: not in the book's protocol). */
  | { type: 'hello'; protocol: number; name: string; token?: Uint8Array; colour?: string }
  | { type: 'listRooms' }
  | {
      type: 'createRoom';
      name: string;
      raceId: string;
      laps: number;
      carModel: CarModelName;
      maxPlayers: number;
      bots: number;
    }
  /** roomId 0 = quick join (the fullest open room, or a new one). */
  | { type: 'joinRoom'; roomId: number; spectate: boolean }
  | { type: 'leaveRoom' }
  /** `ackTick`: the newest snapshot tick the client has (Quake 3's delta baseline acknowledgement). */
  | { type: 'input'; ackTick: number; inputs: NetInput[] }
  | { type: 'ping'; clientTime: number }
  | { type: 'ack'; tick: number }
  | { type: 'resourceRequest'; hash: string };

export interface RoomSummary {
  id: number;
  name: string;
  raceId: string;
  players: number;
  maxPlayers: number;
  bots: number;
  spectators: number;
  phase: RoomPhase;
  laps: number;
  carModel: CarModelName;
}

export interface RosterEntry {
  carId: number;
  name: string;
  bot: boolean;
  /** False while a dropped player's car waits for them to reconnect. */
  connected: boolean;
  /** The car colour its player picked (`#rrggbb`, lower case); absent: the paint of its id. */
  colour?: string;
}

/** One car as a snapshot carries it: every field an integer in the quantised units of quantise.ts. */
export interface NetCarState {
  id: number;
  /** Position, cm. */
  x: number;
  y: number;
  z: number;
  /** Heading, 1/65536 turn. */
  yaw: number;
  /** Linear velocity, cm/s. */
  vx: number;
  vy: number;
  vz: number;
  /** Angular velocity about y, mrad/s. */
  yawRate: number;
  lap: number;
  checkpoint: number;
  /** Live race position, 1 = leading (0 = not ranked). */
  rank: number;
  /** Bit set of `carFlags`. */
  flags: number;
}

export const carFlags = { finished: 1, wrongWay: 2, bot: 4, disconnected: 8, dnf: 16 } as const;

export type NetRaceEventKind = 'lap' | 'checkpoint' | 'finish' | 'wrongWay' | 'reset' | 'start' | 'dnf';
export const raceEventCodes: readonly NetRaceEventKind[] = [
  'lap',
  'checkpoint',
  'finish',
  'wrongWay',
  'reset',
  'start',
  'dnf',
];

/** A race event: which car, the tick it happened, and one number (lap, rank, lap time in ticks…). */
export interface NetRaceEvent {
  kind: NetRaceEventKind;
  carId: number;
  tick: number;
  value: number;
}

/** The race-wide part of a snapshot. */
export interface NetRaceStatus {
  phase: RoomPhase;
  /** Ticks until the start during the countdown, else 0. */
  countdownTicks: number;
}

/** A complete (undeltaed) snapshot: what the client rebuilds, what the server keeps as baselines. */
export interface NetSnapshotState {
  tick: number;
  status: NetRaceStatus;
  /** Sorted by id. */
  cars: NetCarState[];
}

/**
 * A snapshot message: the full state plus what is per client. On the wire the cars are delta-encoded
 * against `baseTick` (a snapshot the client acknowledged); `baseTick` null = sent in full.
 */
export interface SnapshotMessage extends NetSnapshotState {
  type: 'snapshot';
  baseTick: number | null;
  /** The last input sequence number the server applied for this client (0 = none yet). */
  lastInputSeq: number;
  events: NetRaceEvent[];
}

export type ServerMessage =
  | {
      type: 'welcome';
      playerId: number;
      token: Uint8Array;
      /** Server clock, ms. */
      serverTime: number;
      tickRate: number;
      snapshotRate: number;
    }
  | { type: 'roomList'; rooms: RoomSummary[] }
  | {
      type: 'joined';
      roomId: number;
      /** Own car id; 0 when spectating. */
      carId: number;
      raceHash: string;
      carSpecsHash: string;
      laps: number;
      carModel: CarModelName;
      serverTick: number;
    }
  | { type: 'resource'; hash: string; kind: ResourceKind; body: string }
  | { type: 'roster'; cars: RosterEntry[] }
  | SnapshotMessage
  | { type: 'pong'; clientTime: number; serverTime: number; serverTick: number }
  | { type: 'error'; code: number; message: string }
  | { type: 'left' }
  /**
   * The room asked for lives on another server process or node: open a socket to `url` (absolute, or
   * relative to the current socket's address) and say hello there with the reconnection token; the
   * server there knows the player and puts them in room `roomId`.
   */
  | { type: 'redirect'; url: string; roomId: number };

/** Error codes of the `error` message (and WebSocket close codes where the server disconnects). */
export const errorCodes = {
  badMessage: 4000,
  rateLimited: 4001,
  notInRoom: 4002,
  roomFull: 4003,
  roomNotFound: 4004,
  tooManyRooms: 4005,
  badName: 4006,
  speedHack: 4007,
  unknownResource: 4008,
  badRace: 4009,
  heartbeat: 4010,
  replaced: 4011,
  serverShutdown: 1001,
} as const;
