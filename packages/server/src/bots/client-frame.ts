import { randomFillSync } from 'node:crypto';

/**
 * WebSocket framing (RFC 6455 §5.2) of a bot client's binary messages: one masked frame, header, mask
 * key and masked payload in one buffer, which the bot writes to its TCP socket in one `write`. A
 * client's frames must be masked with a fresh unpredictable key each (§5.3); the keys come from
 * the operating system's random source in batches, as `ws` takes them. Through `ws`'s `send` each
 * input message went through its option objects, a wrapping buffer and its sender's queue checks:
 * a tenth of the load generator's JavaScript at 1000 clients.
 */

const KEY_POOL_BYTES = 8192;
let keyPool = Buffer.alloc(0);
let keyAt = 0;

/** The next 4-byte mask key's offset in `keyPool` (refilled from the OS when used up). */
function nextKey(): number {
  if (keyAt + 4 > keyPool.length) {
    keyPool = randomFillSync(Buffer.allocUnsafe(KEY_POOL_BYTES));
    keyAt = 0;
  }
  keyAt += 4;
  return keyAt - 4;
}

/** One masked binary frame (FIN, opcode 2) carrying `payload`. */
export function maskedBinaryFrame(payload: Uint8Array): Buffer {
  const length = payload.length;
  const lengthBytes = length < 126 ? 0 : length < 65536 ? 2 : 8;
  const keyOffset = 2 + lengthBytes;
  const frame = Buffer.allocUnsafe(keyOffset + 4 + length);
  frame[0] = 0x82;
  if (lengthBytes === 0) {
    frame[1] = 0x80 | length;
  } else if (lengthBytes === 2) {
    frame[1] = 0x80 | 126;
    frame.writeUInt16BE(length, 2);
  } else {
    frame[1] = 0x80 | 127;
    frame.writeUInt32BE(Math.floor(length / 2 ** 32), 2);
    frame.writeUInt32BE(length >>> 0, 6);
  }
  const key = nextKey();
  for (let i = 0; i < 4; i++) frame[keyOffset + i] = keyPool[key + i];
  const start = keyOffset + 4;
  for (let i = 0; i < length; i++) frame[start + i] = payload[i] ^ keyPool[key + (i & 3)];
  return frame;
}
