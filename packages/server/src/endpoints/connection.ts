import type { Duplex } from 'node:stream';
import type { WebSocket } from 'ws';
import { cutToUtf8Bytes, type ServerLimits } from '../limits';
import type { Logger } from '../log';
import type { ServerMetrics } from '../metrics';
import { TokenBucket } from '../token-bucket';
import { framePayload } from './ws-frame';

/** WebSocket close codes the server uses for its own failures and for a client it cannot serve. */
export const closeCodes = {
  /** RFC 6455 "policy violation": the client let more than `sendCloseBytes` queue up. */
  policy: 1008,
  /** RFC 6455 "internal error": a handler of this connection threw; the process and other clients go on. */
  internalError: 1011,
  /** One address holds as many of something (book logins) as it may. */
  addressLimit: 4012,
} as const;

/** How much a message matters when the socket is backed up (`sendDropBytes`). */
export type Priority = 'essential' | 'droppable';

/**
 * What both endpoints share about one socket: the rate limit, byte counting, the send-side caps,
 * the heartbeat's ping/pong, the error boundary around its handlers, and closing with a code and a
 * logged reason ("kick").
 */
export class Connection {
  private readonly bucket: TokenBucket;
  closed = false;
  /** Heartbeat: pings sent in a row that no pong answered. */
  missedPongs = 0;
  /**
   * Heartbeat: the payload of the ping that is out and unanswered (null: none). Only a pong echoing
   * it counts (RFC 6455 §5.5.3): unsolicited pongs, which a client that never reads can send at
   * will, keep no one alive.
   */
  private pingPayload: Buffer | null = null;
  private pingsSent = 0;
  /** Resources served so far (bounded by `maxResourceRequests`). */
  resourcesServed = 0;
  /** Messages dropped because the socket was backed up. */
  dropped = 0;
  /** Whether `sendFrame` writes frames to the socket itself (decided on its first frame). */
  private framesWhole: boolean | undefined;

  constructor(
    readonly socket: WebSocket,
    readonly id: number,
    readonly protocol: 'v1' | 'v2',
    readonly limits: ServerLimits,
    readonly metrics: ServerMetrics,
    readonly log: Logger,
    /** The peer's IP address (for the logs and the per-address limits). */
    readonly address = '',
    /**
     * The TCP (or TLS) socket `ws` upgraded, for frames built whole (`sendFrame`); without it they go
     * through `ws`'s `send`.
     */
    private readonly stream?: Duplex,
  ) {
    this.bucket = new TokenBucket(limits.messagesPerSecond, limits.messageBurst, performance.now());
    socket.on('pong', (data: Buffer) => {
      if (this.pingPayload === null || !this.pingPayload.equals(data)) return;
      this.pingPayload = null;
      this.missedPongs = 0;
    });
  }

  /** The heartbeat's beat, before it pings: counts the ping still out, if any, as missed. */
  countMissedPong(): void {
    if (this.pingPayload !== null) this.missedPongs++;
  }

  /** The heartbeat's ping, with a payload only its own pong echoes. */
  ping(): void {
    const payload = Buffer.alloc(8);
    payload.writeUInt32BE(this.id >>> 0, 0);
    payload.writeUInt32BE(++this.pingsSent >>> 0, 4);
    this.pingPayload = payload;
    this.socket.ping(payload);
  }

  /**
   * Runs one handler of this connection (a frame, a close, a timer, a room callback) so that a
   * throw is logged with the connection and closes THIS connection with 1011, never the process.
   */
  guard(what: string, handler: () => void): void {
    try {
      handler();
    } catch (error) {
      this.fail(what, error);
    }
  }

  /** A handler of this connection threw: log it with the connection and close with 1011. */
  fail(what: string, error: unknown): void {
    this.metrics.kicked('internal_error');
    this.log.error('connection.handler_failed', {
      connection: this.id,
      protocol: this.protocol,
      address: this.address,
      handler: what,
      error: error instanceof Error ? (error.stack ?? error.message) : String(error),
    });
    if (this.closed) return;
    this.closed = true;
    try {
      this.socket.close(closeCodes.internalError, 'internal error');
    } catch {
      this.socket.terminate();
    }
  }

  /** Counts an incoming message; false (and the connection is closed) when it is over the rate limit. */
  admit(bytes: number): boolean {
    this.metrics.bytesIn += bytes;
    this.metrics.messagesIn++;
    if (this.bucket.take(performance.now())) return true;
    this.kick(4001, 'rate limit exceeded', 'flood');
    return false;
  }

  /** True when the socket has so much queued that a snapshot should be skipped. */
  congested(): boolean {
    return this.socket.bufferedAmount > this.limits.backpressureBytes;
  }

  /**
   * Queues a message, within the send-side caps: above `sendDropBytes` queued only essential
   * messages go out (the rest are dropped and counted), above `sendCloseBytes` the connection is
   * closed with 1008 — so nothing queues without bound, whatever the client asks for or fails to read.
   * Returns whether the message was queued.
   */
  send(data: Uint8Array | string, priority: Priority = 'essential'): boolean {
    if (this.closed || this.socket.readyState !== this.socket.OPEN) return false;
    const queued = this.socket.bufferedAmount;
    if (queued > this.limits.sendCloseBytes) {
      this.kick(closeCodes.policy, `${queued} bytes queued unread`, 'send_queue');
      return false;
    }
    if (priority === 'droppable' && queued > this.limits.sendDropBytes) {
      this.dropped++;
      this.metrics.messagesDropped++;
      return false;
    }
    this.metrics.bytesOut += typeof data === 'string' ? Buffer.byteLength(data) : data.length;
    this.socket.send(data);
    return true;
  }

  /**
   * Queues a whole binary frame (`binaryFrame`), within the same caps as `send` (essential). Written
   * straight to the socket `ws` upgraded: one buffer, one `write`, no header of `ws`'s own. That is
   * safe while `ws` writes each of its frames at once too, i.e. with no extension (permessage-deflate
   * would queue frames while it compresses): then frames written here and by `ws` keep their order,
   * and `bufferedAmount` counts both (it is the socket's queue). Otherwise `ws` sends the payload.
   */
  sendFrame(frame: Uint8Array): boolean {
    if (this.closed || this.socket.readyState !== this.socket.OPEN) return false;
    const queued = this.socket.bufferedAmount;
    if (queued > this.limits.sendCloseBytes) {
      this.kick(closeCodes.policy, `${queued} bytes queued unread`, 'send_queue');
      return false;
    }
    const payload = framePayload(frame);
    this.metrics.bytesOut += payload.length;
    // Extensions are negotiated in the handshake, before the first frame: asked once.
    this.framesWhole ??= this.stream !== undefined && this.socket.extensions === '';
    if (this.framesWhole && this.stream!.writable) this.stream!.write(frame);
    else this.socket.send(payload);
    return true;
  }

  /** Closes for misbehaving: logged, counted by reason. */
  kick(code: number, reason: string, metric: string): void {
    if (this.closed) return;
    this.metrics.kicked(metric);
    this.log.warn('connection.kicked', {
      connection: this.id,
      protocol: this.protocol,
      address: this.address,
      code,
      reason,
    });
    this.close(code, reason);
  }

  close(code: number, reason: string): void {
    if (this.closed) return;
    this.closed = true;
    // Close reasons are limited to 123 bytes by the WebSocket protocol.
    this.socket.close(code, cutToUtf8Bytes(reason, 120));
    if (code === closeCodes.policy) {
      // The close frame waits behind what is queued; a client that does not read gets a second to
      // take it, then the socket (and its megabytes) goes, not after ws's 30 s close timeout.
      setTimeout(() => this.socket.terminate(), 1000).unref();
    }
  }
}
