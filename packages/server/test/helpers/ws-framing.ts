import type { EventEmitter } from 'node:events';
import { createRequire } from 'node:module';

/**
 * `ws`'s own framer and frame parser (exported at runtime, not in its type declarations): the
 * reference the server's and the bot clients' hand-built frames are checked against.
 */
interface WsFraming {
  Sender: {
    frame(
      data: Buffer,
      options: { fin: boolean; opcode: number; mask: boolean; readOnly: boolean; rsv1: boolean },
    ): Buffer[];
  };
  Receiver: new (options: {
    isServer: boolean;
    binaryType: 'nodebuffer';
    maxPayload: number;
  }) => EventEmitter & { write(chunk: Buffer): void };
}

export const { Sender, Receiver } = createRequire(import.meta.url)('ws') as WsFraming;
