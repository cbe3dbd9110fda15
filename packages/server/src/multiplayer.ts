import type { IncomingMessage, Server } from 'node:http';
import type { Duplex } from 'node:stream';
import { World } from '@nvmc/core';
import { WebSocketServer } from 'ws';
import { AddressLimits } from './address-limits';
import type { ProcessState, RoomDirectory } from './directory/room-directory';
import type { Connection } from './endpoints/connection';
import { V1Session } from './endpoints/v1-endpoint';
import { V2Session } from './endpoints/v2-endpoint';
import { originAllowed } from './http/origin-policy';
import type { RequestHandler } from './http/request-handler';
import { requestPath } from './http/request-path';
import { checkSnapshotHz, defaultLimits, defaultRates, type ServerLimits, type ServerRates } from './limits';
import { createLogger, type Logger } from './log';
import { ServerMetrics } from './metrics';
import { PlayerRegistry } from './players';
import { DroppedTicksLog } from './rooms/dropped-ticks-log';
import { type LoadedRace, Lobby } from './rooms/lobby';
import type { Room, WorldFactory } from './rooms/room';
import { RoomLoop } from './rooms/room-loop';
import type { ServerContext } from './server-context';

/**
 * The multiplayer half of the game server: the WebSocket endpoints `/ws` (protocol v2, binary) and
 * `/nvmc` and `/` (the book's v1 JSON: its clients connect to the root) on the HTTP server's port,
 * the lobby and its rooms on one drift-free loop, the heartbeat, `/metrics`, and a clean shutdown
 * with a close code.
 */

export interface MultiplayerOptions {
  /** Folder of `<raceId>.json` race files rooms are created from. */
  racesDir: string;
  /** Race of quick-joined rooms (and of the v1 room without `v1Race`). */
  defaultRaceId?: string;
  /** The race book clients drive (`nvmc start --v1-race FILE`), already loaded. */
  v1Race?: LoadedRace;
  /** Bots in the v1 room (and in quick-joined rooms) filling empty places. */
  bots?: number;
  /**
   * Opens the v1 room ("Book race") at start, so it is in the lobby for v2 players before any book
   * client logs in (`nvmc start`); otherwise it opens with the first v1 login.
   */
  openV1Room?: boolean;
  limits?: Partial<ServerLimits>;
  rates?: Partial<ServerRates>;
  log?: Logger;
  seed?: number;
  /** How long an empty room stays open (ms). */
  idleRoomMs?: number;
  /** Builds a room's World (the core World by default). */
  createWorld?: WorldFactory;
  /**
   * Origins (besides the server's own and localhost) whose pages may open the WebSocket endpoints;
   * `*` allows any.
   */
  allowedOrigins?: readonly string[];
  /** Called after every room tick with its duration in ms (benchmarks). */
  onRoomTick?: (roomId: number, milliseconds: number) => void;
  /**
   * The rooms of the other workers or nodes, and the way players move between them (docs/scaling.md);
   * omitted: this process is the whole server.
   */
  directory?: RoomDirectory;
  /** Room ids and player ids of this process's series (unique across workers and nodes). */
  roomIds?: { first: number; step: number };
  playerIds?: { first: number; step: number };
}

export interface Multiplayer {
  context: ServerContext;
  loop: RoomLoop;
  /** Serves `/metrics`. */
  metricsHandler: RequestHandler;
  /** Live connections of both protocols. */
  readonly connectionCount: number;
  /** The live connections' socket state (for audits and tests: queued bytes, ids, addresses). */
  connections(): Connection[];
  /** Closes every room and socket with `code` (1001 "going away" on shutdown). */
  close(code?: number, reason?: string): void;
  /** Cuts the sockets still open after `close` (a peer that does not read never completes the close handshake). */
  terminate(): void;
  /** This process's rooms and players, as the room directory publishes them. */
  processState(): ProcessState;
}

const defaultWorld: WorldFactory = ({ race, seed, laps, carModel }) =>
  new World({ race, seed, laps, carModel });

/** What the server needs of an endpoint session: its socket state and whether it said hello (LOGIN in v1). */
interface Session {
  readonly socketConnection: Connection;
  readonly greeted: boolean;
}

export function attachMultiplayer(http: Server, options: MultiplayerOptions): Multiplayer {
  const limits: ServerLimits = { ...defaultLimits, ...options.limits };
  const rates: ServerRates = { ...defaultRates, ...options.rates };
  checkSnapshotHz(rates.snapshotHz, rates.tickHz);
  const log = options.log ?? createLogger();
  const metrics = new ServerMetrics();
  const startedAt = performance.now();
  const droppedTicks = new DroppedTicksLog(log);
  const loop = new RoomLoop({
    tickHz: rates.tickHz,
    // Up to 10 ticks (167 ms) are caught up after a stall, so a room's tick stays on the wall clock
    // that clients' clock sync assumes; beyond that the room drops ticks rather than spiral.
    maxCatchUpTicks: 10,
    onTick: (room, milliseconds) => {
      metrics.observeTick(milliseconds);
      options.onRoomTick?.(room.id, milliseconds);
    },
    onDroppedTicks: (room, ticks) => droppedTicks.record(room.id, ticks),
    // A room whose tick throws is closed (its members are told); the other rooms and the process go on.
    onRoomError: (room, error) => {
      log.error('room.failed', {
        room: room.id,
        error: error instanceof Error ? error.stack : String(error),
      });
      loop.remove(room);
      const failed = lobby.find(room.id);
      if (failed) lobby.close(failed, 'error');
    },
  });
  const lobby = new Lobby({
    racesDir: options.racesDir,
    defaultRaceId: options.defaultRaceId ?? 'city',
    limits,
    snapshotEveryTicks: rates.tickHz / rates.snapshotHz,
    createWorld: options.createWorld ?? defaultWorld,
    seed: options.seed,
    quickJoinBots: options.bots ?? 0,
    roomIds: options.roomIds,
    onRoomCreated: (room) => {
      loop.add(room);
      log.info('room.created', { room: room.id, race: room.raceId, carModel: room.carModel });
    },
    onRoomClosed: (room) => {
      loop.remove(room);
      log.info('room.closed', { room: room.id });
    },
  });
  let v1Room: Room | undefined;
  const context: ServerContext = {
    lobby,
    players: new PlayerRegistry(options.playerIds),
    directory: options.directory,
    limits,
    rates,
    log,
    metrics,
    addresses: new AddressLimits(limits),
    serverTime: () => performance.now() - startedAt,
    v1Room: () => {
      if (!v1Room || v1Room.isDisposed) {
        v1Room = lobby.create({
          name: 'Book race',
          raceId: options.v1Race?.raceId ?? options.defaultRaceId ?? 'city',
          loadedRace: options.v1Race,
          laps: 3,
          carModel: 'classic',
          maxPlayers: limits.maxPlayersPerRoom,
          bots: options.bots ?? 0,
          persistent: true,
        });
      }
      return v1Room;
    },
  };

  const sessions = new Set<Session>();
  let nextConnectionId = 1;
  let closing = false;
  const v2Server = new WebSocketServer({ noServer: true, maxPayload: limits.maxPayloadBytes });
  const v1Server = new WebSocketServer({ noServer: true, maxPayload: limits.maxPayloadBytes });
  /** The endpoints by path: v2 on /ws, the book's v1 on /nvmc and on / (where its clients connect). */
  const endpoints: Record<string, 'v1' | 'v2'> = { '/ws': 'v2', '/nvmc': 'v1', '/': 'v1' };

  /** Answers an upgrade we do not take with an HTTP status and closes the socket. */
  const refuse = (socket: Duplex, status: string, reason: string, address: string | undefined) => {
    log.info('connection.refused', { status, reason, address });
    if (!socket.writable) {
      socket.destroy();
      return;
    }
    socket.end(
      `HTTP/1.1 ${status}\r\nconnection: close\r\ncontent-type: text/plain\r\ncontent-length: ${Buffer.byteLength(reason) + 1}\r\n\r\n${reason}\n`,
    );
  };

  const upgrade = (request: IncomingMessage, socket: Duplex, head: Buffer) => {
    const address = request.socket.remoteAddress ?? '';
    const path = requestPath(request.url);
    if (path === undefined)
      return refuse(socket, '400 Bad Request', 'the request target is not a URL', address);
    const protocol = Object.hasOwn(endpoints, path) ? endpoints[path] : undefined;
    if (!protocol) return refuse(socket, '404 Not Found', `no WebSocket endpoint at ${path}`, address);
    if (closing || sessions.size >= limits.maxConnections) {
      return refuse(socket, '503 Service Unavailable', 'the server is full', address);
    }
    if (!originAllowed(request, options.allowedOrigins)) {
      return refuse(socket, '403 Forbidden', 'pages of this origin may not connect', address);
    }
    if (!context.addresses.openSocket(address)) {
      return refuse(
        socket,
        '429 Too Many Requests',
        `at most ${limits.maxSocketsPerAddress} connections from one address`,
        address,
      );
    }
    let opened = false;
    // The socket may go away during the handshake: give the address's place back.
    socket.once('close', () => {
      if (!opened) context.addresses.closeSocket(address);
    });
    const server = protocol === 'v2' ? v2Server : v1Server;
    server.handleUpgrade(request, socket, head, (ws) => {
      opened = true;
      const id = nextConnectionId++;
      const session: Session =
        protocol === 'v2'
          ? new V2Session(ws, id, context, address, socket)
          : new V1Session(ws, id, context, undefined, address);
      sessions.add(session);
      log.info('connection.opened', { connection: id, endpoint: path, address });
      const helloTimer = setTimeout(() => {
        session.socketConnection.guard('hello_timeout', () => {
          if (!session.socketConnection.closed && !session.greeted) ws.close(4000, 'no hello');
        });
      }, limits.helloTimeoutMs);
      helloTimer.unref();
      ws.on('close', (code) => {
        clearTimeout(helloTimer);
        if (sessions.delete(session)) context.addresses.closeSocket(address);
        log.info('connection.closed', { connection: id, code });
      });
    });
  };

  // Everything about an upgrade runs inside a try, and its socket gets an 'error' listener first
  // (Node removes its own before 'upgrade'): a target that does not parse, or a reset after a
  // refusal, is that one request's end, never the process's.
  const onUpgrade = (request: IncomingMessage, socket: Duplex, head: Buffer) => {
    socket.on('error', () => {});
    try {
      upgrade(request, socket, head);
    } catch (error) {
      log.error('connection.upgrade_failed', { error: error instanceof Error ? error.stack : String(error) });
      socket.destroy();
    }
  };
  http.on('upgrade', onUpgrade);

  // Heartbeat: a WebSocket ping every interval; a socket that missed two pongs is terminated.
  const heartbeat = setInterval(() => {
    for (const session of sessions) {
      const connection = session.socketConnection;
      connection.guard('heartbeat', () => {
        // Counted before the check, so the second unanswered ping terminates it at this beat.
        connection.countMissedPong();
        if (connection.missedPongs >= 2) {
          metrics.kicked('heartbeat');
          log.warn('connection.heartbeat_lost', { connection: connection.id, protocol: connection.protocol });
          connection.closed = true;
          connection.socket.terminate();
          return;
        }
        connection.ping();
      });
    }
    droppedTicks.flush();
    context.addresses.sweep();
  }, limits.heartbeatMs);
  heartbeat.unref();

  const idleRoomMs = options.idleRoomMs ?? 60_000;
  const idle = setInterval(
    () => lobby.closeIdleRooms(performance.now(), idleRoomMs),
    Math.min(1000, Math.max(50, idleRoomMs / 2)),
  );
  idle.unref();

  if (options.openV1Room) context.v1Room();
  metrics.roomsGauge = () => lobby.size;
  metrics.clientsGauge = () => sessions.size;
  loop.start();

  return {
    context,
    loop,
    get connectionCount() {
      return sessions.size;
    },
    connections: () => [...sessions].map((session) => session.socketConnection),
    processState: () => ({
      rooms: lobby.list(),
      players: context.players
        .all()
        .map(
          (player) =>
            [player.tokenHex, player.id, player.name, player.roomId] as [
              string,
              number,
              string,
              number | null,
            ],
        ),
    }),
    metricsHandler: (request, response) => {
      if (requestPath(request.url) !== '/metrics') return false;
      response.writeHead(200, { 'content-type': 'text/plain; version=0.0.4; charset=utf-8' });
      response.end(metrics.render());
      return true;
    },
    terminate() {
      for (const session of sessions) session.socketConnection.socket.terminate();
    },
    close(code = 1001, reason = 'server shutting down') {
      if (closing) return;
      closing = true;
      log.info('server.closing', { code, reason, connections: sessions.size, rooms: lobby.size });
      clearInterval(heartbeat);
      clearInterval(idle);
      options.directory?.close();
      loop.stop();
      lobby.closeAll('shutdown');
      // Players waiting out their reconnection grace have nothing to come back to.
      context.players.forgetAll();
      for (const session of sessions) session.socketConnection.socket.close(code, reason);
      v2Server.close();
      v1Server.close();
      http.off('upgrade', onUpgrade);
    },
  };
}
