import type { Duplex } from 'node:stream';
import {
  type ClientMessage,
  decodeClientMessage,
  encodeServerMessage,
  errorCodes,
  type NetRaceEvent,
  type NetSnapshotState,
  PROTOCOL_VERSION,
  ProtocolError,
  protocolLimits,
  type ServerMessage,
} from '@nvmc/core';
import type { RawData, WebSocket } from 'ws';
import type { QuickJoinPlace, TokenClaim, Transfer } from '../directory/room-directory';
import { cleanPlayerName } from '../limits';
import type { Player } from '../players';
import { LobbyError } from '../rooms/lobby';
import type { Room, RoomMember } from '../rooms/room';
import type { SnapshotFrames } from '../rooms/snapshot-frames';
import type { ServerContext } from '../server-context';
import { Connection } from './connection';

/**
 * Protocol v2 on `/ws` (docs/protocol.md): one `V2Session` per socket. It validates every frame
 * (binary, rate, decodable, allowed in this state), answers lobby requests, puts the player's car
 * in a room and sends that room's snapshots, delta-encoded against the newest snapshot the client
 * acknowledged (Quake 3), in full when there is none or it is too old.
 */
export class V2Session implements RoomMember {
  private readonly connection: Connection;
  private player: Player | null = null;
  /** The car colour this connection's hello carried (`#rrggbb`), null for none. */
  private colour: string | null = null;
  private room: Room | null = null;
  private carId: number | null = null;
  /** Newest snapshot tick the client has acknowledged in this room (null: send in full). */
  private ackTick: number | null = null;
  /** Events of snapshots skipped for backpressure, sent with the next one. */
  private heldEvents: NetRaceEvent[] = [];
  private rejectedInputs = 0;
  /**
   * Frames that arrived while a room-directory request of this session was out (in order; null
   * when none is out): they are handled once it is answered, so a session's messages never overtake.
   */
  private waitingFrames: { data: RawData; isBinary: boolean }[] | null = null;
  /** Told to move to another process: frames are ignored until the client closes this socket. */
  private redirected = false;

  constructor(
    socket: WebSocket,
    id: number,
    private readonly context: ServerContext,
    address = '',
    /** The socket `ws` upgraded (snapshot frames are written to it whole; see `Connection.sendFrame`). */
    stream?: Duplex,
  ) {
    this.connection = new Connection(
      socket,
      id,
      'v2',
      context.limits,
      context.metrics,
      context.log,
      address,
      stream,
    );
    // Every handler runs inside the connection's error boundary: a throw closes this socket (1011).
    socket.on('message', (data, isBinary) =>
      this.connection.guard('frame', () => this.onFrame(data, isBinary)),
    );
    socket.on('close', () => this.connection.guard('close', () => this.onClose()));
    socket.on('error', () => {});
  }

  get socketConnection(): Connection {
    return this.connection;
  }

  /** True once hello was accepted. */
  get greeted(): boolean {
    return this.player !== null;
  }

  /**
   * Sends one message. The lobby's answers (pong, room list, resource, error) are dropped while the
   * socket has more than `sendDropBytes` queued; welcome, joined, roster and left always go out.
   */
  private send(message: ServerMessage, baseline?: NetSnapshotState): void {
    this.connection.send(
      encodeServerMessage(message, baseline),
      essential.has(message.type) ? 'essential' : 'droppable',
    );
  }

  private error(code: number, message: string): void {
    this.send({ type: 'error', code, message: message.slice(0, 200) });
  }

  private onFrame(data: RawData, isBinary: boolean): void {
    // A kicked or failed connection's frames still in flight are not handled.
    if (this.connection.closed || this.redirected) return;
    if (this.waitingFrames) {
      if (this.waitingFrames.length >= maxWaitingFrames) {
        this.connection.kick(4001, 'too many messages while the room directory answered', 'flood');
        return;
      }
      this.waitingFrames.push({ data, isBinary });
      return;
    }
    const bytes = toBytes(data);
    if (!this.connection.admit(bytes.length)) return;
    if (!isBinary) {
      this.connection.kick(errorCodes.badMessage, 'protocol v2 frames are binary', 'garbage');
      return;
    }
    let message: ClientMessage;
    try {
      message = decodeClientMessage(bytes);
    } catch (error) {
      if (!(error instanceof ProtocolError)) throw error;
      this.connection.kick(errorCodes.badMessage, error.message, 'garbage');
      return;
    }
    if (!this.player && message.type !== 'hello') {
      this.connection.kick(errorCodes.badMessage, `${message.type} before hello`, 'garbage');
      return;
    }
    try {
      this.handle(message);
    } catch (error) {
      if (!(error instanceof LobbyError)) throw error; // the boundary: logged, this connection 1011
      this.error(error.code, error.message);
    }
  }

  private handle(message: ClientMessage): void {
    switch (message.type) {
      case 'hello': {
        // The picked colour belongs to this connection: a reconnection or a redirect says hello again.
        this.colour = message.colour?.toLowerCase() ?? null;
        this.hello(message.protocol, message.name, message.token);
        return;
      }
      case 'listRooms': {
        // This process's rooms, then those of the other workers or nodes.
        const rooms = this.context.lobby.list();
        if (this.context.directory) rooms.push(...this.context.directory.remoteRooms());
        this.send({ type: 'roomList', rooms: rooms.slice(0, protocolLimits.roomsPerList) });
        return;
      }
      case 'createRoom': {
        if (!this.context.addresses.allowRoomCreation(this.connection.address)) {
          this.error(
            errorCodes.rateLimited,
            `at most ${this.context.limits.roomCreationsPerMinute} rooms a minute from one address`,
          );
          return;
        }
        const room = this.context.lobby.create({
          name: cleanPlayerName(message.name, this.context.limits.maxNameLength) ?? '',
          raceId: message.raceId,
          laps: message.laps,
          carModel: message.carModel,
          maxPlayers: message.maxPlayers,
          bots: message.bots,
          creatorId: this.player?.id,
          creatorAddress: this.connection.address,
        });
        this.joinRoom(room, false);
        return;
      }
      case 'joinRoom': {
        const { directory } = this.context;
        if (message.roomId === 0 && directory) {
          if (this.room) this.leaveRoom();
          this.afterDirectory(directory.quickJoin(this.context.lobby.allocateRoomId()), (place) =>
            this.takePlace(place, message.spectate),
          );
          return;
        }
        const room =
          message.roomId === 0 ? this.context.lobby.quickJoinRoom() : this.context.lobby.find(message.roomId);
        const elsewhere = room ? undefined : directory?.locate(message.roomId);
        if (elsewhere) {
          this.moveTo(elsewhere, { roomId: message.roomId, spectate: message.spectate });
          return;
        }
        if (!room) {
          this.error(errorCodes.roomNotFound, `room ${message.roomId} does not exist`);
          return;
        }
        this.joinRoom(room, message.spectate);
        return;
      }
      case 'leaveRoom':
        this.leaveRoom();
        this.send({ type: 'left' });
        return;
      case 'input': {
        this.input(message.ackTick, message.inputs);
        return;
      }
      case 'ping': {
        this.send({
          type: 'pong',
          clientTime: message.clientTime,
          serverTime: this.context.serverTime(),
          serverTick: this.room?.currentTick ?? 0,
        });
        return;
      }
      case 'ack':
        this.acknowledge(message.tick);
        return;
      case 'resourceRequest': {
        // Each resource is fetched once per room joined; a client asking again and again (for ~20
        // bytes in, a race file out) is closed rather than served without end.
        if (++this.connection.resourcesServed > this.context.limits.maxResourceRequests) {
          this.connection.kick(
            1008,
            `more than ${this.context.limits.maxResourceRequests} resource requests`,
            'resource_flood',
          );
          return;
        }
        const resource = this.context.lobby.resource(message.hash);
        if (!resource) {
          this.error(errorCodes.unknownResource, `no resource ${message.hash}`);
          return;
        }
        this.send({ type: 'resource', hash: message.hash, kind: resource.kind, body: resource.body });
        return;
      }
    }
  }

  private hello(protocol: number, name: string, token: Uint8Array | undefined): void {
    if (this.player) {
      this.connection.kick(errorCodes.badMessage, 'second hello', 'garbage');
      return;
    }
    if (protocol !== PROTOCOL_VERSION) {
      this.error(
        errorCodes.badMessage,
        `protocol ${protocol} is not supported (this server speaks ${PROTOCOL_VERSION})`,
      );
      this.connection.close(errorCodes.badMessage, 'unsupported protocol');
      return;
    }
    const cleaned = cleanPlayerName(name, this.context.limits.maxNameLength);
    if (!cleaned) {
      this.error(errorCodes.badName, 'a name needs at least one letter or digit');
      this.connection.close(errorCodes.badName, 'bad name');
      return;
    }
    const { players, directory } = this.context;
    const returning = token ? players.byTokenBytes(token) : undefined;
    if (!returning && token && directory) {
      // A token this process never gave: the player may come from another worker or node.
      this.afterDirectory(directory.claimToken(Buffer.from(token).toString('hex')), (claim) =>
        this.helloClaimed(cleaned, claim),
      );
      return;
    }
    if (returning) {
      // The same player again: take over from a dropped (or stale) connection.
      if (returning.dropTimer) clearTimeout(returning.dropTimer);
      returning.dropTimer = null;
      const previous = returning.connection as V2Session | null;
      if (previous && previous !== this) previous.replaced();
      returning.connection = this;
      this.player = returning;
      // The token that resumed is spent; the welcome carries the next one.
      players.rotateToken(returning);
      this.sendWelcome();
      const room = returning.roomId !== null ? this.context.lobby.find(returning.roomId) : undefined;
      if (room && returning.carId !== null && room.rejoin(this, returning.carId)) {
        this.room = room;
        this.carId = returning.carId;
        this.ackTick = null;
        this.sendJoined(room);
        this.context.log.info('player.resumed', {
          player: returning.id,
          room: room.id,
          car: returning.carId,
        });
      } else {
        returning.roomId = null;
        returning.carId = null;
      }
      return;
    }
    this.player = players.create(cleaned, this);
    this.sendWelcome();
    this.context.log.info('player.hello', {
      player: this.player.id,
      name: cleaned,
      connection: this.connection.id,
    });
  }

  /** The answer of the directory about a token from elsewhere. */
  private helloClaimed(name: string, claim: TokenClaim): void {
    const { players, log } = this.context;
    switch (claim.kind) {
      case 'transfer': {
        const { transfer } = claim;
        this.player = players.adopt(transfer.playerId, transfer.name, this);
        this.sendWelcome();
        log.info('player.arrived', { player: transfer.playerId, room: transfer.roomId });
        const room = this.context.lobby.find(transfer.roomId);
        if (room) this.joinRoom(room, transfer.spectate);
        else this.error(errorCodes.roomNotFound, `room ${transfer.roomId} does not exist`);
        this.settle(transfer.reservation);
        return;
      }
      case 'roomGone': {
        this.player = players.adopt(claim.playerId, claim.name, this);
        this.sendWelcome();
        log.info('player.room_gone', { player: claim.playerId, room: claim.roomId });
        this.error(
          errorCodes.roomNotFound,
          `room ${claim.roomId ?? '?'} is gone: the server process that ran it stopped; you are back in the lobby`,
        );
        return;
      }
      case 'elsewhere':
        // Another process holds this player (a reconnection that reached the wrong one).
        this.redirect(claim.url, claim.roomId);
        return;
      case 'unknown':
        this.player = players.create(name, this);
        this.sendWelcome();
        log.info('player.hello', { player: this.player.id, name, connection: this.connection.id });
        return;
    }
  }

  /** Quick-join's place from the directory: a room here (opened now if new), or another process's. */
  private takePlace(place: QuickJoinPlace, spectate: boolean): void {
    if (place.url !== null) {
      this.moveTo(place.url, { roomId: place.roomId, spectate, reservation: place.reservation });
      return;
    }
    let room = this.context.lobby.find(place.roomId);
    try {
      if (!room && place.create) room = this.context.lobby.createQuickRoom(place.roomId);
    } catch (error) {
      this.context.directory?.release(place.reservation);
      throw error;
    }
    if (room) this.joinRoom(room, spectate);
    else this.error(errorCodes.roomNotFound, `room ${place.roomId} does not exist`);
    this.settle(place.reservation);
  }

  /** The player is in (or did not get in): publish, then give the held place back (in that order). */
  private settle(reservation: string | undefined): void {
    const { directory } = this.context;
    if (!directory) return;
    directory.publishNow();
    if (reservation) directory.release(reservation);
  }

  /** Hands this player to the process at `url`, then tells the client to go there. */
  private moveTo(url: string, where: Omit<Transfer, 'playerId' | 'name'>): void {
    const player = this.player!;
    const directory = this.context.directory!;
    if (this.room) this.leaveRoom();
    const transfer: Transfer = { playerId: player.id, name: player.name, ...where };
    this.afterDirectory(directory.offerTransfer(player.tokenHex, transfer), () => {
      this.context.log.info('player.moved', { player: player.id, room: where.roomId, to: url });
      // The player is the other process's now; this socket only waits for the client to close it.
      this.context.players.forget(player);
      this.player = null;
      this.redirect(url, where.roomId);
    });
  }

  private redirect(url: string, roomId: number): void {
    this.send({ type: 'redirect', url, roomId });
    this.redirected = true;
    // A client that does not follow is closed after a while.
    setTimeout(() => this.connection.close(1000, 'redirected'), redirectCloseMs).unref();
  }

  /**
   * Runs `then` with the directory's answer; frames arriving meanwhile wait and are handled after,
   * in order. A failed request (the directory unreachable) is an error message to this client.
   */
  private afterDirectory<T>(request: Promise<T>, then: (value: T) => void): void {
    this.waitingFrames = [];
    request
      .then(
        (value) => this.connection.guard('directory', () => then(value)),
        (error: Error) =>
          this.connection.guard('directory', () => {
            this.context.log.warn('directory.failed', {
              connection: this.connection.id,
              error: error.message,
            });
            if (!this.player) {
              this.connection.close(1011, 'the room directory is unavailable');
              return;
            }
            this.error(errorCodes.roomNotFound, `the room directory is unavailable: ${error.message}`);
          }),
      )
      .finally(() => {
        const waiting = this.waitingFrames ?? [];
        this.waitingFrames = null;
        for (let i = 0; i < waiting.length; i++) {
          if (this.waitingFrames) {
            // A frame started another request: the rest wait for that one.
            (this.waitingFrames as { data: RawData; isBinary: boolean }[]).unshift(...waiting.slice(i));
            return;
          }
          const frame = waiting[i];
          this.connection.guard('frame', () => this.onFrame(frame.data, frame.isBinary));
        }
      });
  }

  private sendWelcome(): void {
    const player = this.player!;
    this.send({
      type: 'welcome',
      playerId: player.id,
      token: player.token,
      serverTime: this.context.serverTime(),
      tickRate: this.context.rates.tickHz,
      snapshotRate: this.context.rates.snapshotHz,
    });
  }

  private sendJoined(room: Room): void {
    this.send({
      type: 'joined',
      roomId: room.id,
      carId: this.carId ?? 0,
      raceHash: room.raceHash,
      carSpecsHash: room.carSpecsHash,
      laps: room.laps,
      carModel: room.carModel,
      serverTick: room.currentTick,
    });
    this.send({ type: 'roster', cars: room.roster() });
  }

  private joinRoom(room: Room, spectate: boolean): void {
    const player = this.player!;
    if (this.room) this.leaveRoom();
    if (spectate && room.spectators >= this.context.limits.maxSpectatorsPerRoom) {
      this.error(errorCodes.roomFull, `room ${room.id} has no place for another spectator`);
      return;
    }
    const carId = room.join(this, spectate ? undefined : { name: player.name, colour: this.colour });
    if (!spectate && carId === null) {
      this.error(errorCodes.roomFull, `room ${room.id} is full`);
      return;
    }
    this.room = room;
    this.carId = carId;
    this.ackTick = null;
    this.heldEvents = [];
    player.roomId = room.id;
    player.carId = carId;
    this.sendJoined(room);
    this.context.log.info('room.joined', { player: player.id, room: room.id, car: carId, spectate });
  }

  private leaveRoom(): void {
    const room = this.room;
    if (!room) return;
    room.detach(this, this.carId);
    if (this.carId !== null) room.removeCar(this.carId);
    this.context.log.info('room.left', { player: this.player?.id, room: room.id, car: this.carId });
    this.room = null;
    this.carId = null;
    if (this.player) {
      this.player.roomId = null;
      this.player.carId = null;
    }
  }

  private acknowledge(tick: number): void {
    if (!this.room || tick > this.room.currentTick) return;
    if (this.ackTick === null || tick > this.ackTick) this.ackTick = tick;
  }

  private input(ackTick: number, inputs: Parameters<Room['submitInputs']>[1]): void {
    this.acknowledge(ackTick);
    if (!this.room || this.carId === null) {
      this.error(errorCodes.notInRoom, 'inputs need a car in a room');
      return;
    }
    const verdict = this.room.submitInputs(this.carId, inputs);
    if (verdict.rejected === 0) return;
    this.rejectedInputs += verdict.rejected;
    if (this.rejectedInputs > this.context.limits.maxRejectedInputs) {
      this.connection.kick(
        errorCodes.speedHack,
        `too many rejected inputs (${verdict.reason})`,
        'speed_hack',
      );
    }
  }

  // ── RoomMember ─────────────────────────────────────────────────────────────────

  onSnapshot(
    room: Room,
    state: NetSnapshotState,
    events: readonly NetRaceEvent[],
    frames: SnapshotFrames,
  ): void {
    const allEvents = this.heldEvents.length ? [...this.heldEvents, ...events] : events;
    if (this.connection.congested()) {
      // Skip rather than queue: a slow client gets fewer snapshots, never an unbounded buffer.
      this.heldEvents = allEvents.slice(-protocolLimits.eventsPerSnapshot);
      this.context.metrics.snapshotsSkipped++;
      return;
    }
    const held = this.heldEvents.length > 0;
    this.heldEvents = [];
    const baseline = this.ackTick !== null ? room.baseline(this.ackTick) : undefined;
    const lastInputSeq = this.carId !== null ? room.lastAppliedSeq(this.carId) : 0;
    if (held) {
      // Events of skipped snapshots make this client's snapshot unlike the others: its own encoding.
      this.send(
        {
          type: 'snapshot',
          ...state,
          baseTick: baseline ? baseline.tick : null,
          lastInputSeq,
          events: allEvents.slice(-protocolLimits.eventsPerSnapshot),
        },
        baseline,
      );
    } else {
      this.connection.sendFrame(frames.frameFor(baseline, lastInputSeq));
    }
    this.context.metrics.snapshotsSent++;
  }

  onRoster(room: Room): void {
    this.send({ type: 'roster', cars: room.roster() });
  }

  onFailure(what: string, error: unknown): void {
    this.connection.fail(`room.${what}`, error);
  }

  onRoomClosed(room: Room, reason: string): void {
    if (this.room !== room) return;
    this.room = null;
    this.carId = null;
    if (this.player) {
      this.player.roomId = null;
      this.player.carId = null;
    }
    if (reason === 'shutdown') return;
    this.send({ type: 'left' });
  }

  // ── connection lifecycle ───────────────────────────────────────────────────────

  /** Another connection took this player over (a reconnection): close this one quietly. */
  private replaced(): void {
    if (this.room) this.room.detach(this, this.carId);
    this.room = null;
    this.player = null;
    this.connection.close(errorCodes.replaced, 'replaced by a newer connection');
  }

  private onClose(): void {
    this.connection.closed = true;
    const player = this.player;
    if (!player) return;
    this.player = null;
    const room = this.room;
    this.room = null;
    if (room) room.detach(this, this.carId);
    if (!room || this.carId === null) {
      this.context.players.forget(player);
      return;
    }
    // Keep the car and the place for the grace period; a hello with the token resumes them.
    player.connection = null;
    const carId = this.carId;
    this.context.log.info('player.dropped', { player: player.id, room: room.id, car: carId });
    player.dropTimer = setTimeout(() => {
      player.dropTimer = null;
      if (player.connection) return;
      try {
        room.removeCar(carId);
        this.context.log.info('player.expired', { player: player.id, room: room.id, car: carId });
      } catch (error) {
        // The connection is gone: nothing to close, but the timer must not take the process with it.
        this.context.log.error('player.expiry_failed', { player: player.id, error: String(error) });
      } finally {
        this.context.players.forget(player);
      }
    }, this.context.limits.reconnectGraceMs);
    player.dropTimer.unref?.();
  }
}

/** Messages sent even when the socket is backed up (the session's state depends on them). */
const essential = new Set<ServerMessage['type']>(['welcome', 'joined', 'roster', 'left', 'redirect']);

/** Frames a session may send while one room-directory request is out (more: closed for flooding). */
const maxWaitingFrames = 64;
/** A redirected client that keeps this socket open is closed after this long (ms). */
const redirectCloseMs = 10_000;

function toBytes(data: RawData): Uint8Array {
  if (Array.isArray(data)) return new Uint8Array(Buffer.concat(data));
  if (data instanceof ArrayBuffer) return new Uint8Array(data);
  return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
}
