import { bookBitsFromInput, type CarState, errorCodes, inputFromBookBits } from '@nvmc/core';
import type { RawData, WebSocket } from 'ws';
import { LobbyError } from '../rooms/lobby';
import type { Room, RoomMember } from '../rooms/room';
import type { ServerContext } from '../server-context';
import { Connection, closeCodes, type Priority } from './connection';
import {
  parseV1ClientMessage,
  type V1ClientMessage,
  V1Code,
  type V1DynamicState,
  type V1PlayerRecord,
  V1ProtocolError,
  v1Frame,
} from './v1-messages';

/**
 * The book's protocol on `/nvmc` (shared/formats/book-protocol-v1.md), so the book's own `nvmc.js`
 * clients race unmodified in the v1 room beside v2 players: LOGIN answers the player's record, JOIN
 * and LEAVE follow the room's roster, STATE goes out at the snapshot rate with every car, PING is
 * answered with PONG echoing its `t`, INPUT sets the car's keys, RESET puts it back on the track.
 * Times are the server's wall clock in Unix milliseconds, as the book client's clock sync expects.
 */
export class V1Session implements RoomMember {
  private readonly connection: Connection;
  private room: Room | null = null;
  private carId: number | null = null;
  /** Cars this client has been told about (JOIN sent, no LEAVE yet). */
  private readonly known = new Set<number>();
  /** This connection holds one of its address's `maxV1LoginsPerAddress`. */
  private holdsLogin = false;

  constructor(
    socket: WebSocket,
    id: number,
    private readonly context: ServerContext,
    private readonly clock: () => number = () => Date.now(),
    address = '',
  ) {
    this.connection = new Connection(socket, id, 'v1', context.limits, context.metrics, context.log, address);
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

  /** True once LOGIN was answered. */
  get greeted(): boolean {
    return this.carId !== null;
  }

  private send(code: number, payload: unknown, priority: Priority = 'essential'): void {
    this.connection.send(v1Frame(code, this.clock(), payload), priority);
  }

  private onFrame(data: RawData, isBinary: boolean): void {
    // A kicked or failed connection's frames still in flight are not handled.
    if (this.connection.closed) return;
    const text = Buffer.isBuffer(data) ? data : Array.isArray(data) ? Buffer.concat(data) : Buffer.from(data);
    if (!this.connection.admit(text.length)) return;
    if (isBinary) {
      this.connection.kick(errorCodes.badMessage, 'v1 frames are JSON text', 'garbage');
      return;
    }
    let message: V1ClientMessage;
    try {
      message = parseV1ClientMessage(text.toString('utf8'));
    } catch (error) {
      if (!(error instanceof V1ProtocolError)) throw error;
      this.connection.kick(errorCodes.badMessage, error.message, 'garbage');
      return;
    }
    this.handle(message);
  }

  private handle(message: V1ClientMessage): void {
    switch (message.type) {
      case 'none':
        return;
      case 'login':
        this.login();
        return;
      case 'logout':
        this.logout();
        return;
      case 'ping':
        this.send(V1Code.pong, { r: message.t }, 'droppable');
        return;
      case 'pong':
        // Answer to a PING of ours; the WebSocket heartbeat already tracks liveness.
        return;
      case 'reset':
        if (this.room && this.carId !== null) {
          const car = this.room.car(this.carId);
          const bits = car ? bookBitsFromInput(car.input) : 0;
          this.room.setDirectInput(this.carId, { ...inputFromBookBits(bits), reset: true });
        }
        return;
      case 'input':
        if (!this.room || this.carId === null) {
          this.connection.kick(errorCodes.notInRoom, 'INPUT before LOGIN', 'garbage');
          return;
        }
        this.room.setDirectInput(this.carId, inputFromBookBits(message.bits));
        return;
    }
  }

  private login(): void {
    if (this.carId !== null) {
      this.connection.kick(errorCodes.badMessage, 'second LOGIN', 'garbage');
      return;
    }
    // The book client has no message for a refusal: close with the code and a reason.
    if (!this.context.addresses.loginV1(this.connection.address)) {
      this.connection.kick(
        closeCodes.addressLimit,
        `at most ${this.context.limits.maxV1LoginsPerAddress} book logins from one address`,
        'address_limit',
      );
      return;
    }
    this.holdsLogin = true;
    let room: Room;
    try {
      room = this.context.v1Room();
    } catch (error) {
      if (!(error instanceof LobbyError)) throw error;
      this.connection.close(error.code, error.message);
      return;
    }
    const carId = room.join(this, { name: `Book ${this.connection.id}` });
    if (carId === null) {
      this.connection.close(errorCodes.roomFull, 'the race is full');
      return;
    }
    this.room = room;
    this.carId = carId;
    const own = room.car(carId);
    if (own) this.send(V1Code.login, playerRecord(own));
    // Everyone already in the race (JOIN goes before any STATE, which it reaches first).
    this.onRoster(room);
    this.context.log.info('v1.login', { connection: this.connection.id, room: room.id, car: carId });
  }

  private logout(): void {
    this.send(V1Code.logout, {});
    this.leave();
    this.connection.close(1000, 'logged out');
  }

  private leave(): void {
    const room = this.room;
    if (!room || this.carId === null) return;
    room.detach(this, this.carId);
    room.removeCar(this.carId);
    this.context.log.info('v1.left', { connection: this.connection.id, room: room.id, car: this.carId });
    this.room = null;
  }

  private onClose(): void {
    this.connection.closed = true;
    if (this.holdsLogin) this.context.addresses.logoutV1(this.connection.address);
    this.holdsLogin = false;
    this.leave();
  }

  // ── RoomMember ─────────────────────────────────────────────────────────────────

  onSnapshot(room: Room): void {
    if (this.connection.congested()) {
      this.context.metrics.snapshotsSkipped++;
      return;
    }
    this.connection.send(v1StateFrame(room.cars(), this.clock()), 'droppable');
    this.context.metrics.snapshotsSent++;
  }

  onRoster(room: Room): void {
    if (this.carId === null) return;
    const present = new Set<number>();
    const joining: Record<string, V1PlayerRecord> = {};
    let joined = 0;
    for (const car of room.cars()) {
      present.add(car.id);
      if (car.id === this.carId || this.known.has(car.id)) continue;
      this.known.add(car.id);
      joining[car.id] = playerRecord(car);
      joined++;
    }
    const leaving: Record<string, Record<string, never>> = {};
    let left = 0;
    for (const id of this.known) {
      if (present.has(id)) continue;
      this.known.delete(id);
      leaving[id] = {};
      left++;
    }
    if (joined > 0) this.send(V1Code.resetOrJoin, { p: joining });
    if (left > 0) this.send(V1Code.inputOrLeave, { p: leaving });
  }

  onRoomClosed(room: Room, reason: string): void {
    if (this.room !== room) return;
    this.room = null;
    if (reason !== 'shutdown') this.connection.close(1000, `room closed: ${reason}`);
  }

  onFailure(what: string, error: unknown): void {
    this.connection.fail(`room.${what}`, error);
  }
}

/** The STATE frame: every car's dynamic state and input bits, stamped with the server's clock. */
export function v1StateFrame(cars: readonly CarState[], time: number): string {
  const players: Record<string, { d: V1DynamicState; i: { s: number } }> = {};
  for (const car of cars) players[car.id] = { d: dynamicState(car), i: { s: bookBitsFromInput(car.input) } };
  return v1Frame(V1Code.state, time, { s: { p: players } });
}

/** Rounds to 0.1 mm / 0.1 mrad: finer than the book client can show, and a third of the text. */
function round4(value: number): number {
  return Math.round(value * 10_000) / 10_000;
}

function dynamicState(car: CarState): V1DynamicState {
  return {
    p: [round4(car.position[0]), round4(car.position[1]), round4(car.position[2])],
    l: [round4(car.linearVelocity[0]), round4(car.linearVelocity[1]), round4(car.linearVelocity[2])],
    o: round4(car.orientation),
    a: round4(car.angularVelocity),
  };
}

/** The book's player record: id, static state (the classic model's parameters), dynamic state, input. */
export function playerRecord(car: CarState): V1PlayerRecord {
  return {
    p: car.id,
    s: {
      m: car.spec.mass,
      f: car.spec.forwardForce,
      b: car.spec.backwardForce,
      l: car.spec.linearFriction,
      s: car.spec.steerAcceleration,
    },
    d: dynamicState(car),
    i: { s: bookBitsFromInput(car.input) },
  };
}
