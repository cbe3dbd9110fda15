import {
  decodeServerMessage,
  encodeClientMessage,
  PROTOCOL_VERSION,
  type RoomSummary,
  type ServerMessage,
} from '@nvmc/core';
import type { SocketLike } from '../session/remote-session';

/** What the lobby shows of a server: its rooms and the round trip of one ping, ms. */
export interface RoomListing {
  rooms: RoomSummary[];
  pingMs: number;
}

export interface ListRoomsOptions {
  /** The browser's WebSocket by default; `ws` in Node tests. */
  createSocket?: (url: string) => SocketLike;
  /** Milliseconds, monotonic (performance.now in the browser). */
  now?: () => number;
  /** Gives up after this long, ms (default 5000). */
  timeoutMs?: number;
}

/**
 * Asks a game server for its rooms over protocol v2 (docs/protocol.md: hello, welcome, listRooms,
 * roomList) and times one ping on the way, then closes the socket: the start screen's Online list.
 * Rejects with an error naming the address when nothing answers there, so the lobby can say the
 * game is offline and local play goes on.
 */
export function listRooms(url: string, options: ListRoomsOptions = {}): Promise<RoomListing> {
  const createSocket = options.createSocket ?? ((to: string) => new WebSocket(to) as unknown as SocketLike);
  const now = options.now ?? (() => performance.now());
  const timeoutMs = options.timeoutMs ?? 5000;
  return new Promise((resolve, reject) => {
    let socket: SocketLike;
    try {
      socket = createSocket(url);
    } catch (error) {
      reject(new Error(`lobby: ${url} is not a game server's address: ${(error as Error).message}`));
      return;
    }
    let rooms: RoomSummary[] | null = null;
    let pingMs: number | null = null;
    let settled = false;
    const finish = (error: Error | null) => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      socket.onopen = socket.onmessage = socket.onerror = socket.onclose = null;
      socket.close(1000, 'listed');
      if (error) reject(error);
      else resolve({ rooms: rooms ?? [], pingMs: pingMs ?? 0 });
    };
    const timer = setTimeout(
      () => finish(new Error(`lobby: no answer from ${url} in ${timeoutMs / 1000} s`)),
      timeoutMs,
    );
    socket.binaryType = 'arraybuffer';
    socket.onopen = () => {
      socket.send(encodeClientMessage({ type: 'hello', protocol: PROTOCOL_VERSION, name: 'lobby' }));
    };
    socket.onmessage = (event) => {
      const data = event.data;
      const bytes =
        data instanceof ArrayBuffer
          ? new Uint8Array(data)
          : ArrayBuffer.isView(data)
            ? new Uint8Array(data.buffer, data.byteOffset, data.byteLength)
            : null;
      if (!bytes) return;
      let message: ServerMessage;
      try {
        message = decodeServerMessage(bytes);
      } catch (error) {
        finish(
          new Error(`lobby: ${url} sent a message this client cannot read: ${(error as Error).message}`),
        );
        return;
      }
      if (message.type === 'welcome') {
        socket.send(encodeClientMessage({ type: 'ping', clientTime: now() }));
        socket.send(encodeClientMessage({ type: 'listRooms' }));
      } else if (message.type === 'pong') {
        pingMs = Math.max(0, now() - message.clientTime);
      } else if (message.type === 'roomList') {
        rooms = message.rooms;
      } else if (message.type === 'error') {
        finish(new Error(`lobby: ${url}: server error ${message.code}: ${message.message}`));
        return;
      }
      if (rooms !== null && pingMs !== null) finish(null);
    };
    socket.onerror = () => finish(new Error(`lobby: no game server at ${url}`));
    socket.onclose = (event) =>
      finish(
        new Error(
          `lobby: ${url} closed the connection (${event.code}${event.reason ? ` ${event.reason}` : ''})`,
        ),
      );
  });
}
