import {
  type ClientMessage,
  decodeServerMessage,
  encodeClientMessage,
  type NetSnapshotState,
  type ServerMessage,
  type SnapshotMessage,
  snapshotState,
} from '@nvmc/core';
import WebSocket from 'ws';

type ByType<T extends ServerMessage['type']> = Extract<ServerMessage, { type: T }>;

/**
 * A protocol v2 client for tests: decodes every frame (delta snapshots against the baselines it
 * kept), acknowledges snapshots unless told not to, and lets a test wait for a message.
 */
export class V2TestClient {
  readonly received: ServerMessage[] = [];
  readonly baselines = new Map<number, NetSnapshotState>();
  /** Raw frame sizes of snapshots received. */
  readonly snapshotBytes: number[] = [];
  autoAck = true;
  readonly closed: Promise<{ code: number; reason: string }>;
  private waiters: { test: (m: ServerMessage) => boolean; resolve: (m: ServerMessage) => void }[] = [];
  /** Per message type: index in `received` after the last message `next` returned. */
  private readonly cursors = new Map<string, number>();

  private constructor(readonly socket: WebSocket) {
    socket.binaryType = 'nodebuffer';
    socket.on('message', (data: Buffer) => this.onFrame(new Uint8Array(data)));
    this.closed = new Promise((resolve) =>
      socket.on('close', (code, reason) => resolve({ code, reason: reason.toString() })),
    );
    socket.on('error', () => {});
  }

  static connect(url: string): Promise<V2TestClient> {
    const socket = new WebSocket(url);
    return new Promise((resolve, reject) => {
      socket.once('open', () => resolve(new V2TestClient(socket)));
      socket.once('error', reject);
    });
  }

  /** Connects and says hello (with a picked car colour if given); resolves with the welcome. */
  static async hello(url: string, name = 'Tester', token?: Uint8Array, colour?: string) {
    const client = await V2TestClient.connect(url);
    client.send({
      type: 'hello',
      protocol: 2,
      name,
      ...(token ? { token } : {}),
      ...(colour ? { colour } : {}),
    });
    const welcome = await client.next('welcome');
    return { client, welcome };
  }

  private onFrame(bytes: Uint8Array): void {
    const message = decodeServerMessage(bytes, (tick) => this.baselines.get(tick));
    if (message.type === 'snapshot') {
      this.snapshotBytes.push(bytes.length);
      this.baselines.set(message.tick, snapshotState(message));
      for (const tick of this.baselines.keys()) if (tick < message.tick - 120) this.baselines.delete(tick);
      if (this.autoAck) this.send({ type: 'ack', tick: message.tick });
    }
    this.received.push(message);
    this.waiters = this.waiters.filter((waiter) => {
      if (!waiter.test(message)) return true;
      waiter.resolve(message);
      return false;
    });
  }

  send(message: ClientMessage): void {
    if (this.socket.readyState === WebSocket.OPEN) this.socket.send(encodeClientMessage(message));
  }

  /**
   * The first message of a type after the last one `next` returned for that type (already received
   * or still to come) that passes `test`.
   */
  next<T extends ServerMessage['type']>(
    type: T,
    test: (message: ByType<T>) => boolean = () => true,
    timeoutMs = 4000,
  ): Promise<ByType<T>> {
    const from = this.cursors.get(type) ?? 0;
    for (let i = from; i < this.received.length; i++) {
      const message = this.received[i];
      if (message.type === type && test(message as ByType<T>)) {
        this.cursors.set(type, i + 1);
        return Promise.resolve(message as ByType<T>);
      }
    }
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`timed out waiting for ${type}`)), timeoutMs);
      this.waiters.push({
        test: (m) => m.type === type && test(m as ByType<T>),
        resolve: (m) => {
          clearTimeout(timer);
          this.cursors.set(type, this.received.length);
          resolve(m as ByType<T>);
        },
      });
    });
  }

  /** Like `next`, but only for messages that arrive after this call. */
  nextNew<T extends ServerMessage['type']>(
    type: T,
    test: (message: ByType<T>) => boolean = () => true,
    timeoutMs = 4000,
  ): Promise<ByType<T>> {
    this.cursors.set(type, this.received.length);
    return this.next(type, test, timeoutMs);
  }

  snapshots(): SnapshotMessage[] {
    return this.received.filter((m): m is SnapshotMessage => m.type === 'snapshot');
  }

  close(): void {
    this.socket.close();
  }
}
