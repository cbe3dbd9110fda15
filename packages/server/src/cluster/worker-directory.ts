import type { RoomSummary } from '@nvmc/core';
import type {
  ProcessState,
  QuickJoinPlace,
  RoomDirectory,
  TokenClaim,
  Transfer,
} from '../directory/room-directory';

/**
 * A worker's side of the machine's room directory: requests to the primary process over the
 * directory's pipe (MessageChannel; the IPC channel carries only handed sockets), and the primary's
 * broadcast of every worker's rooms. Messages of one channel arrive in order, so a publication sent
 * before a release is counted before it.
 */

/** Messages between the primary and a worker (both directions), besides handed-over sockets. */
export type ClusterMessage =
  | { type: 'ready' }
  | { type: 'publish'; state: ProcessState }
  | { type: 'release'; reservation: string }
  | { type: 'request'; id: number; what: 'quickJoin'; candidateRoomId: number }
  | { type: 'request'; id: number; what: 'offerTransfer'; tokenHex: string; transfer: Transfer }
  | { type: 'request'; id: number; what: 'claimToken'; tokenHex: string }
  | { type: 'reply'; id: number; value: unknown }
  | { type: 'directory'; rooms: { slot: number; room: RoomSummary }[] }
  | { type: 'metrics'; id: number }
  | { type: 'metricsText'; id: number; text: string }
  | { type: 'stats'; id: number; measure: boolean }
  | { type: 'statsReply'; id: number; stats: WorkerStats }
  | { type: 'connection'; head: string }
  | { type: 'shutdown' };

/** What a worker measured (benchmarks): its rooms' progress, CPU, event-loop use, tick durations. */
export interface WorkerStats {
  slot: number;
  pid: number;
  rooms: { id: number; phase: string; ticks: number; dropped: number; owed: number }[];
  cpuMicros: number;
  eventLoop: { idle: number; active: number };
  bytesIn: number;
  bytesOut: number;
  rssBytes: number;
  /** Room tick durations (ms) since the last request that asked to measure. */
  tickMs: number[];
}

type Request =
  | { what: 'quickJoin'; candidateRoomId: number }
  | { what: 'offerTransfer'; tokenHex: string; transfer: Transfer }
  | { what: 'claimToken'; tokenHex: string };

/**
 * How long a request to the primary may take before the player gets an error (ms). Generous: the
 * answers have their own pipe (MessageChannel), but a worker whose event loop lags for seconds (a
 * connection storm on an overloaded machine) still reads them late.
 */
const requestTimeoutMs = 30_000;

export class WorkerDirectory implements RoomDirectory {
  private rooms: { slot: number; room: RoomSummary }[] = [];
  private readonly waiting = new Map<
    number,
    { resolve: (value: unknown) => void; reject: (error: Error) => void; timer: NodeJS.Timeout }
  >();
  private nextRequest = 1;
  private lastPublished = '';
  private publisher: NodeJS.Timeout | null = null;
  private state: () => ProcessState = () => ({ rooms: [], players: [] });

  constructor(
    private readonly slot: number,
    private readonly send: (message: ClusterMessage) => void,
    /** The redirect address of a worker slot (relative: the same host and port). */
    private readonly urlOf: (slot: number) => string,
  ) {}

  /** Starts publishing this worker's state (every `intervalMs` when it changed, and on `publishNow`). */
  start(state: () => ProcessState, intervalMs = 100): void {
    this.state = state;
    this.publishNow();
    this.publisher = setInterval(() => this.publishIfChanged(), intervalMs);
    this.publisher.unref();
  }

  /** A message from the primary (the worker's `process.on('message')` passes them here). */
  receive(message: ClusterMessage): void {
    if (message.type === 'directory') {
      this.rooms = message.rooms;
      return;
    }
    if (message.type !== 'reply') return;
    const waiter = this.waiting.get(message.id);
    if (!waiter) return;
    this.waiting.delete(message.id);
    clearTimeout(waiter.timer);
    waiter.resolve(message.value);
  }

  remoteRooms(): RoomSummary[] {
    return this.rooms.filter(({ slot }) => slot !== this.slot).map(({ room }) => room);
  }

  locate(roomId: number): string | undefined {
    const found = this.rooms.find(({ room }) => room.id === roomId);
    return found && found.slot !== this.slot ? this.urlOf(found.slot) : undefined;
  }

  quickJoin(candidateRoomId: number): Promise<QuickJoinPlace> {
    return this.request({ what: 'quickJoin', candidateRoomId }) as Promise<QuickJoinPlace>;
  }

  release(reservation: string): void {
    this.send({ type: 'release', reservation });
  }

  async offerTransfer(tokenHex: string, transfer: Transfer): Promise<void> {
    await this.request({ what: 'offerTransfer', tokenHex, transfer });
  }

  claimToken(tokenHex: string): Promise<TokenClaim> {
    return this.request({ what: 'claimToken', tokenHex }) as Promise<TokenClaim>;
  }

  publishNow(): void {
    const state = this.state();
    this.lastPublished = JSON.stringify(state);
    this.send({ type: 'publish', state });
  }

  close(): void {
    if (this.publisher) clearInterval(this.publisher);
    for (const waiter of this.waiting.values()) {
      clearTimeout(waiter.timer);
      waiter.reject(new Error('the worker is closing'));
    }
    this.waiting.clear();
  }

  private publishIfChanged(): void {
    const state = this.state();
    const text = JSON.stringify(state);
    if (text === this.lastPublished) return;
    this.lastPublished = text;
    this.send({ type: 'publish', state });
  }

  private request(request: Request): Promise<unknown> {
    const id = this.nextRequest++;
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.waiting.delete(id);
        reject(new Error(`the primary process did not answer ${request.what} within ${requestTimeoutMs} ms`));
      }, requestTimeoutMs);
      this.waiting.set(id, { resolve, reject, timer });
      this.send({ type: 'request', id, ...request } as ClusterMessage);
    });
  }
}
