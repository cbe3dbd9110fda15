import type { Duplex } from 'node:stream';
import {
  type ClientMessage,
  decodeServerMessage,
  encodeClientMessage,
  type NetInput,
  type NetSnapshotState,
  netInputFromCar,
  neutralInput,
  ProtocolError,
  parseRace,
  type Race,
  type ServerMessage,
  snapshotParts,
  snapshotState,
} from '@nvmc/core';
import WebSocket from 'ws';
import { maskedBinaryFrame } from './client-frame';
import { RoomView } from './room-view';

/**
 * Headless protocol v2 clients that drive like the core's bots (`nvmc bots`, the server benchmark):
 * hello, join a room (or quick join), fetch the race by its hash, then on every snapshot acknowledge
 * it and send the bot's inputs for the ticks until the next one, each decided from the state the
 * room view predicts for its tick (tick-stamped, sequence-numbered, the previous bundle repeated).
 * Everything goes through the real protocol and the real codecs.
 */

export interface BotClientOptions {
  /** ws://host:port/ws */
  url: string;
  name: string;
  /** 0 = quick join. */
  roomId?: number;
  skill?: number;
  /** Shared by the clients of one process: races by hash and room views by room id. */
  shared?: BotClientShared;
  /** Ticks ahead of the newest snapshot the inputs are stamped (covers the trip to the server). */
  leadTicks?: number;
}

export class BotClientShared {
  readonly races = new Map<string, Promise<Race>>();
  readonly views = new Map<number, RoomView>();
  /**
   * The snapshots decoded lately in each room, one per tick and baseline the bots acknowledged: its
   * bots get the same bytes but for their own `lastInputSeq` (`snapshotParts` finds the shared part),
   * so one decoding per tick and baseline serves them all. Keeping only the newest one, 30 % of the
   * snapshots were shared at 48 clients rather than 7 in 8: a server catching up sends a room's
   * snapshots two at a time, so each bot's second replaced the first before the next bot read it.
   */
  readonly decoded = new Map<number, DecodedSnapshot[]>();
}

/** Decodings kept per room (a few snapshots' worth, a few baselines each). */
const DECODES_KEPT = 16;

interface DecodedSnapshot {
  tick: number;
  baseDistance: number;
  /** The bytes after `lastInputSeq`: phase, countdown, cars, events. */
  tail: Buffer;
  state: NetSnapshotState;
}

export interface BotClientStats {
  snapshots: number;
  /** Snapshots another bot of the process had decoded already (same bytes but the sequence number). */
  sharedDecodes: number;
  bytesIn: number;
  bytesOut: number;
  messagesOut: number;
}

export class BotClient {
  readonly stats: BotClientStats = {
    snapshots: 0,
    sharedDecodes: 0,
    bytesIn: 0,
    bytesOut: 0,
    messagesOut: 0,
  };
  carId = 0;
  roomId = 0;
  /** Resolves when the client is in a room and driving; rejects on a refusal. */
  readonly ready: Promise<void>;
  readonly closed: Promise<{ code: number; reason: string }>;
  private socket!: WebSocket;
  /**
   * The TCP socket under `socket` once the upgrade succeeded (the 'upgrade' event's response), which
   * `send` writes its framed messages to; undefined when `ws` negotiated an extension (it then sends).
   */
  private stream: Duplex | undefined;
  /** The reconnection token of the welcome: a redirect to another worker or node carries the bot over with it. */
  private token: Uint8Array | undefined;
  /** Sent to another worker or node: the server there puts the bot in its room on hello. */
  private redirected = false;
  private resolveClosed!: (closed: { code: number; reason: string }) => void;
  private readonly shared: BotClientShared;
  private readonly baselines = new Map<number, NetSnapshotState>();
  private readonly pendingResources = new Map<string, (body: string) => void>();
  private view: RoomView | null = null;
  private ticksPerSnapshot = 3;
  private seq = 0;
  private lastTick = -1;
  private previous: NetInput[] = [];
  private markReady!: () => void;
  private fail!: (error: Error) => void;

  constructor(private readonly options: BotClientOptions) {
    this.shared = options.shared ?? new BotClientShared();
    this.ready = new Promise((resolve, reject) => {
      this.markReady = resolve;
      this.fail = reject;
    });
    this.ready.catch(() => {});
    this.closed = new Promise((resolve) => {
      this.resolveClosed = resolve;
    });
    this.open(options.url);
  }

  private open(url: string): void {
    const socket = new WebSocket(url);
    socket.binaryType = 'nodebuffer';
    this.socket = socket;
    this.stream = undefined;
    socket.on('upgrade', (response) => {
      // Our own frames may go to the socket only while ws writes its frames at once (no extension).
      if (this.socket === socket && !response.headers['sec-websocket-extensions'])
        this.stream = response.socket;
    });
    socket.on('close', (code, reason) => {
      if (this.socket !== socket) return;
      this.leaveView();
      this.fail(new Error(`bot ${this.options.name}: closed ${code} ${reason.toString()}`));
      this.resolveClosed({ code, reason: reason.toString() });
    });
    socket.on('error', (error) => {
      if (this.socket === socket) this.fail(error);
    });
    socket.on('open', () =>
      this.send({
        type: 'hello',
        protocol: 2,
        name: this.options.name,
        ...(this.token ? { token: this.token } : {}),
      }),
    );
    socket.on('message', (data: Buffer) => {
      // A plain Uint8Array view of the bytes, not a copy (the codec's `slice` then copies what it keeps,
      // which on a Buffer would be a view).
      if (this.socket === socket) this.onFrame(new Uint8Array(data.buffer, data.byteOffset, data.length));
    });
  }

  private send(message: ClientMessage): void {
    if (this.socket.readyState !== WebSocket.OPEN) return;
    const bytes = encodeClientMessage(message);
    this.stats.bytesOut += bytes.length;
    this.stats.messagesOut++;
    // The same bytes on the wire as `ws`'s send of `bytes`, framed here in one buffer (client-frame.ts).
    if (this.stream?.writable) this.stream.write(maskedBinaryFrame(bytes));
    else this.socket.send(bytes);
  }

  private onFrame(bytes: Uint8Array): void {
    this.stats.bytesIn += bytes.length;
    const parts = this.view ? snapshotParts(bytes) : null;
    if (parts) {
      const tail = Buffer.from(
        bytes.buffer,
        bytes.byteOffset + parts.tailOffset,
        bytes.length - parts.tailOffset,
      );
      const decoded = this.shared.decoded
        .get(this.roomId)
        ?.find((d) => d.tick === parts.tick && d.baseDistance === parts.baseDistance && d.tail.equals(tail));
      if (decoded && (parts.baseDistance === 0 || this.baselines.has(parts.tick - parts.baseDistance))) {
        // Another bot of this process decoded these very bytes (its own sequence number aside).
        this.stats.snapshots++;
        this.stats.sharedDecodes++;
        this.onSnapshot(decoded.state);
        return;
      }
    }
    let message: ServerMessage;
    try {
      message = decodeServerMessage(bytes, (tick) => this.baselines.get(tick));
    } catch (error) {
      if (!(error instanceof ProtocolError)) throw error;
      // A delta against a baseline we no longer have: forget the baselines, the next one comes in full.
      this.baselines.clear();
      return;
    }
    switch (message.type) {
      case 'welcome':
        this.ticksPerSnapshot = Math.max(1, Math.round(message.tickRate / message.snapshotRate));
        this.token = message.token;
        if (!this.redirected)
          this.send({ type: 'joinRoom', roomId: this.options.roomId ?? 0, spectate: false });
        return;
      case 'redirect': {
        // The room is on another worker or node (docs/scaling.md): go there with the token.
        const previous = this.socket;
        this.redirected = true;
        this.open(new URL(message.url, previous.url).href);
        previous.close(1000, 'redirected');
        return;
      }
      case 'joined':
        void this.joined(message);
        return;
      case 'resource':
        this.pendingResources.get(message.hash)?.(message.body);
        this.pendingResources.delete(message.hash);
        return;
      case 'snapshot': {
        this.stats.snapshots++;
        const state = snapshotState(message);
        if (parts && this.view) {
          let kept = this.shared.decoded.get(this.roomId);
          if (!kept) {
            kept = [];
            this.shared.decoded.set(this.roomId, kept);
          }
          if (kept.length === DECODES_KEPT) kept.shift();
          kept.push({
            tick: parts.tick,
            baseDistance: parts.baseDistance,
            tail: Buffer.from(bytes.subarray(parts.tailOffset)),
            state,
          });
        }
        this.onSnapshot(state);
        return;
      }
      case 'error':
        this.fail(new Error(`bot ${this.options.name}: server error ${message.code}: ${message.message}`));
        return;
      default:
        return;
    }
  }

  private async joined(message: Extract<ServerMessage, { type: 'joined' }>): Promise<void> {
    this.carId = message.carId;
    this.roomId = message.roomId;
    try {
      const race = await this.race(message.raceHash);
      let view = this.shared.views.get(message.roomId);
      if (!view) {
        view = new RoomView(race, message.carModel, message.laps, message.roomId);
        this.shared.views.set(message.roomId, view);
      }
      view.drive(message.carId, this.options.skill ?? 0.8);
      this.view = view;
      this.markReady();
    } catch (error) {
      this.fail(error as Error);
      this.socket.close(1000, 'cannot read the race');
    }
  }

  /** The race by its hash: fetched once per process through the protocol, parsed once. */
  private race(hash: string): Promise<Race> {
    let race = this.shared.races.get(hash);
    if (!race) {
      race = new Promise<string>((resolve) => {
        this.pendingResources.set(hash, resolve);
        this.send({ type: 'resourceRequest', hash });
      }).then((body) => parseRace(body).race);
      this.shared.races.set(hash, race);
    }
    return race;
  }

  private onSnapshot(state: NetSnapshotState): void {
    this.baselines.set(state.tick, state);
    // Oldest first (snapshots come in tick order): stop at the first one still recent enough.
    for (const tick of this.baselines.keys()) {
      if (tick >= state.tick - 90) break;
      this.baselines.delete(tick);
    }
    if (!this.view) {
      this.send({ type: 'ack', tick: state.tick });
      return;
    }
    const lead = this.options.leadTicks ?? 2;
    this.view.update(state, lead, this.ticksPerSnapshot);
    const inputs: NetInput[] = [];
    const first = Math.max(this.lastTick + 1, state.tick + lead);
    let resetSent = false;
    for (let k = 0; k < this.ticksPerSnapshot; k++) {
      const chosen = this.view.inputAt(this.carId, first + k);
      // A reset acts on the press: send it once a bundle.
      const reset: boolean = (chosen?.reset ?? false) && !resetSent;
      resetSent ||= reset;
      inputs.push(netInputFromCar({ ...(chosen ?? neutralInput), reset }, ++this.seq, first + k));
    }
    this.lastTick = first + this.ticksPerSnapshot - 1;
    const bundle = [...this.previous, ...inputs].slice(-8);
    this.previous = inputs;
    this.send({ type: 'input', ackTick: state.tick, inputs: bundle });
  }

  private leaveView(): void {
    if (!this.view) return;
    this.view.release(this.carId);
    if (this.view.drivenCount === 0) {
      this.shared.views.delete(this.roomId);
      this.shared.decoded.delete(this.roomId);
    }
    this.view = null;
  }

  close(): void {
    this.socket.close(1000, 'bot done');
  }
}
