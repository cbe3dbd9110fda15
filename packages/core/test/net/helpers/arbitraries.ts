import fc from 'fast-check';
import type {
  ClientMessage,
  NetCarState,
  NetInput,
  NetRaceEvent,
  NetSnapshotState,
  RoomSummary,
  ServerMessage,
  SnapshotMessage,
} from '../../../src/net/messages';
import { carModelCodes, protocolLimits, raceEventCodes, roomPhaseCodes } from '../../../src/net/messages';

/**
 * fast-check generators of valid v2 messages (within every limit the codecs enforce), biased to the
 * edges: every counted or sized field is 0, 1, limit − 1 or limit a good part of the time (fast-check's
 * own bias stays near small values), integers reach 2^53 − 1, names reach 48 UTF-8 bytes. Limit + 1
 * is in the refusal tests (v2-edges.test.ts), since a valid message cannot hold it.
 */

const utf8 = new TextEncoder();

/** A count in [0, limit], half the time one of 0, 1, limit − 1, limit. */
export function edgeCount(limit: number, min = 0): fc.Arbitrary<number> {
  const edges = [...new Set([min, min + 1, limit - 1, limit])].filter((n) => n >= min && n <= limit);
  return fc.oneof(fc.constantFrom(...edges), fc.integer({ min, max: limit }));
}

/** An integer in [0, max], often at 0, 1, max − 1 or max. */
export function edgeUint(max: number): fc.Arbitrary<number> {
  return fc.oneof(fc.constantFrom(0, 1, max - 1, max), fc.integer({ min: 0, max }));
}

/** Characters of 1 to 4 UTF-8 bytes, so a byte limit can fall in the middle of a character. */
const widths = ['a', 'é', '€', '😀'];

/** A string of exactly `bytes` UTF-8 bytes (well-formed: no lone surrogates). */
export function stringOfBytes(bytes: number, seed = 0): string {
  let text = '';
  let left = bytes;
  for (let i = seed; left > 0; i++) {
    const char = widths[i % widths.length];
    const size = utf8.encode(char).length;
    text += size <= left ? char : 'a';
    left -= size <= left ? size : 1;
  }
  return text;
}

/** A string of at most `maxBytes` UTF-8 bytes, often exactly 0, 1, max − 1 or max bytes. */
export function edgeString(maxBytes: number): fc.Arbitrary<string> {
  return fc.oneof(
    fc.tuple(edgeCount(maxBytes), fc.nat({ max: 3 })).map(([bytes, seed]) => stringOfBytes(bytes, seed)),
    fc
      .string({ maxLength: maxBytes, unit: 'grapheme' })
      .filter((text) => utf8.encode(text).length <= maxBytes),
  );
}

const name = edgeString(protocolLimits.nameBytes);
const uint = edgeUint(Number.MAX_SAFE_INTEGER);
const smallUint = fc.nat({ max: 10_000 });
const u8 = edgeUint(255);
const token = fc.uint8Array({ minLength: 16, maxLength: 16 });
const finite = fc.oneof(
  fc.constantFrom(0, -0, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE),
  fc.double({ noNaN: true, noDefaultInfinity: true }),
);

const netInputFields = fc.record({
  throttle: u8,
  brake: u8,
  steer: fc.oneof(fc.constantFrom(-127, -126, 0, 126, 127), fc.integer({ min: -127, max: 127 })),
  handbrake: fc.boolean(),
  reset: fc.boolean(),
});

const inputs: fc.Arbitrary<NetInput[]> = fc
  .tuple(
    edgeUint(Number.MAX_SAFE_INTEGER - 64),
    edgeUint(Number.MAX_SAFE_INTEGER - 64),
    edgeCount(protocolLimits.inputsPerMessage, 1).chain((count) =>
      fc.array(fc.tuple(netInputFields, fc.nat({ max: 3 }), fc.nat({ max: 3 })), {
        minLength: count,
        maxLength: count,
      }),
    ),
  )
  .map(([seq0, tick0, list]) => {
    let seq = seq0;
    let tick = tick0;
    return list.map(([fields, seqGap, tickStep], i) => {
      if (i > 0) {
        seq += 1 + seqGap;
        tick += tickStep;
      }
      return { seq, tick, ...fields };
    });
  });

export const clientMessage: fc.Arbitrary<ClientMessage> = fc.oneof(
  fc.record({ type: fc.constant('hello' as const), protocol: u8, name, token }),
  fc.record({ type: fc.constant('hello' as const), protocol: u8, name }),
  fc.constant({ type: 'listRooms' as const }),
  fc.record({
    type: fc.constant('createRoom' as const),
    name,
    raceId: edgeString(protocolLimits.raceIdBytes),
    laps: edgeCount(99, 1),
    carModel: fc.constantFrom(...carModelCodes),
    maxPlayers: edgeCount(64, 1),
    bots: edgeCount(64),
  }),
  fc.record({ type: fc.constant('joinRoom' as const), roomId: uint, spectate: fc.boolean() }),
  fc.constant({ type: 'leaveRoom' as const }),
  fc.record({ type: fc.constant('input' as const), ackTick: uint, inputs }),
  fc.record({ type: fc.constant('ping' as const), clientTime: finite }),
  fc.record({ type: fc.constant('ack' as const), tick: uint }),
  fc.record({
    type: fc.constant('resourceRequest' as const),
    hash: edgeString(protocolLimits.hashBytes),
  }),
);

/** An integer in [−limit, limit], often at ±limit, ±(limit − 1), 0 or ±1. */
function edgeSigned(limit: number): fc.Arbitrary<number> {
  return fc.oneof(
    fc.constantFrom(-limit, -limit + 1, -1, 0, 1, limit - 1, limit),
    fc.integer({ min: -limit, max: limit }),
  );
}

const position = edgeSigned(10_000_000);
const velocity = edgeSigned(100_000);

function car(id: number): fc.Arbitrary<NetCarState> {
  return fc.record({
    id: fc.constant(id),
    x: position,
    y: position,
    z: position,
    yaw: edgeUint(65535),
    vx: velocity,
    vy: velocity,
    vz: velocity,
    yawRate: edgeSigned(100_000),
    lap: edgeUint(0xffff),
    checkpoint: edgeUint(0xffff),
    rank: u8,
    flags: u8,
  });
}

/** Cars with unique ids (often 1, 2, 0xfffe, 0xffff) in increasing order, 0 to 64 of them. */
export const cars: fc.Arbitrary<NetCarState[]> = edgeCount(protocolLimits.carsPerSnapshot)
  .chain((count) =>
    fc.uniqueArray(fc.oneof(fc.constantFrom(1, 2, 0xfffe, 0xffff), fc.integer({ min: 1, max: 0xffff })), {
      minLength: count,
      maxLength: count,
    }),
  )
  .chain((ids) => fc.tuple(...ids.sort((a, b) => a - b).map(car)));

const event: fc.Arbitrary<NetRaceEvent> = fc.record({
  kind: fc.constantFrom(...raceEventCodes),
  carId: edgeUint(0xffff),
  tick: uint,
  // A varint carries [−2^52, 2^52 − 1] (its zigzag must stay a safe integer).
  value: fc.oneof(
    fc.constantFrom(-(2 ** 52), -(2 ** 52) + 1, -1, 0, 1, 2 ** 52 - 2, 2 ** 52 - 1),
    fc.integer({ min: -(2 ** 52), max: 2 ** 52 - 1 }),
  ),
});

export const snapshotState: fc.Arbitrary<NetSnapshotState> = fc.record({
  tick: uint,
  status: fc.record({ phase: fc.constantFrom(...roomPhaseCodes), countdownTicks: uint }),
  cars,
});

/**
 * A snapshot and, half of the time, a baseline of an earlier tick that shares some of its cars
 * (a mutation of them), so that deltas against real baselines get exercised.
 */
export const snapshotWithBaseline: fc.Arbitrary<{ message: SnapshotMessage; baseline?: NetSnapshotState }> =
  fc
    .tuple(
      snapshotState,
      smallUint,
      uint,
      edgeCount(protocolLimits.eventsPerSnapshot).chain((count) =>
        fc.array(event, { minLength: count, maxLength: count }),
      ),
      fc.boolean(),
      fc.boolean(),
    )
    .chain(([state, distance, lastInputSeq, events, withBaseline, dropSome]) => {
      const message: SnapshotMessage = { type: 'snapshot', ...state, baseTick: null, lastInputSeq, events };
      if (!withBaseline || state.tick < 1) return fc.constant({ message });
      const baseTick = Math.max(0, state.tick - 1 - distance);
      return fc
        .array(fc.boolean(), { minLength: state.cars.length, maxLength: state.cars.length })
        .chain((keep) =>
          cars.map((extra) => {
            const shared = state.cars
              .filter((_, i) => !dropSome || keep[i])
              .map((c, i) =>
                i % 2 === 0
                  ? c
                  : { ...c, x: Math.trunc(c.x / 2), vx: 0 - c.vx, yaw: (c.yaw + 30000) % 65536 },
              );
            const ids = new Set(shared.map((c) => c.id));
            const baselineCars = [...shared, ...extra.filter((c) => !ids.has(c.id))].sort(
              (a, b) => a.id - b.id,
            );
            const baseline: NetSnapshotState = { tick: baseTick, status: state.status, cars: baselineCars };
            return { message: { ...message, baseTick }, baseline };
          }),
        );
    });

const room: fc.Arbitrary<RoomSummary> = fc.record({
  id: uint,
  name,
  raceId: edgeString(protocolLimits.raceIdBytes),
  players: u8,
  maxPlayers: u8,
  bots: u8,
  spectators: u8,
  phase: fc.constantFrom(...roomPhaseCodes),
  laps: u8,
  carModel: fc.constantFrom(...carModelCodes),
});

/** An array of `item` with an edge-biased length in [0, limit]. */
function edgeArray<T>(item: fc.Arbitrary<T>, limit: number): fc.Arbitrary<T[]> {
  return edgeCount(limit).chain((count) => fc.array(item, { minLength: count, maxLength: count }));
}

export const serverMessage: fc.Arbitrary<ServerMessage> = fc.oneof(
  fc.record({
    type: fc.constant('welcome' as const),
    playerId: uint,
    token,
    serverTime: finite,
    tickRate: u8,
    snapshotRate: u8,
  }),
  fc.record({
    type: fc.constant('roomList' as const),
    rooms: edgeArray(room, protocolLimits.roomsPerList),
  }),
  fc.record({
    type: fc.constant('joined' as const),
    roomId: uint,
    carId: uint,
    raceHash: edgeString(protocolLimits.hashBytes),
    carSpecsHash: edgeString(protocolLimits.hashBytes),
    laps: u8,
    carModel: fc.constantFrom(...carModelCodes),
    serverTick: uint,
  }),
  fc.record({
    type: fc.constant('resource' as const),
    hash: edgeString(protocolLimits.hashBytes),
    kind: fc.constantFrom('race' as const, 'carSpecs' as const),
    body: fc.string({ maxLength: 200 }),
  }),
  fc.record({
    type: fc.constant('roster' as const),
    cars: edgeArray(
      fc.record({ carId: uint, name, bot: fc.boolean(), connected: fc.boolean() }),
      protocolLimits.carsPerSnapshot,
    ),
  }),
  fc.record({ type: fc.constant('pong' as const), clientTime: finite, serverTime: finite, serverTick: uint }),
  fc.record({
    type: fc.constant('error' as const),
    code: edgeUint(0xffff),
    message: edgeString(protocolLimits.errorMessageBytes),
  }),
  fc.constant({ type: 'left' as const }),
  fc.record({
    type: fc.constant('redirect' as const),
    url: edgeString(protocolLimits.redirectUrlBytes),
    roomId: uint,
  }),
);
