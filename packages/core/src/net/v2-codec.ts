import { ByteReader } from './byte-reader';
import { ByteWriter } from './byte-writer';
import {
  type CarModelName,
  type ClientMessage,
  ClientMessageType,
  carModelCodes,
  type NetInput,
  type NetRaceEvent,
  type NetSnapshotState,
  PROTOCOL_VERSION,
  protocolLimits,
  type RosterEntry,
  raceEventCodes,
  resourceKindCodes,
  roomPhaseCodes,
  type ServerMessage,
  ServerMessageType,
  type SnapshotMessage,
} from './messages';
import { ProtocolError } from './protocol-error';
import { readCars, writeCars } from './snapshot-delta';

/**
 * Protocol v2 codecs (docs/protocol.md has the byte layout of every message).
 * `decode*` either returns a valid message or throws `ProtocolError`; `encode*` refuses values the
 * decoder would refuse, so whatever is sent can be read back.
 */

/** Finds the baseline snapshot a delta snapshot refers to (the client's acknowledged snapshots). */
export type BaselineLookup = (tick: number) => NetSnapshotState | undefined;

const buttonBits = { handbrake: 1, reset: 2 } as const;

function header(type: number): ByteWriter {
  return new ByteWriter().u8(PROTOCOL_VERSION).u8(type);
}

function code<T>(table: readonly T[], value: T, what: string): number {
  const index = table.indexOf(value);
  if (index < 0) throw new ProtocolError(`${what}: unknown value ${String(value)}`);
  return index;
}

function fromCode<T>(table: readonly T[], index: number, what: string): T {
  if (index >= table.length) throw new ProtocolError(`${what}: unknown code ${index}`);
  return table[index];
}

function checkRange(value: number, min: number, max: number, what: string): void {
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new ProtocolError(`${what}: ${value} is not an integer in [${min}, ${max}]`);
  }
}

function writeToken(writer: ByteWriter, token: Uint8Array | undefined): void {
  if (token && token.length !== protocolLimits.tokenBytes) {
    throw new ProtocolError(`token: must be ${protocolLimits.tokenBytes} bytes, not ${token.length}`);
  }
  writer.bytes(token ?? new Uint8Array(0));
}

function readToken(reader: ByteReader): Uint8Array | undefined {
  const token = reader.bytesField(protocolLimits.tokenBytes, 'token');
  if (token.length === 0) return undefined;
  if (token.length !== protocolLimits.tokenBytes) {
    throw new ProtocolError(`token: must be ${protocolLimits.tokenBytes} bytes, not ${token.length}`);
  }
  return token;
}

/** A picked car colour, `#rrggbb`, as three bytes r, g, b. */
function writeColour(writer: ByteWriter, colour: string, what: string): void {
  const match = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(colour);
  if (!match) throw new ProtocolError(`${what}: "${colour}" is not a colour of the form #rrggbb`);
  for (const channel of match.slice(1)) writer.u8(Number.parseInt(channel, 16));
}

function readColour(reader: ByteReader, what: string): string {
  let colour = '#';
  for (let k = 0; k < 3; k++) colour += reader.u8(what).toString(16).padStart(2, '0');
  return colour;
}

/** Roster flags: bit 0 bot, bit 1 connected, bit 2 a picked colour follows the flags. */
const rosterColourBit = 4;

function writeInput(writer: ByteWriter, input: NetInput): void {
  checkRange(input.throttle, 0, 255, 'input.throttle');
  checkRange(input.brake, 0, 255, 'input.brake');
  checkRange(input.steer, -127, 127, 'input.steer');
  writer
    .u8(input.throttle)
    .u8(input.brake)
    .i8(input.steer)
    .u8((input.handbrake ? buttonBits.handbrake : 0) | (input.reset ? buttonBits.reset : 0));
}

function readInputFields(reader: ByteReader, seq: number, tick: number): NetInput {
  const throttle = reader.u8('input.throttle');
  const brake = reader.u8('input.brake');
  const steer = reader.i8('input.steer');
  if (steer < -127) throw new ProtocolError('input.steer: -128 is out of range');
  const buttons = reader.u8('input.buttons');
  if (buttons > 3) throw new ProtocolError(`input.buttons: unknown bits ${buttons}`);
  return {
    seq,
    tick,
    throttle,
    brake,
    steer,
    handbrake: (buttons & buttonBits.handbrake) !== 0,
    reset: (buttons & buttonBits.reset) !== 0,
  };
}

/** Client → server message to bytes. */
export function encodeClientMessage(message: ClientMessage): Uint8Array {
  switch (message.type) {
    case 'hello': {
      checkRange(message.protocol, 0, 255, 'hello.protocol');
      const writer = header(ClientMessageType.hello).u8(message.protocol);
      writer.string(message.name, protocolLimits.nameBytes);
      writeToken(writer, message.token);
      // Length-prefixed as the token: 0 for none, 3 for r g b.
      if (message.colour === undefined) writer.varuint(0);
      else writeColour(writer.varuint(3), message.colour, 'hello.colour');
      return writer.finish();
    }
    case 'listRooms':
      return header(ClientMessageType.listRooms).finish();
    case 'createRoom': {
      checkRange(message.laps, 1, 99, 'createRoom.laps');
      checkRange(message.maxPlayers, 1, 64, 'createRoom.maxPlayers');
      checkRange(message.bots, 0, 64, 'createRoom.bots');
      return header(ClientMessageType.createRoom)
        .string(message.name, protocolLimits.nameBytes)
        .string(message.raceId, protocolLimits.raceIdBytes)
        .u8(message.laps)
        .u8(code(carModelCodes, message.carModel, 'createRoom.carModel'))
        .u8(message.maxPlayers)
        .u8(message.bots)
        .finish();
    }
    case 'joinRoom':
      return header(ClientMessageType.joinRoom).varuint(message.roomId).bool(message.spectate).finish();
    case 'leaveRoom':
      return header(ClientMessageType.leaveRoom).finish();
    case 'input': {
      const { inputs } = message;
      if (inputs.length < 1 || inputs.length > protocolLimits.inputsPerMessage) {
        throw new ProtocolError(
          `input: ${inputs.length} inputs, expected 1 to ${protocolLimits.inputsPerMessage}`,
        );
      }
      const writer = header(ClientMessageType.input).varuint(message.ackTick).u8(inputs.length);
      // The first input's seq and tick in full, the rest as increases (inputs are in order).
      writer.varuint(inputs[0].seq).varuint(inputs[0].tick);
      writeInput(writer, inputs[0]);
      for (let i = 1; i < inputs.length; i++) {
        const seqStep = inputs[i].seq - inputs[i - 1].seq;
        const tickStep = inputs[i].tick - inputs[i - 1].tick;
        if (seqStep < 1) throw new ProtocolError('input: sequence numbers must increase within a message');
        if (tickStep < 0) throw new ProtocolError('input: ticks must not decrease within a message');
        writer.varuint(seqStep - 1).varuint(tickStep);
        writeInput(writer, inputs[i]);
      }
      return writer.finish();
    }
    case 'ping':
      return header(ClientMessageType.ping).f64(message.clientTime).finish();
    case 'ack':
      return header(ClientMessageType.ack).varuint(message.tick).finish();
    case 'resourceRequest':
      return header(ClientMessageType.resourceRequest)
        .string(message.hash, protocolLimits.hashBytes)
        .finish();
  }
}

function readHeader(bytes: Uint8Array): { reader: ByteReader; type: number } {
  const reader = new ByteReader(bytes);
  const version = reader.u8('version');
  if (version !== PROTOCOL_VERSION) {
    throw new ProtocolError(`version: ${version} is not protocol version ${PROTOCOL_VERSION}`);
  }
  return { reader, type: reader.u8('type') };
}

/** Bytes from a client to a message; throws `ProtocolError` for anything malformed. */
export function decodeClientMessage(bytes: Uint8Array): ClientMessage {
  const { reader, type } = readHeader(bytes);
  let message: ClientMessage;
  switch (type) {
    case ClientMessageType.hello: {
      const protocol = reader.u8('hello.protocol');
      const name = reader.string(protocolLimits.nameBytes, 'hello.name');
      const token = readToken(reader);
      const hello: ClientMessage & { type: 'hello' } = token
        ? { type: 'hello', protocol, name, token }
        : { type: 'hello', protocol, name };
      const colourLength = reader.varuint('hello.colour');
      if (colourLength === 3) hello.colour = readColour(reader, 'hello.colour');
      else if (colourLength !== 0)
        throw new ProtocolError(`hello.colour: must be 0 or 3 bytes, not ${colourLength}`);
      message = hello;
      break;
    }
    case ClientMessageType.listRooms:
      message = { type: 'listRooms' };
      break;
    case ClientMessageType.createRoom: {
      const name = reader.string(protocolLimits.nameBytes, 'createRoom.name');
      const raceId = reader.string(protocolLimits.raceIdBytes, 'createRoom.raceId');
      const laps = reader.u8('createRoom.laps');
      const carModel = fromCode(carModelCodes, reader.u8('createRoom.carModel'), 'createRoom.carModel');
      const maxPlayers = reader.u8('createRoom.maxPlayers');
      const bots = reader.u8('createRoom.bots');
      checkRange(laps, 1, 99, 'createRoom.laps');
      checkRange(maxPlayers, 1, 64, 'createRoom.maxPlayers');
      checkRange(bots, 0, 64, 'createRoom.bots');
      message = { type: 'createRoom', name, raceId, laps, carModel, maxPlayers, bots };
      break;
    }
    case ClientMessageType.joinRoom:
      message = {
        type: 'joinRoom',
        roomId: reader.varuint('joinRoom.roomId'),
        spectate: reader.bool('joinRoom.spectate'),
      };
      break;
    case ClientMessageType.leaveRoom:
      message = { type: 'leaveRoom' };
      break;
    case ClientMessageType.input: {
      const ackTick = reader.varuint('input.ackTick');
      const count = reader.u8('input.count');
      if (count < 1 || count > protocolLimits.inputsPerMessage) {
        throw new ProtocolError(`input: ${count} inputs, expected 1 to ${protocolLimits.inputsPerMessage}`);
      }
      let seq = reader.varuint('input.seq');
      let tick = reader.varuint('input.tick');
      const inputs = [readInputFields(reader, seq, tick)];
      for (let i = 1; i < count; i++) {
        seq += 1 + reader.varuint('input.seqStep');
        tick += reader.varuint('input.tickStep');
        if (!Number.isSafeInteger(seq) || !Number.isSafeInteger(tick))
          throw new ProtocolError('input: counter overflow');
        inputs.push(readInputFields(reader, seq, tick));
      }
      message = { type: 'input', ackTick, inputs };
      break;
    }
    case ClientMessageType.ping:
      message = { type: 'ping', clientTime: reader.f64('ping.clientTime') };
      break;
    case ClientMessageType.ack:
      message = { type: 'ack', tick: reader.varuint('ack.tick') };
      break;
    case ClientMessageType.resourceRequest:
      message = {
        type: 'resourceRequest',
        hash: reader.string(protocolLimits.hashBytes, 'resourceRequest.hash'),
      };
      break;
    default:
      throw new ProtocolError(`type: 0x${type.toString(16).padStart(2, '0')} is not a client message`);
  }
  reader.end(message.type);
  return message;
}

function writeEvents(writer: ByteWriter, events: readonly NetRaceEvent[]): void {
  if (events.length > protocolLimits.eventsPerSnapshot) {
    throw new ProtocolError(
      `snapshot: ${events.length} events is over the limit of ${protocolLimits.eventsPerSnapshot}`,
    );
  }
  writer.varuint(events.length);
  for (const event of events) {
    writer
      .u8(code(raceEventCodes, event.kind, 'event.kind'))
      .varuint(event.carId)
      .varuint(event.tick)
      .varint(event.value);
  }
}

function readEvents(reader: ByteReader): NetRaceEvent[] {
  const count = reader.varuint('snapshot.events');
  if (count > protocolLimits.eventsPerSnapshot) {
    throw new ProtocolError(
      `snapshot: ${count} events is over the limit of ${protocolLimits.eventsPerSnapshot}`,
    );
  }
  const events: NetRaceEvent[] = [];
  for (let i = 0; i < count; i++) {
    const kind = fromCode(raceEventCodes, reader.u8('event.kind'), 'event.kind');
    events.push({
      kind,
      carId: reader.varuint('event.carId'),
      tick: reader.varuint('event.tick'),
      value: reader.varint('event.value'),
    });
  }
  return events;
}

/**
 * A snapshot encoded once for every client that acknowledged the same baseline: all its bytes but
 * `lastInputSeq`, the one field that differs from client to client (each client's own input), which
 * sits between `head` and `tail`. The server encodes the cars' delta once per baseline, not once per
 * client (docs/scaling.md), then `snapshotBytes` splices each client's field in.
 */
export interface SharedSnapshotBytes {
  /** Version, type, tick and base distance. */
  readonly head: Uint8Array;
  /** Phase, countdown, the cars (delta-encoded against the baseline) and the events. */
  readonly tail: Uint8Array;
}

/**
 * The shared part of a snapshot, its cars delta-encoded against `baseline` (which must be the
 * snapshot of tick `message.baseTick`), or in full when `baseTick` is null.
 */
export function encodeSharedSnapshot(
  message: Omit<SnapshotMessage, 'lastInputSeq' | 'events'> & { events: readonly NetRaceEvent[] },
  baseline: NetSnapshotState | undefined,
): SharedSnapshotBytes {
  const head = header(ServerMessageType.snapshot).varuint(message.tick);
  let base: NetSnapshotState | null = null;
  if (message.baseTick !== null) {
    if (!baseline || baseline.tick !== message.baseTick) {
      throw new ProtocolError(`snapshot: the baseline of tick ${message.baseTick} was not given`);
    }
    if (message.baseTick >= message.tick) {
      throw new ProtocolError(
        `snapshot: baseline tick ${message.baseTick} is not before tick ${message.tick}`,
      );
    }
    base = baseline;
  }
  head.varuint(base ? message.tick - base.tick : 0);
  const tail = new ByteWriter(256)
    .u8(code(roomPhaseCodes, message.status.phase, 'snapshot.phase'))
    .varuint(message.status.countdownTicks);
  writeCars(tail, message.cars, base ? base.cars : null, base ? message.tick - base.tick : 0);
  writeEvents(tail, message.events);
  return { head: head.finish(), tail: tail.finish() };
}

/** One client's snapshot: the shared bytes with its `lastInputSeq` in place. */
export function snapshotBytes(shared: SharedSnapshotBytes, lastInputSeq: number): Uint8Array {
  if (!Number.isSafeInteger(lastInputSeq) || lastInputSeq < 0) {
    throw new ProtocolError(
      `snapshot.lastInputSeq: ${lastInputSeq} is not an integer in [0, ${Number.MAX_SAFE_INTEGER}]`,
    );
  }
  const { head, tail } = shared;
  // One allocation per client: the varuint (as ByteWriter.varuint writes it) goes straight in.
  let seqLength = 1;
  for (let rest = lastInputSeq; rest >= 0x80; rest = Math.floor(rest / 0x80)) seqLength++;
  const bytes = new Uint8Array(head.length + seqLength + tail.length);
  bytes.set(head, 0);
  let at = head.length;
  let value = lastInputSeq;
  while (value >= 0x80) {
    bytes[at++] = (value % 0x80) | 0x80;
    value = Math.floor(value / 0x80);
  }
  bytes[at++] = value;
  bytes.set(tail, at);
  return bytes;
}

/**
 * Where a snapshot's bytes split into what every client of the room gets alike and its own
 * `lastInputSeq` (the inverse of `snapshotBytes`): the tick and base distance, and the offset of
 * the shared tail after the sequence number. Null when the bytes are not a snapshot. Two snapshots
 * of one room with the same tick, base distance and tail decode to the same state, so a process
 * holding many clients of a room (the load generator's bots) can decode one and reuse it.
 */
export function snapshotParts(
  bytes: Uint8Array,
): { tick: number; baseDistance: number; tailOffset: number } | null {
  if (bytes.length < 2 || bytes[0] !== PROTOCOL_VERSION || bytes[1] !== ServerMessageType.snapshot)
    return null;
  const reader = new ByteReader(bytes.subarray(2));
  const tick = reader.varuint('snapshot.tick');
  const baseDistance = reader.varuint('snapshot.baseDistance');
  reader.varuint('snapshot.lastInputSeq');
  return { tick, baseDistance, tailOffset: bytes.length - reader.remaining };
}

function encodeSnapshot(message: SnapshotMessage, baseline: NetSnapshotState | undefined): Uint8Array {
  return snapshotBytes(encodeSharedSnapshot(message, baseline), message.lastInputSeq);
}

/** Server → client message to bytes; a delta snapshot needs the baseline it refers to. */
export function encodeServerMessage(message: ServerMessage, baseline?: NetSnapshotState): Uint8Array {
  switch (message.type) {
    case 'welcome': {
      const writer = header(ServerMessageType.welcome).varuint(message.playerId);
      if (message.token.length !== protocolLimits.tokenBytes) {
        throw new ProtocolError(`welcome.token: must be ${protocolLimits.tokenBytes} bytes`);
      }
      writer.bytes(message.token).f64(message.serverTime).u8(message.tickRate).u8(message.snapshotRate);
      return writer.finish();
    }
    case 'roomList': {
      if (message.rooms.length > protocolLimits.roomsPerList) {
        throw new ProtocolError(
          `roomList: ${message.rooms.length} rooms is over the limit of ${protocolLimits.roomsPerList}`,
        );
      }
      const writer = header(ServerMessageType.roomList).varuint(message.rooms.length);
      for (const room of message.rooms) {
        writer
          .varuint(room.id)
          .string(room.name, protocolLimits.nameBytes)
          .string(room.raceId, protocolLimits.raceIdBytes)
          .u8(room.players)
          .u8(room.maxPlayers)
          .u8(room.bots)
          .u8(room.spectators)
          .u8(code(roomPhaseCodes, room.phase, 'room.phase'))
          .u8(room.laps)
          .u8(code(carModelCodes, room.carModel, 'room.carModel'));
      }
      return writer.finish();
    }
    case 'joined':
      return header(ServerMessageType.joined)
        .varuint(message.roomId)
        .varuint(message.carId)
        .string(message.raceHash, protocolLimits.hashBytes)
        .string(message.carSpecsHash, protocolLimits.hashBytes)
        .u8(message.laps)
        .u8(code(carModelCodes, message.carModel, 'joined.carModel'))
        .varuint(message.serverTick)
        .finish();
    case 'resource':
      return header(ServerMessageType.resource)
        .string(message.hash, protocolLimits.hashBytes)
        .u8(code(resourceKindCodes, message.kind, 'resource.kind'))
        .string(message.body, protocolLimits.resourceBytes)
        .finish();
    case 'roster': {
      if (message.cars.length > protocolLimits.carsPerSnapshot) {
        throw new ProtocolError(
          `roster: ${message.cars.length} cars is over the limit of ${protocolLimits.carsPerSnapshot}`,
        );
      }
      const writer = header(ServerMessageType.roster).varuint(message.cars.length);
      for (const entry of message.cars) {
        const painted = entry.colour !== undefined;
        writer
          .varuint(entry.carId)
          .string(entry.name, protocolLimits.nameBytes)
          .u8((entry.bot ? 1 : 0) | (entry.connected ? 2 : 0) | (painted ? rosterColourBit : 0));
        if (entry.colour !== undefined) writeColour(writer, entry.colour, 'roster.colour');
      }
      return writer.finish();
    }
    case 'snapshot':
      return encodeSnapshot(message, baseline);
    case 'pong':
      return header(ServerMessageType.pong)
        .f64(message.clientTime)
        .f64(message.serverTime)
        .varuint(message.serverTick)
        .finish();
    case 'error':
      return header(ServerMessageType.error)
        .u16(message.code)
        .string(message.message, protocolLimits.errorMessageBytes)
        .finish();
    case 'left':
      return header(ServerMessageType.left).finish();
    case 'redirect':
      return header(ServerMessageType.redirect)
        .string(message.url, protocolLimits.redirectUrlBytes)
        .varuint(message.roomId)
        .finish();
  }
}

/**
 * Bytes from the server to a message. A delta snapshot is rebuilt in full from the baseline that
 * `baselines` returns for its base tick; an unknown baseline is a `ProtocolError`.
 */
export function decodeServerMessage(
  bytes: Uint8Array,
  baselines: BaselineLookup = () => undefined,
): ServerMessage {
  const { reader, type } = readHeader(bytes);
  let message: ServerMessage;
  switch (type) {
    case ServerMessageType.welcome:
      message = {
        type: 'welcome',
        playerId: reader.varuint('welcome.playerId'),
        token: readWelcomeToken(reader),
        serverTime: reader.f64('welcome.serverTime'),
        tickRate: reader.u8('welcome.tickRate'),
        snapshotRate: reader.u8('welcome.snapshotRate'),
      };
      break;
    case ServerMessageType.roomList: {
      const count = reader.varuint('roomList.count');
      if (count > protocolLimits.roomsPerList) {
        throw new ProtocolError(
          `roomList: ${count} rooms is over the limit of ${protocolLimits.roomsPerList}`,
        );
      }
      const rooms = [];
      for (let i = 0; i < count; i++) {
        rooms.push({
          id: reader.varuint('room.id'),
          name: reader.string(protocolLimits.nameBytes, 'room.name'),
          raceId: reader.string(protocolLimits.raceIdBytes, 'room.raceId'),
          players: reader.u8('room.players'),
          maxPlayers: reader.u8('room.maxPlayers'),
          bots: reader.u8('room.bots'),
          spectators: reader.u8('room.spectators'),
          phase: fromCode(roomPhaseCodes, reader.u8('room.phase'), 'room.phase'),
          laps: reader.u8('room.laps'),
          carModel: fromCode(carModelCodes, reader.u8('room.carModel'), 'room.carModel') as CarModelName,
        });
      }
      message = { type: 'roomList', rooms };
      break;
    }
    case ServerMessageType.joined:
      message = {
        type: 'joined',
        roomId: reader.varuint('joined.roomId'),
        carId: reader.varuint('joined.carId'),
        raceHash: reader.string(protocolLimits.hashBytes, 'joined.raceHash'),
        carSpecsHash: reader.string(protocolLimits.hashBytes, 'joined.carSpecsHash'),
        laps: reader.u8('joined.laps'),
        carModel: fromCode(carModelCodes, reader.u8('joined.carModel'), 'joined.carModel'),
        serverTick: reader.varuint('joined.serverTick'),
      };
      break;
    case ServerMessageType.resource:
      message = {
        type: 'resource',
        hash: reader.string(protocolLimits.hashBytes, 'resource.hash'),
        kind: fromCode(resourceKindCodes, reader.u8('resource.kind'), 'resource.kind'),
        body: reader.string(protocolLimits.resourceBytes, 'resource.body'),
      };
      break;
    case ServerMessageType.roster: {
      const count = reader.varuint('roster.count');
      if (count > protocolLimits.carsPerSnapshot) {
        throw new ProtocolError(
          `roster: ${count} cars is over the limit of ${protocolLimits.carsPerSnapshot}`,
        );
      }
      const cars = [];
      for (let i = 0; i < count; i++) {
        const carId = reader.varuint('roster.carId');
        const name = reader.string(protocolLimits.nameBytes, 'roster.name');
        const flags = reader.u8('roster.flags');
        if (flags > 7) throw new ProtocolError(`roster.flags: unknown bits ${flags}`);
        const entry: RosterEntry = { carId, name, bot: (flags & 1) !== 0, connected: (flags & 2) !== 0 };
        if (flags & rosterColourBit) entry.colour = readColour(reader, 'roster.colour');
        cars.push(entry);
      }
      message = { type: 'roster', cars };
      break;
    }
    case ServerMessageType.snapshot: {
      const tick = reader.varuint('snapshot.tick');
      const distance = reader.varuint('snapshot.baseDistance');
      let base: NetSnapshotState | null = null;
      if (distance > 0) {
        if (distance > tick) throw new ProtocolError(`snapshot: base distance ${distance} is before tick 0`);
        base = baselines(tick - distance) ?? null;
        if (!base || base.tick !== tick - distance) {
          throw new ProtocolError(`snapshot: baseline tick ${tick - distance} is unknown`);
        }
      }
      const lastInputSeq = reader.varuint('snapshot.lastInputSeq');
      const phase = fromCode(roomPhaseCodes, reader.u8('snapshot.phase'), 'snapshot.phase');
      const countdownTicks = reader.varuint('snapshot.countdownTicks');
      const cars = readCars(reader, base ? base.cars : null, distance);
      const events = readEvents(reader);
      message = {
        type: 'snapshot',
        tick,
        baseTick: base ? base.tick : null,
        lastInputSeq,
        status: { phase, countdownTicks },
        cars,
        events,
      };
      break;
    }
    case ServerMessageType.pong:
      message = {
        type: 'pong',
        clientTime: reader.f64('pong.clientTime'),
        serverTime: reader.f64('pong.serverTime'),
        serverTick: reader.varuint('pong.serverTick'),
      };
      break;
    case ServerMessageType.error:
      message = {
        type: 'error',
        code: reader.u16('error.code'),
        message: reader.string(protocolLimits.errorMessageBytes, 'error.message'),
      };
      break;
    case ServerMessageType.left:
      message = { type: 'left' };
      break;
    case ServerMessageType.redirect:
      message = {
        type: 'redirect',
        url: reader.string(protocolLimits.redirectUrlBytes, 'redirect.url'),
        roomId: reader.varuint('redirect.roomId'),
      };
      break;
    default:
      throw new ProtocolError(`type: 0x${type.toString(16).padStart(2, '0')} is not a server message`);
  }
  reader.end(message.type);
  return message;
}

function readWelcomeToken(reader: ByteReader): Uint8Array {
  const token = reader.bytesField(protocolLimits.tokenBytes, 'welcome.token');
  if (token.length !== protocolLimits.tokenBytes) {
    throw new ProtocolError(`welcome.token: must be ${protocolLimits.tokenBytes} bytes, not ${token.length}`);
  }
  return token;
}

/** The full state a snapshot message describes (what a client stores as a future baseline). */
export function snapshotState(message: SnapshotMessage): NetSnapshotState {
  return { tick: message.tick, status: message.status, cars: message.cars };
}
