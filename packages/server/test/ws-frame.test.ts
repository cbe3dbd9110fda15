import { describe, expect, it } from 'vitest';
import { maskedBinaryFrame } from '../src/bots/client-frame';
import { binaryFrame, frameHeaderLength, framePayload } from '../src/endpoints/ws-frame';
import { Receiver, Sender } from './helpers/ws-framing';

/** What `ws`'s receiver of one side makes of `bytes`: the binary messages it read, or its error. */
function receive(bytes: Uint8Array, isServer: boolean): { messages: Buffer[]; error?: Error } {
  const receiver = new Receiver({ isServer, binaryType: 'nodebuffer', maxPayload: 0 });
  const messages: Buffer[] = [];
  let error: Error | undefined;
  receiver.on('message', (data: Buffer, isBinary: boolean) => {
    expect(isBinary).toBe(true);
    messages.push(Buffer.from(data));
  });
  receiver.on('error', (e: Error) => {
    error = e;
  });
  receiver.write(Buffer.from(bytes));
  return { messages, error };
}

function payloadOf(length: number): Uint8Array {
  return Uint8Array.from({ length }, (_, i) => (i * 37 + 11) & 0xff);
}

// The three length encodings of RFC 6455 §5.2 and their edges.
const lengths = [0, 1, 80, 125, 126, 300, 65535, 65536, 70000];

describe('server frames (binaryFrame)', () => {
  it('are the bytes ws frames the same payload into, and ws reads them back', () => {
    for (const length of lengths) {
      const payload = payloadOf(length);
      const frame = binaryFrame(length);
      frame.set(payload, frameHeaderLength(length));
      const reference = Buffer.concat(
        Sender.frame(Buffer.from(payload), {
          fin: true,
          opcode: 2,
          mask: false,
          readOnly: false,
          rsv1: false,
        }),
      );
      expect(frame.equals(reference), `payload of ${length} bytes`).toBe(true);
      expect(Buffer.from(framePayload(frame)).equals(Buffer.from(payload))).toBe(true);
      const { messages, error } = receive(frame, false);
      expect(error).toBeUndefined();
      expect(messages).toHaveLength(1);
      expect(messages[0].equals(Buffer.from(payload))).toBe(true);
    }
  });

  it('refuses a length that is not a byte count', () => {
    expect(() => binaryFrame(-1)).toThrow(/frame payload length -1/);
    expect(() => frameHeaderLength(1.5)).toThrow(/frame payload length 1.5/);
  });
});

describe('bot client frames (maskedBinaryFrame)', () => {
  it('are masked frames a server reads back as the payload', () => {
    for (const length of lengths) {
      const payload = payloadOf(length);
      const frame = maskedBinaryFrame(payload);
      expect(frame[1] & 0x80, 'the mask bit').toBe(0x80);
      const { messages, error } = receive(frame, true);
      expect(error, `payload of ${length} bytes`).toBeUndefined();
      expect(messages).toHaveLength(1);
      expect(messages[0].equals(Buffer.from(payload)), `payload of ${length} bytes`).toBe(true);
    }
  });

  it('take a new mask key for every frame', () => {
    const payload = payloadOf(16);
    const keys = new Set<string>();
    for (let i = 0; i < 3000; i++) keys.add(maskedBinaryFrame(payload).subarray(2, 6).toString('hex'));
    // 3000 draws of 32 random bits: a repeat is a one-in-a-thousand event; a reused key is 1 distinct.
    expect(keys.size).toBeGreaterThan(2990);
  });
});
