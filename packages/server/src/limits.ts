import { protocolLimits } from '@nvmc/core';

/**
 * Every limit the multiplayer server enforces, with its default, in one place (as the ws library
 * names its options). A server is created with `{ ...defaultLimits, ...overrides }`.
 */
export interface ServerLimits {
  /** Largest WebSocket frame a client may send (ws `maxPayload`); larger frames close with 1009. */
  maxPayloadBytes: number;
  /** Token bucket per connection: sustained messages per second … */
  messagesPerSecond: number;
  /** … and the burst it allows. A connection that empties it is kicked. */
  messageBurst: number;
  /** Interval of WebSocket pings; a connection that misses two pongs is terminated. */
  heartbeatMs: number;
  /** How long a dropped player's car and place are kept for a reconnection with the token. */
  reconnectGraceMs: number;
  maxRooms: number;
  /** Open rooms one player may have created (so one client cannot take every room). */
  maxRoomsPerPlayer: number;
  maxPlayersPerRoom: number;
  maxSpectatorsPerRoom: number;
  maxConnections: number;
  /** Player names: characters after cleaning (letters, digits, spaces and a little punctuation). */
  maxNameLength: number;
  /** A client's snapshots are skipped while its socket has more than this many bytes queued. */
  backpressureBytes: number;
  /** How far ahead of the server's tick an input may be stamped (more is a speed hack). */
  maxInputLeadTicks: number;
  /** Inputs buffered per player at most (one per tick is all the server consumes). */
  maxQueuedInputs: number;
  /** Rejected inputs tolerated per connection before it is kicked as a cheat. */
  maxRejectedInputs: number;
  /** Messages a client may send before hello (anything but hello closes the connection). */
  helloTimeoutMs: number;
  /** Open rooms created from one IP address (every connection is a new player, so per player is not enough). */
  maxRoomsPerAddress: number;
  /** Room creations one address may make: sustained per minute … */
  roomCreationsPerMinute: number;
  /** … and the burst it allows; beyond, createRoom answers `error 4001` (the connection stays). */
  roomCreationBurst: number;
  /**
   * Cars the server simulates at most, bots included: every room reserves its `maxPlayers` places
   * when it is created, so the room table cannot outgrow what one loop ticks at 60 Hz.
   */
  maxSimulatedCars: number;
  /** TCP connections the HTTP server accepts at once (Node's `server.maxConnections`). */
  maxHttpConnections: number;
  /** TCP connections (HTTP and WebSocket) from one IP address at once; more are answered 429 and closed. */
  maxConnectionsPerAddress: number;
  /** WebSocket connections from one IP address at once; more upgrades are answered 429. */
  maxSocketsPerAddress: number;
  /** Book (v1) logins from one IP address at once; more close with 4012. */
  maxV1LoginsPerAddress: number;
  /** A TCP connection that has not sent a complete request (or upgrade) within this is destroyed. */
  firstRequestTimeoutMs: number;
  /** Keep-alive: an idle HTTP connection is closed after this (Node's `keepAliveTimeout`). */
  keepAliveTimeoutMs: number;
  /** Keep-alive: requests served on one connection before it is closed (`maxRequestsPerSocket`). */
  maxRequestsPerSocket: number;
  /** Above this many bytes queued on a socket, only essential messages are sent (the rest dropped). */
  sendDropBytes: number;
  /** Above this many bytes queued on a socket, the connection is closed with 1008. */
  sendCloseBytes: number;
  /** Resources (race files, car specs) served to one connection at most; more close with 1008. */
  maxResourceRequests: number;
}

export const defaultLimits: Readonly<ServerLimits> = {
  maxPayloadBytes: 4096,
  messagesPerSecond: 120,
  messageBurst: 240,
  heartbeatMs: 5000,
  reconnectGraceMs: 20_000,
  maxRooms: 200,
  maxRoomsPerPlayer: 3,
  maxPlayersPerRoom: 16,
  maxSpectatorsPerRoom: 32,
  maxConnections: 4000,
  maxNameLength: 20,
  backpressureBytes: 64 * 1024,
  maxInputLeadTicks: 60,
  maxQueuedInputs: 120,
  maxRejectedInputs: 600,
  helloTimeoutMs: 10_000,
  maxRoomsPerAddress: 6,
  roomCreationsPerMinute: 12,
  roomCreationBurst: 6,
  maxSimulatedCars: 1024,
  maxHttpConnections: 8192,
  maxConnectionsPerAddress: 64,
  maxSocketsPerAddress: 32,
  maxV1LoginsPerAddress: 4,
  firstRequestTimeoutMs: 10_000,
  keepAliveTimeoutMs: 5000,
  maxRequestsPerSocket: 1000,
  sendDropBytes: 1024 * 1024,
  sendCloseBytes: 4 * 1024 * 1024,
  maxResourceRequests: 32,
};

/** How fast rooms run and talk. */
export interface ServerRates {
  /** Simulation ticks per second (the World's TICK_RATE). */
  tickHz: number;
  /** Snapshots per second sent to each client, 10–60. */
  snapshotHz: number;
}

export const defaultRates: Readonly<ServerRates> = { tickHz: 60, snapshotHz: 20 };

/** Checks a snapshot rate option: 10–60 and a divisor of the tick rate's ticks (one snapshot every n ticks). */
export function checkSnapshotHz(snapshotHz: number, tickHz = 60): number {
  if (!Number.isInteger(snapshotHz) || snapshotHz < 10 || snapshotHz > 60 || tickHz % snapshotHz !== 0) {
    throw new RangeError(`server: snapshotHz ${snapshotHz} must be one of 10, 12, 15, 20, 30, 60`);
  }
  return snapshotHz;
}

/**
 * Cleans a player or room name for showing to others: NFC, only letters, digits, spaces and `_-.'`
 * (no markup, no control or invisible characters), runs of spaces collapsed, at most `maxLength`
 * characters and — after normalisation, which can grow a string (U+FA6C, 3 bytes, becomes a 4-byte
 * character) — at most `maxBytes` UTF-8 bytes, the protocol's field limit, so the result always
 * encodes. Returns undefined when nothing is left.
 */
export function cleanPlayerName(
  name: string,
  maxLength: number,
  maxBytes: number = protocolLimits.nameBytes,
): string | undefined {
  const cleaned = name
    .normalize('NFC')
    .replace(/[^\p{L}\p{N} _\-.']/gu, '')
    .replace(/\s+/g, ' ')
    .trim();
  const characters = cutToUtf8Bytes(Array.from(cleaned).slice(0, maxLength).join(''), maxBytes).trim();
  return characters.length > 0 ? characters : undefined;
}

/** The longest prefix of `text`, cut between code points, whose UTF-8 encoding fits in `maxBytes`. */
export function cutToUtf8Bytes(text: string, maxBytes: number): string {
  let bytes = 0;
  let result = '';
  for (const character of text) {
    const size = Buffer.byteLength(character, 'utf8');
    if (bytes + size > maxBytes) break;
    bytes += size;
    result += character;
  }
  return result;
}
