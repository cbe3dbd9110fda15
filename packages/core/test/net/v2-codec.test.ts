import { readFileSync, writeFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { NetSnapshotState } from '../../src/net/messages';
import { ProtocolError } from '../../src/net/protocol-error';
import {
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

/** Decoding either yields a message or a ProtocolError; any other exception fails the property. */
function decodesOrRefuses(decode: () => unknown): boolean {
  try {
    decode();
    return true;
  } catch (error) {
    if (error instanceof ProtocolError) return true;
    throw error;
  }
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
        decodesOrRefuses(() => decodeClientMessage(bytes)),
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
        decodesOrRefuses(() => decodeServerMessage(bytes, lookup)),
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
