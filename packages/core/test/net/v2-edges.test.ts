import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type NetCarState, protocolLimits, type ServerMessage } from '../../src/net/messages';
import { ProtocolError } from '../../src/net/protocol-error';
import {
  decodeClientMessage,
  decodeServerMessage,
  encodeClientMessage,
  encodeServerMessage,
} from '../../src/net/v2-codec';
import { clientMessage, serverMessage, snapshotWithBaseline, stringOfBytes } from './helpers/arbitraries';
import { sampleBaseline, sampleClientMessages, sampleServerMessages } from './helpers/sample-messages';

/**
 * The v2 codecs at and past their limits (docs/protocol.md, "Field encodings" and `protocolLimits`):
 * every count and size at its limit decodes, one past it is refused with the protocol's own error,
 * and so is every invalid encoding of a field — with a message that names the field.
 */

const bytes = (...list: number[]) => Uint8Array.from(list);
const lookup = (tick: number) => (tick === sampleBaseline.tick ? sampleBaseline : undefined);

/** Runs `decode` and returns the ProtocolError it throws; anything else (or nothing) fails. */
function protocolError(decode: () => unknown): ProtocolError {
  try {
    decode();
  } catch (error) {
    if (error instanceof ProtocolError) return error;
    throw error;
  }
  throw new Error('expected a ProtocolError, the input was accepted');
}

/** The unsigned LEB128 bytes of `value`, written here by hand (not by ByteWriter). */
function leb128(value: number): number[] {
  const out: number[] = [];
  let rest = value;
  while (rest >= 0x80) {
    out.push((rest % 0x80) | 0x80);
    rest = Math.floor(rest / 0x80);
  }
  out.push(rest);
  return out;
}

const ascii = (text: string) => [...text].map((c) => c.charCodeAt(0));

function car(id: number): NetCarState {
  return { ...sampleBaseline.cars[0], id };
}

function fullSnapshot(carCount: number, eventCount = 0): ServerMessage {
  return {
    type: 'snapshot',
    tick: 10,
    baseTick: null,
    lastInputSeq: 0,
    status: { phase: 'racing', countdownTicks: 0 },
    cars: Array.from({ length: carCount }, (_, i) => car(i + 1)),
    events: Array.from({ length: eventCount }, (_, i) => ({
      kind: 'lap' as const,
      carId: 1,
      tick: i,
      value: 1,
    })),
  };
}

describe('protocol v2 at its limits', () => {
  it('round-trips every counted and sized field at its limit, and refuses limit + 1 on both sides', () => {
    const name = (n: number) => ({ type: 'hello' as const, protocol: 2, name: stringOfBytes(n) });
    const atLimit: ServerMessage[] = [
      fullSnapshot(protocolLimits.carsPerSnapshot, protocolLimits.eventsPerSnapshot),
      {
        type: 'roster',
        cars: Array.from({ length: protocolLimits.carsPerSnapshot }, (_, i) => ({
          carId: i + 1,
          name: stringOfBytes(protocolLimits.nameBytes, i),
          bot: i % 2 === 0,
          connected: i % 3 === 0,
        })),
      },
      {
        type: 'roomList',
        rooms: Array.from({ length: protocolLimits.roomsPerList }, (_, i) => ({
          ...(sampleServerMessages.roomList as Extract<ServerMessage, { type: 'roomList' }>).rooms[0],
          id: i + 1,
        })),
      },
      { type: 'error', code: 0xffff, message: stringOfBytes(protocolLimits.errorMessageBytes) },
    ];
    for (const message of atLimit) expect(decodeServerMessage(encodeServerMessage(message))).toEqual(message);
    for (const n of [0, 1, 47, 48]) {
      expect(decodeClientMessage(encodeClientMessage(name(n)))).toEqual(name(n));
    }
    // One past the limit: the encoder refuses to write it…
    expect(() => encodeClientMessage(name(49))).toThrow(/49 bytes is over the limit of 48/);
    expect(() => encodeServerMessage(fullSnapshot(65))).toThrow(/65 cars is over the limit of 64/);
    expect(() => encodeServerMessage(fullSnapshot(1, 129))).toThrow(/129 events is over the limit of 128/);
    // …and the decoder refuses it written by hand.
    expect(
      protocolError(() => decodeClientMessage(bytes(2, 1, 2, 49, ...ascii('x'.repeat(49)), 0))).message,
    ).toMatch(/hello\.name: 49 bytes is over the limit of 48/);
    expect(protocolError(() => decodeServerMessage(bytes(2, 0x86, 10, 0, 0, 2, 0, 65))).message).toMatch(
      /65 cars is over the limit of 64/,
    );
    expect(
      protocolError(() => decodeServerMessage(bytes(2, 0x86, 10, 0, 0, 2, 0, 0, 0x81, 0x01))).message,
    ).toMatch(/129 events is over the limit of 128/);
    expect(protocolError(() => decodeServerMessage(bytes(2, 0x85, 65))).message).toMatch(
      /roster: 65 cars is over the limit of 64/,
    );
    expect(protocolError(() => decodeServerMessage(bytes(2, 0x82, 0x81, 0x02))).message).toMatch(
      /roomList: 257 rooms is over the limit of 256/,
    );
    expect(protocolError(() => decodeClientMessage(bytes(2, 6, 0, 9))).message).toMatch(
      /9 inputs, expected 1 to 8/,
    );
    expect(protocolError(() => decodeClientMessage(bytes(2, 6, 0, 0))).message).toMatch(
      /0 inputs, expected 1 to 8/,
    );
  });

  it('carries integers up to 2^53 − 1 and refuses 2^53', () => {
    const max = Number.MAX_SAFE_INTEGER;
    // 2^53 − 1 is 53 one bits: seven bytes of 0xff, then 0x0f (docs/protocol.md: varuint ≤ 2^53 − 1).
    expect(decodeClientMessage(bytes(2, 8, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x0f))).toEqual({
      type: 'ack',
      tick: max,
    });
    expect([...encodeClientMessage({ type: 'ack', tick: max })]).toEqual([2, 8, ...leb128(max)]);
    expect(protocolError(() => decodeClientMessage(bytes(2, 8, ...leb128(2 ** 53)))).message).toMatch(
      /ack\.tick: varint too large/,
    );
    expect(() => encodeClientMessage({ type: 'ack', tick: 2 ** 53 })).toThrow(ProtocolError);
    // Input counters that would pass 2^53 − 1 inside one message.
    const seqAtMax = bytes(2, 6, 0, 2, ...leb128(max), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    expect(protocolError(() => decodeClientMessage(seqAtMax)).message).toMatch(/counter overflow/);
  });

  it('refuses every invalid field encoding with a ProtocolError naming the field', () => {
    // [what, bytes (written by hand from docs/protocol.md), expected message]; client frames first.
    const client: [string, Uint8Array, RegExp][] = [
      ['overlong varint (0 in two bytes)', bytes(2, 8, 0x80, 0x00), /ack\.tick: overlong varint/],
      [
        'overlong varint (5 in three bytes)',
        bytes(2, 4, 0x85, 0x80, 0x00, 0),
        /joinRoom\.roomId: overlong varint/,
      ],
      [
        'varint longer than 8 bytes',
        bytes(2, 8, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x01),
        /ack\.tick: varint longer than 8 bytes/,
      ],
      ['truncated varint', bytes(2, 8, 0x80), /ack\.tick: truncated/],
      ['boolean byte 2', bytes(2, 4, 1, 2), /joinRoom\.spectate: 2 is not a boolean/],
      ['boolean byte 255', bytes(2, 4, 1, 0xff), /joinRoom\.spectate: 255 is not a boolean/],
      ['UTF-8: lone continuation byte', bytes(2, 1, 2, 1, 0x80, 0), /hello\.name: not valid UTF-8/],
      ['UTF-8: overlong NUL (c0 80)', bytes(2, 1, 2, 2, 0xc0, 0x80, 0), /hello\.name: not valid UTF-8/],
      [
        'UTF-8: encoded surrogate (ed a0 80)',
        bytes(2, 1, 2, 3, 0xed, 0xa0, 0x80, 0),
        /hello\.name: not valid UTF-8/,
      ],
      ['UTF-8: cut multibyte character', bytes(2, 1, 2, 2, 0xe2, 0x82, 0), /hello\.name: not valid UTF-8/],
      [
        'UTF-8: above U+10FFFF (f4 90 80 80)',
        bytes(2, 1, 2, 4, 0xf4, 0x90, 0x80, 0x80, 0),
        /hello\.name: not valid UTF-8/,
      ],
      ['UTF-8 in a race id', bytes(2, 3, 0, 1, 0xff, 1, 0, 1, 0), /createRoom\.raceId: not valid UTF-8/],
      [
        'token of 15 bytes',
        bytes(2, 1, 2, 0, 15, ...new Array(15).fill(7)),
        /token: must be 16 bytes, not 15/,
      ],
      [
        'token of 17 bytes',
        bytes(2, 1, 2, 0, 17, ...new Array(17).fill(7)),
        /token: 17 bytes is over the limit of 16/,
      ],
      ['car model 2', bytes(2, 3, 0, 0, 3, 2, 8, 0), /createRoom\.carModel: unknown code 2/],
      ['laps 0', bytes(2, 3, 0, 0, 0, 0, 8, 0), /createRoom\.laps: 0 is not an integer in \[1, 99\]/],
      ['laps 100', bytes(2, 3, 0, 0, 100, 0, 8, 0), /createRoom\.laps: 100 is not an integer in \[1, 99\]/],
      [
        'maxPlayers 65',
        bytes(2, 3, 0, 0, 3, 0, 65, 0),
        /createRoom\.maxPlayers: 65 is not an integer in \[1, 64\]/,
      ],
      ['bots 65', bytes(2, 3, 0, 0, 3, 0, 8, 65), /createRoom\.bots: 65 is not an integer in \[0, 64\]/],
      ['steer −128', bytes(2, 6, 0, 1, 0, 0, 0, 0, 0x80, 0), /input\.steer: -128 is out of range/],
      ['unknown button bit', bytes(2, 6, 0, 1, 0, 0, 0, 0, 0, 4), /input\.buttons: unknown bits 4/],
      [
        'hello colour of 2 bytes',
        bytes(2, 1, 2, 1, 0x41, 0, 2, 0, 0),
        /hello\.colour: must be 0 or 3 bytes, not 2/,
      ],
      ['version 1', bytes(1, 2), /version: 1 is not protocol version 2/],
      ['server type from a client', bytes(2, 0x81), /type: 0x81 is not a client message/],
      ['NaN ping', bytes(2, 7, 0, 0, 0, 0, 0, 0, 0xf8, 0x7f), /ping\.clientTime: NaN is not finite/],
      [
        'infinite ping',
        bytes(2, 7, 0, 0, 0, 0, 0, 0, 0xf0, 0x7f),
        /ping\.clientTime: Infinity is not finite/,
      ],
      ['trailing byte', bytes(2, 2, 0), /listRooms: 1 unexpected trailing bytes/],
    ];
    for (const [what, frame, message] of client) {
      expect(protocolError(() => decodeClientMessage(frame)).message, what).toMatch(message);
    }
    // A one-car full snapshot, tick 10: [2, 0x86, tick, distance 0, seq 0, phase, countdown, cars…].
    const snapshot = (phase: number, car: number[], events: number[] = [0]) =>
      bytes(2, 0x86, 10, 0, 0, phase, 0, 1, ...car, ...events);
    const server: [string, Uint8Array, RegExp][] = [
      ['phase 4', snapshot(4, [0, 0]), /snapshot\.phase: unknown code 4/],
      ['event kind 7', snapshot(2, [0, 0], [1, 7, 1, 0, 0]), /event\.kind: unknown code 7/],
      ['car mask bit 12', snapshot(2, [0, 0x80, 0x20]), /car 1 field mask 4096 has unknown bits/],
      ['car id 0x10000', snapshot(2, [...leb128(0xffff), 0]), /car id 65536 is not in \[1, 65535\]/],
      [
        'rank 256 (yaw wraps by design: a yaw delta cannot leave its range)',
        snapshot(2, [0, ...leb128(1 << 10), ...leb128(256 * 2)]),
        /car 1 rank 256 is not an integer in \[0, 255\]/,
      ],
      ['x past 100 km', snapshot(2, [0, 1, ...leb128(10_000_001 * 2)]), /car 1 x 10000001 is not an integer/],
      ['overlong car mask', snapshot(2, [0, 0x80, 0x00]), /snapshot\.car\.mask: overlong varint/],
      ['room phase 4', bytes(2, 0x82, 1, 1, 0, 0, 0, 0, 0, 0, 4, 1, 0), /room\.phase: unknown code 4/],
      ['room car model 2', bytes(2, 0x82, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 2), /room\.carModel: unknown code 2/],
      ['resource kind 2', bytes(2, 0x84, 0, 2, 0), /resource\.kind: unknown code 2/],
      ['roster flags 8', bytes(2, 0x85, 1, 1, 0, 8), /roster\.flags: unknown bits 8/],
      ['roster colour cut short', bytes(2, 0x85, 1, 1, 0, 4, 0xff), /roster\.colour/],
      ['roster name not UTF-8', bytes(2, 0x85, 1, 1, 1, 0xfe, 0), /roster\.name: not valid UTF-8/],
      ['welcome token of 0 bytes', bytes(2, 0x81, 1, 0), /welcome\.token: must be 16 bytes, not 0/],
      ['joined model 2', bytes(2, 0x83, 1, 1, 0, 0, 3, 2, 0), /joined\.carModel: unknown code 2/],
      ['base distance past tick 0', bytes(2, 0x86, 3, 4, 0), /base distance 4 is before tick 0/],
      ['client type from a server', bytes(2, 0x01), /type: 0x01 is not a server message/],
    ];
    for (const [what, frame, message] of server) {
      expect(protocolError(() => decodeServerMessage(frame, lookup)).message, what).toMatch(message);
    }
  });

  it('refuses to encode a string that is not well-formed UTF-16 (it would arrive changed)', () => {
    // A lone surrogate has no UTF-8 form: TextEncoder writes U+FFFD, so a name the decoder gives
    // back would differ from the one sent.
    for (const name of ['\ud800', 'a\udfff', '\udc00\ud800']) {
      expect(() => encodeClientMessage({ type: 'hello', protocol: 2, name })).toThrow(/not well-formed/);
    }
    expect(decodeClientMessage(encodeClientMessage({ type: 'hello', protocol: 2, name: '😀' }))).toEqual({
      type: 'hello',
      protocol: 2,
      name: '😀',
    });
  });
});

describe('the generators reach the limits', () => {
  it('samples cars 0, 1, 63 and 64, names of 48 bytes and integers at 2^53 − 1', () => {
    const utf8 = new TextEncoder();
    const snapshots = fc.sample(snapshotWithBaseline, { numRuns: 300, seed: 11 });
    const carCounts = new Set(snapshots.map(({ message }) => message.cars.length));
    for (const n of [0, 1, 63, 64]) expect(carCounts, `${n} cars`).toContain(n);
    const eventCounts = new Set(snapshots.map(({ message }) => message.events.length));
    for (const n of [0, 1, 127, 128]) expect(eventCounts, `${n} events`).toContain(n);
    expect(snapshots.some(({ message }) => message.tick === Number.MAX_SAFE_INTEGER)).toBe(true);
    const clients = fc.sample(clientMessage, { numRuns: 600, seed: 12 });
    const nameBytes = new Set(
      clients.flatMap((m) => (m.type === 'hello' ? [utf8.encode(m.name).length] : [])),
    );
    for (const n of [0, 1, 47, 48]) expect(nameBytes, `names of ${n} bytes`).toContain(n);
    expect(clients.some((m) => m.type === 'ack' && m.tick === Number.MAX_SAFE_INTEGER)).toBe(true);
    expect(clients.some((m) => m.type === 'input' && m.inputs.length === 8)).toBe(true);
    const servers = fc.sample(serverMessage, { numRuns: 600, seed: 13 });
    const rosterSizes = new Set(servers.flatMap((m) => (m.type === 'roster' ? [m.cars.length] : [])));
    for (const n of [63, 64]) expect(rosterSizes, `roster of ${n}`).toContain(n);
    const roomCounts = new Set(servers.flatMap((m) => (m.type === 'roomList' ? [m.rooms.length] : [])));
    for (const n of [255, 256]) expect(roomCounts, `${n} rooms`).toContain(n);
  });
});

describe('byte fuzzing from valid messages', () => {
  const clientFrames = Object.values(sampleClientMessages).map((m) => encodeClientMessage(m));
  const serverFrames = Object.values(sampleServerMessages).map((m) => encodeServerMessage(m, sampleBaseline));

  /** A valid frame with one byte replaced, inserted or deleted, or cut short. */
  function mutated(frames: Uint8Array[]): fc.Arbitrary<Uint8Array> {
    return fc
      .tuple(
        fc.constantFrom(...frames),
        fc.nat(),
        fc.nat({ max: 255 }),
        fc.constantFrom('set', 'insert', 'delete', 'cut'),
      )
      .map(([frame, at, byte, how]) => {
        const list = [...frame];
        const i = 2 + (at % Math.max(1, list.length - 2)); // keep the header: reach the fields
        if (how === 'set') list[i] = byte;
        else if (how === 'insert') list.splice(i, 0, byte);
        else if (how === 'delete') list.splice(i, 1);
        else list.length = i;
        return Uint8Array.from(list);
      });
  }

  /**
   * The outcome of decoding: a message, or a ProtocolError whose text names the field ("net: what:
   * …"); any other exception fails. A message that decodes is valid: it encodes again (a client
   * frame to the very same bytes: every field has one encoding).
   */
  function check(frame: Uint8Array, client: boolean, outcomes: { decoded: number; refused: number }): void {
    let message: unknown;
    try {
      message = client ? decodeClientMessage(frame) : decodeServerMessage(frame, lookup);
    } catch (error) {
      if (!(error instanceof ProtocolError)) throw error;
      expect(error.message).toMatch(/^net: [\w.]+: |^net: [\w.]+ /);
      outcomes.refused++;
      return;
    }
    outcomes.decoded++;
    if (client)
      expect(encodeClientMessage(message as Parameters<typeof encodeClientMessage>[0])).toEqual(frame);
    else {
      const again = encodeServerMessage(message as ServerMessage, sampleBaseline);
      expect(decodeServerMessage(again, lookup)).toEqual(message);
    }
  }

  it('decodes a mutated client frame to a valid message or refuses it with a ProtocolError', () => {
    const outcomes = { decoded: 0, refused: 0 };
    fc.assert(
      fc.property(mutated(clientFrames), (frame) => check(frame, true, outcomes)),
      { numRuns: 3000, seed: 21 },
    );
    // Both outcomes are exercised, not just the refusals random bytes mostly give.
    expect(outcomes.decoded).toBeGreaterThan(300);
    expect(outcomes.refused).toBeGreaterThan(300);
  });

  it('decodes a mutated server frame to a valid message or refuses it with a ProtocolError', () => {
    const outcomes = { decoded: 0, refused: 0 };
    fc.assert(
      fc.property(mutated(serverFrames), (frame) => check(frame, false, outcomes)),
      { numRuns: 3000, seed: 22 },
    );
    expect(outcomes.decoded).toBeGreaterThan(300);
    expect(outcomes.refused).toBeGreaterThan(300);
  });
});
