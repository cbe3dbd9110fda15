/**
 * WebSocket framing (RFC 6455 §5.2) of the server's binary messages, so that a snapshot is built once
 * as a whole frame, header and payload in one buffer, and written to the connection's TCP socket in
 * one `write`. Through `ws`'s `send` each snapshot cost a header allocation, a cork and a two-buffer
 * `writev`, the frames' share of the event loop at 1000 clients (docs/scaling.md). Server frames are
 * never masked (§5.1); a binary message of one frame: FIN set, opcode 2.
 */

/** Bytes of the header of an unmasked frame with `payloadLength` bytes of payload. */
export function frameHeaderLength(payloadLength: number): number {
  if (!Number.isSafeInteger(payloadLength) || payloadLength < 0)
    throw new RangeError(`frame payload length ${payloadLength} is not an integer ≥ 0`);
  return payloadLength < 126 ? 2 : payloadLength < 65536 ? 4 : 10;
}

/**
 * A buffer holding the header of one unmasked binary frame of `payloadLength` bytes, with the payload's
 * place after it (from `frameHeaderLength(payloadLength)`) left for the caller to fill.
 */
export function binaryFrame(payloadLength: number): Buffer {
  const headerLength = frameHeaderLength(payloadLength);
  // allocUnsafe: small frames come from Node's shared pool; every byte is written before it is sent.
  const frame = Buffer.allocUnsafe(headerLength + payloadLength);
  frame[0] = 0x82; // FIN, binary
  if (headerLength === 2) {
    frame[1] = payloadLength;
  } else if (headerLength === 4) {
    frame[1] = 126;
    frame.writeUInt16BE(payloadLength, 2);
  } else {
    frame[1] = 127;
    frame.writeUInt32BE(Math.floor(payloadLength / 2 ** 32), 2);
    frame.writeUInt32BE(payloadLength >>> 0, 6);
  }
  return frame;
}

/** The payload of a frame `binaryFrame` built (a view, no copy). */
export function framePayload(frame: Uint8Array): Uint8Array {
  const headerLength = frame[1] < 126 ? 2 : frame[1] === 126 ? 4 : 10;
  return frame.subarray(headerLength);
}
