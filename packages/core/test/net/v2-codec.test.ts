import { readFileSync, writeFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { ClientMessage, NetSnapshotState, ServerMessage } from '../../src/net/messages';
import { ProtocolError } from '../../src/net/protocol-error';
import {
  type BaselineLookup,
  decodeClientMessage,
  decodeServerMessage,
  encodeClientMessage,
  encodeServerMessage,
  encodeSharedSnapshot,
  snapshotBytes,
  snapshotParts,
} from '../../src/net/v2-codec';
import { clientMessage, edgeUint, serverMessage, snapshotWithBaseline } from './helpers/arbitraries';
import { sampleBaseline, sampleClientMessages, sampleServerMessages } from './helpers/sample-messages';

const fixturePath = new URL('./fixtures/v2-messages.json', import.meta.url);

function hex(bytes: Uint8Array): string {
  return Array.from(bytes, (b) => b.toString(16).padStart(2, '0')).join(' ');
}

function fromHex(text: string): Uint8Array {
  return Uint8Array.from(text.split(' ').map((b) => Number.parseInt(b, 16)));
}

/**
 * Decoding either yields a valid message (one that encodes again: a client frame to the very same
 * bytes, since every field has one encoding) or a ProtocolError naming the field ("net: what: …");
 * any other exception, or a message the encoder refuses, fails the property.
 */
function decodesOrRefuses(
  bytes: Uint8Array,
  client: boolean,
  lookup: BaselineLookup = () => undefined,
): boolean {
  let message: ClientMessage | ServerMessage;
  try {
    message = client ? decodeClientMessage(bytes) : decodeServerMessage(bytes, lookup);
  } catch (error) {
    if (!(error instanceof ProtocolError)) throw error;
    return /^net: [\w.]+[: ]/.test(error.message);
  }
  if (client) return hex(encodeClientMessage(message as ClientMessage)) === hex(bytes);
  const server = message as ServerMessage;
  const again = encodeServerMessage(
    server,
    server.type === 'snapshot' && server.baseTick !== null ? lookup(server.baseTick) : undefined,
  );
  expect(decodeServerMessage(again, lookup)).toEqual(message);
  return true;
}

describe('protocol v2 codecs', () => {
  it('decodes every encoded client message to an equal message', () => {
    fc.assert(
      fc.property(clientMessage, (message) => {
        expect(decodeClientMessage(encodeClientMessage(message))).toEqual(message);
      }),
      { numRuns: 500 },
    );
  });

  it('decodes every encoded server message to an equal message', () => {
    fc.assert(
      fc.property(serverMessage, (message) => {
        expect(decodeServerMessage(encodeServerMessage(message))).toEqual(message);
      }),
      { numRuns: 500 },
    );
  });

  it('rebuilds a delta snapshot exactly from its baseline', () => {
    fc.assert(
      fc.property(snapshotWithBaseline, ({ message, baseline }) => {
        const bytes = encodeServerMessage(message, baseline);
        const decoded = decodeServerMessage(bytes, (tick) =>
          tick === baseline?.tick ? baseline : undefined,
        );
        expect(decoded).toEqual(message);
      }),
      { numRuns: 300 },
    );
  });

  it('serves one shared snapshot encoding to clients with different input sequence numbers', () => {
    fc.assert(
      fc.property(
        snapshotWithBaseline,
        edgeUint(Number.MAX_SAFE_INTEGER),
        ({ message, baseline }, otherSeq) => {
          const shared = encodeSharedSnapshot(message, baseline);
          const lookup = (tick: number) => (tick === baseline?.tick ? baseline : undefined);
          expect(snapshotBytes(shared, message.lastInputSeq)).toEqual(encodeServerMessage(message, baseline));
          expect(decodeServerMessage(snapshotBytes(shared, otherSeq), lookup)).toEqual({
            ...message,
            lastInputSeq: otherSeq,
          });
        },
      ),
      { numRuns: 200 },
    );
  });

  it('splits a snapshot into its tick, base distance and the tail every client gets alike', () => {
    fc.assert(
      fc.property(
        snapshotWithBaseline,
        edgeUint(Number.MAX_SAFE_INTEGER),
        ({ message, baseline }, otherSeq) => {
          const shared = encodeSharedSnapshot(message, baseline);
          const mine = snapshotBytes(shared, message.lastInputSeq);
          const theirs = snapshotBytes(shared, otherSeq);
          const a = snapshotParts(mine)!;
          const b = snapshotParts(theirs)!;
          expect(a.tick).toBe(message.tick);
          expect(a.baseDistance).toBe(message.baseTick === null ? 0 : message.tick - message.baseTick);
          expect(b.tick).toBe(a.tick);
          expect(b.baseDistance).toBe(a.baseDistance);
          expect(mine.subarray(a.tailOffset)).toEqual(shared.tail);
          expect(theirs.subarray(b.tailOffset)).toEqual(shared.tail);
        },
      ),
      { numRuns: 200 },
    );
    expect(snapshotParts(encodeServerMessage(sampleServerMessages.pong))).toBeNull();
    expect(snapshotParts(new Uint8Array([]))).toBeNull();
  });

  it('refuses a delta snapshot whose baseline the client does not have', () => {
    const message = sampleServerMessages.deltaSnapshot;
    const bytes = encodeServerMessage(message, sampleBaseline);
    expect(() => decodeServerMessage(bytes)).toThrow(/baseline tick 600 is unknown/);
  });

  it('turns arbitrary bytes into a client message or a ProtocolError, nothing else', () => {
    const withHeader = fc
      .tuple(fc.constantFrom(2, 2, 2, 1), fc.integer({ min: 0, max: 12 }), fc.uint8Array({ maxLength: 64 }))
      .map(([version, type, rest]) => Uint8Array.from([version, type, ...rest]));
    fc.assert(
      fc.property(fc.oneof(fc.uint8Array({ maxLength: 64 }), withHeader), (bytes) =>
        decodesOrRefuses(bytes, true),
      ),
      { numRuns: 3000 },
    );
  });

  it('turns arbitrary bytes into a server message or a ProtocolError, nothing else', () => {
    const withHeader = fc
      .tuple(fc.integer({ min: 0x80, max: 0x8a }), fc.uint8Array({ maxLength: 96 }))
      .map(([type, rest]) => Uint8Array.from([2, type, ...rest]));
    const lookup = (tick: number) => (tick === sampleBaseline.tick ? sampleBaseline : undefined);
    fc.assert(
      fc.property(fc.oneof(fc.uint8Array({ maxLength: 96 }), withHeader), (bytes) =>
        decodesOrRefuses(bytes, false, lookup),
      ),
      { numRuns: 3000 },
    );
  });

  it('refuses every truncation and every extension of a valid message', () => {
    const all = [
      ...Object.values(sampleClientMessages).map((m) => ({ bytes: encodeClientMessage(m), client: true })),
      ...Object.values(sampleServerMessages).map((m) => ({
        bytes: encodeServerMessage(m, sampleBaseline),
        client: false,
      })),
    ];
    const lookup = (tick: number) => (tick === sampleBaseline.tick ? sampleBaseline : undefined);
    for (const { bytes, client } of all) {
      const decode = (b: Uint8Array) => (client ? decodeClientMessage(b) : decodeServerMessage(b, lookup));
      for (let length = 0; length < bytes.length; length++) {
        expect(() => decode(bytes.subarray(0, length))).toThrow(ProtocolError);
      }
      expect(() => decode(Uint8Array.from([...bytes, 0]))).toThrow(/trailing bytes/);
    }
  });

  it('refuses to encode values the decoder would refuse', () => {
    const input = sampleClientMessages.input;
    if (input.type !== 'input') throw new Error('fixture');
    const bad = { ...input, inputs: [{ ...input.inputs[0], throttle: 256 }] };
    expect(() => encodeClientMessage(bad)).toThrow(ProtocolError);
    expect(() => encodeClientMessage({ type: 'hello', protocol: 2, name: 'x'.repeat(49) })).toThrow(
      /over the limit/,
    );
    expect(() => encodeClientMessage({ type: 'ping', clientTime: Number.NaN })).toThrow(/not finite/);
  });

  it('keeps a delta snapshot of 8 cruising cars well under 100 bytes', () => {
    const base: NetSnapshotState = {
      tick: 600,
      status: { phase: 'racing', countdownTicks: 0 },
      cars: Array.from({ length: 8 }, (_, i) => ({
        ...sampleBaseline.cars[0],
        id: i + 1,
        x: i * 1000,
        vx: 2500 - i * 100,
        vz: 800,
      })),
    };
    const next = {
      type: 'snapshot' as const,
      tick: base.tick + 3,
      baseTick: base.tick,
      lastInputSeq: 12,
      status: base.status,
      events: [],
      cars: base.cars.map((c) => ({
        ...c,
        x: c.x + Math.round((c.vx * 3) / 60) + 2,
        z: c.z + 40,
        vx: c.vx + 30,
        yaw: c.yaw + 90,
      })),
    };
    const bytes = encodeServerMessage(next, base);
    expect(bytes.length).toBeLessThan(100);
    expect(decodeServerMessage(bytes, () => base)).toEqual(next);
  });
});

describe('protocol v2 golden bytes', () => {
  const update = process.env.UPDATE_GOLDENS === '1';
  const encoded: Record<string, string> = {};
  for (const [name, message] of Object.entries(sampleClientMessages))
    encoded[`client.${name}`] = hex(encodeClientMessage(message));
  for (const [name, message] of Object.entries(sampleServerMessages)) {
    encoded[`server.${name}`] = hex(encodeServerMessage(message, sampleBaseline));
  }
  if (update) writeFileSync(fixturePath, `${JSON.stringify(encoded, null, 2)}\n`);
  const fixture = JSON.parse(readFileSync(fixturePath, 'utf8')) as Record<string, string>;

  it('has a fixture for every message and no stale ones', () => {
    expect(Object.keys(fixture).sort()).toEqual(Object.keys(encoded).sort());
  });

  for (const [name, message] of Object.entries(sampleClientMessages)) {
    it(`encodes and decodes client ${name} exactly as the fixture`, () => {
      expect(hex(encodeClientMessage(message))).toBe(fixture[`client.${name}`]);
      expect(decodeClientMessage(fromHex(fixture[`client.${name}`]))).toEqual(message);
    });
  }
  for (const [name, message] of Object.entries(sampleServerMessages)) {
    it(`encodes and decodes server ${name} exactly as the fixture`, () => {
      expect(hex(encodeServerMessage(message, sampleBaseline))).toBe(fixture[`server.${name}`]);
      expect(decodeServerMessage(fromHex(fixture[`server.${name}`]), () => sampleBaseline)).toEqual(message);
    });
  }
});

describe('protocol v2 bytes written by hand from docs/protocol.md', () => {
  // Each expectation below was worked out from the field tables of docs/protocol.md (LEB128
  // varuints, zigzag varints, little-endian u16/f64, length-prefixed UTF-8), not by running the
  // encoder; the fixture file above is the encoder's own output and only guards against change.
  const client: [string, ClientMessage, number[]][] = [
    [
      'hello without a token',
      { type: 'hello', protocol: 2, name: 'Zoë' },
      [0x02, 0x01, 0x02, 0x04, 0x5a, 0x6f, 0xc3, 0xab, 0x00, 0x00], // ë is c3 ab; token, colour length 0
    ],
    [
      'hello with a picked colour, no token',
      { type: 'hello', protocol: 2, name: 'Al', colour: '#1e90ff' },
      [0x02, 0x01, 0x02, 0x02, 0x41, 0x6c, 0x00, 0x03, 0x1e, 0x90, 0xff], // no token; colour length 3, r g b
    ],
    [
      'joinRoom 300 as a spectator',
      { type: 'joinRoom', roomId: 300, spectate: true },
      [0x02, 0x04, 0xac, 0x02, 0x01], // 300 = 0x2c + 2·128 → ac 02
    ],
    [
      'input: two inputs, the second as steps',
      {
        type: 'input',
        ackTick: 1000,
        inputs: [
          { seq: 7, tick: 1000, throttle: 255, brake: 0, steer: -1, handbrake: true, reset: false },
          { seq: 9, tick: 1002, throttle: 128, brake: 10, steer: 127, handbrake: false, reset: true },
        ],
      },
      [
        ...[0x02, 0x06, 0xe8, 0x07, 0x02], // ackTick 1000 = 0x68 + 7·128 → e8 07; count 2
        ...[0x07, 0xe8, 0x07, 0xff, 0x00, 0xff, 0x01], // seq 7, tick 1000, 255, 0, −1, handbrake
        ...[0x01, 0x02, 0x80, 0x0a, 0x7f, 0x02], // seq step − 1 = 1, tick step 2, 128, 10, 127, reset
      ],
    ],
    [
      'ping 1234.5 ms',
      { type: 'ping', clientTime: 1234.5 },
      [0x02, 0x07, 0, 0, 0, 0, 0, 0x4a, 0x93, 0x40], // 1234.5 = 0x40934a0000000000, little-endian
    ],
  ];
  const server: [string, ServerMessage, number[]][] = [
    [
      'error 4003',
      { type: 'error', code: 4003, message: 'full' },
      [0x02, 0x88, 0xa3, 0x0f, 0x04, 0x66, 0x75, 0x6c, 0x6c], // 4003 = 0x0fa3 → a3 0f
    ],
    [
      'roster of one connected player',
      { type: 'roster', cars: [{ carId: 1, name: 'Ada', bot: false, connected: true }] },
      [0x02, 0x85, 0x01, 0x01, 0x03, 0x41, 0x64, 0x61, 0x02], // flags: bit 1 connected
    ],
    [
      'roster of one player with a picked colour',
      { type: 'roster', cars: [{ carId: 1, name: 'Ada', bot: false, connected: true, colour: '#00ff80' }] },
      [0x02, 0x85, 0x01, 0x01, 0x03, 0x41, 0x64, 0x61, 0x06, 0x00, 0xff, 0x80], // bit 2: r g b follow
    ],
    [
      'full snapshot of one car',
      {
        type: 'snapshot',
        tick: 200,
        baseTick: null,
        lastInputSeq: 5,
        status: { phase: 'racing', countdownTicks: 0 },
        cars: [
          {
            id: 3,
            ...{ x: 150, y: 0, z: -20, yaw: 16384, vx: 0, vy: 0, vz: 0, yawRate: 0 },
            ...{ lap: 1, checkpoint: 0, rank: 1, flags: 4 },
          },
        ],
        events: [],
      },
      [
        ...[0x02, 0x86, 0xc8, 0x01, 0x00, 0x05], // tick 200 → c8 01, full (distance 0), seq 5
        ...[0x02, 0x00, 0x01], // racing, countdown 0, one car
        ...[0x02], // id gap 3 − 0 − 1
        ...[0x87, 0x1a], // mask x z yaw lap rank flags = bits 0 1 2 8 10 11 = 3335 → 87 1a
        ...[0xac, 0x02, 0x27], // x 150 → zigzag 300 → ac 02; z −20 → zigzag 39
        ...[0x80, 0x80, 0x02], // yaw +16384 (against 0, the short way) → zigzag 32768
        ...[0x02, 0x02, 0x08], // lap 1, rank 1, flags 4 (bot) → zigzag 2, 2, 8
        ...[0x00], // no events
      ],
    ],
  ];
  for (const [what, message, bytes] of client) {
    it(`client ${what}`, () => {
      expect([...encodeClientMessage(message)]).toEqual(bytes);
      expect(decodeClientMessage(Uint8Array.from(bytes))).toEqual(message);
    });
  }
  for (const [what, message, bytes] of server) {
    it(`server ${what}`, () => {
      expect([...encodeServerMessage(message)]).toEqual(bytes);
      expect(decodeServerMessage(Uint8Array.from(bytes))).toEqual(message);
    });
  }
});
