import type { IncomingMessage, Server } from 'node:http';
import type { Duplex } from 'node:stream';
import { World } from '@nvmc/core';
import { WebSocketServer } from 'ws';
import type { Connection } from './endpoints/connection';
import { V1Session } from './endpoints/v1-endpoint';
import { V2Session } from './endpoints/v2-endpoint';
import type { RequestHandler } from './game-server';
import { checkSnapshotHz, defaultLimits, defaultRates, type ServerLimits, type ServerRates } from './limits';
import { createLogger, type Logger } from './log';
import { ServerMetrics } from './metrics';
import { PlayerRegistry } from './players';
import { type LoadedRace, Lobby } from './rooms/lobby';
import type { Room, WorldFactory } from './rooms/room';
import { RoomLoop } from './rooms/room-loop';
import type { ServerContext } from './server-context';

/**
 * The multiplayer half of the game server: the WebSocket endpoints `/ws` (protocol v2, binary) and
 * `/nvmc` (the book's v1 JSON) on the HTTP server's port, the lobby and its rooms on one drift-free
 * loop, the heartbeat, `/metrics`, and a clean shutdown with a close code.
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
  /** Called after every room tick with its duration in ms (benchmarks). */
  onRoomTick?: (roomId: number, milliseconds: number) => void;
}

export interface Multiplayer {
  context: ServerContext;
  loop: RoomLoop;
  /** Serves `/metrics`. */
  metricsHandler: RequestHandler;
  /** Live connections of both protocols. */
  readonly connectionCount: number;
  /** Closes every room and socket with `code` (1001 "going away" on shutdown). */
  close(code?: number, reason?: string): void;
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
  const loop = new RoomLoop({
    tickHz: rates.tickHz,
    // Up to 10 ticks (167 ms) are caught up after a stall, so a room's tick stays on the wall clock
    // that clients' clock sync assumes; beyond that the room drops ticks rather than spiral.
    maxCatchUpTicks: 10,
    onTick: (room, milliseconds) => {
      metrics.observeTick(milliseconds);
      options.onRoomTick?.(room.id, milliseconds);
    },
    onDroppedTicks: (room, ticks) => log.warn('room.dropped_ticks', { room: room.id, ticks }),
  });
  const lobby = new Lobby({
    racesDir: options.racesDir,
    defaultRaceId: options.defaultRaceId ?? 'city',
    limits,
    snapshotEveryTicks: rates.tickHz / rates.snapshotHz,
    createWorld: options.createWorld ?? defaultWorld,
    seed: options.seed,
    quickJoinBots: options.bots ?? 0,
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
    players: new PlayerRegistry(),
    limits,
    rates,
    log,
    metrics,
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
  const servers = {
    '/ws': new WebSocketServer({ noServer: true, maxPayload: limits.maxPayloadBytes }),
    '/nvmc': new WebSocketServer({ noServer: true, maxPayload: limits.maxPayloadBytes }),
  } as const;

  const onUpgrade = (request: IncomingMessage, socket: Duplex, head: Buffer) => {
    const path = new URL(request.url ?? '/', 'http://localhost').pathname as keyof typeof servers;
    const server = servers[path];
    if (!server || closing || sessions.size >= limits.maxConnections) {
      const status = server ? '503 Service Unavailable' : '404 Not Found';
      socket.end(`HTTP/1.1 ${status}\r\nconnection: close\r\ncontent-length: 0\r\n\r\n`);
      return;
    }
    server.handleUpgrade(request, socket, head, (ws) => {
      const id = nextConnectionId++;
      const session: Session =
        path === '/ws' ? new V2Session(ws, id, context) : new V1Session(ws, id, context);
      sessions.add(session);
      log.info('connection.opened', {
        connection: id,
        endpoint: path,
        address: request.socket.remoteAddress,
      });
      const helloTimer = setTimeout(() => {
        if (!session.socketConnection.closed && !session.greeted) {
          ws.close(4000, 'no hello');
        }
      }, limits.helloTimeoutMs);
      helloTimer.unref();
      ws.on('close', (code) => {
        clearTimeout(helloTimer);
        sessions.delete(session);
        log.info('connection.closed', { connection: id, code });
      });
    });
  };
  http.on('upgrade', onUpgrade);

  // Heartbeat: a WebSocket ping every interval; a socket that missed two pongs is terminated.
  const heartbeat = setInterval(() => {
    for (const session of sessions) {
      const connection = session.socketConnection;
      if (connection.missedPongs >= 2) {
        metrics.kicked('heartbeat');
        log.warn('connection.heartbeat_lost', { connection: connection.id, protocol: connection.protocol });
        connection.closed = true;
        connection.socket.terminate();
        continue;
      }
      connection.missedPongs++;
      connection.socket.ping();
    }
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
    metricsHandler: (request, response) => {
      if (new URL(request.url ?? '/', 'http://localhost').pathname !== '/metrics') return false;
      response.writeHead(200, { 'content-type': 'text/plain; version=0.0.4; charset=utf-8' });
      response.end(metrics.render());
      return true;
    },
    close(code = 1001, reason = 'server shutting down') {
      if (closing) return;
      closing = true;
      log.info('server.closing', { code, reason, connections: sessions.size, rooms: lobby.size });
      clearInterval(heartbeat);
      clearInterval(idle);
      loop.stop();
      lobby.closeAll('shutdown');
      // Players waiting out their reconnection grace have nothing to come back to.
      context.players.forgetAll();
      for (const session of sessions) session.socketConnection.socket.close(code, reason);
      for (const server of Object.values(servers)) server.close();
      http.off('upgrade', onUpgrade);
    },
  };
}
