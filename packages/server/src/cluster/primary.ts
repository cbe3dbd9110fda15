import { type ChildProcess, fork } from 'node:child_process';
import { createServer as createHttpServer, type IncomingMessage, type ServerResponse } from 'node:http';
import { type AddressInfo, createServer as createNetServer, type Server, type Socket } from 'node:net';
import { defaultLimits } from '../limits';
import { createLogger, type Logger } from '../log';
import { quickRoomPlaces } from '../rooms/lobby';
import { ClusterLedger } from './cluster-ledger';
import { mergeMetrics } from './merge-metrics';
import { MessageChannel } from './message-channel';
import { maxHeadBytes, routeOf, workerUrl } from './request-head';
import type { ClusterMessage, WorkerStats } from './worker-directory';
import { type WorkerServerOptions, type WorkerStart, workerEnvironmentKey } from './worker-start';

/**
 * `nvmc start --workers N`: the primary process. It owns the one listening port and N worker
 * processes (node:child_process with an IPC channel). Each connection's HTTP head is read here
 * and the socket is handed, with those bytes, to the worker its request line names (`/ws?worker=2`
 * after a redirect), or to the next worker in turn. Child processes rather than worker threads or
 * node:cluster: only a process can be handed a socket (threads would relay every frame through
 * this one), and node:cluster's balancer picks a worker before a byte is read, so it cannot route
 * by room. Sockets travel on the IPC channel, everything else on a pipe of its own
 * (`MessageChannel`), so a lagging worker's directory answers never wait behind its sockets. The
 * primary also keeps the machine's room directory (`ClusterLedger`), answers
 * `/metrics` for every worker (labelled `worker`) and `/healthz`, and restarts a worker that dies.
 */

export interface ClusterOptions {
  workers: number;
  port?: number;
  host?: string;
  server: WorkerServerOptions;
  /** Serve `/metrics` on this other address instead of the game's port. */
  metricsAddress?: { port: number; host?: string };
  log?: Logger;
  /** Wait before a crashed worker is started again (ms). */
  restartDelayMs?: number;
}

export interface Cluster {
  url: string;
  port: number;
  metricsUrl?: string;
  /** The process id of each worker slot (1…N; undefined while one restarts). */
  workerPid(slot: number): number | undefined;
  /** Resolves when worker `slot` (re)started and said it is ready. */
  workerReady(slot: number): Promise<void>;
  /**
   * Every live worker's figures (benchmarks); `measure`: collect room tick durations until the next
   * call (which returns them).
   */
  stats(measure: boolean): Promise<WorkerStats[]>;
  /** Stops every worker (their rooms and sockets close with 1001), then the port. */
  close(): Promise<void>;
}

/**
 * Worker processes `nvmc start` runs without `--workers` (and the benchmark's fixed trials use):
 * see docs/scaling.md for the measurement behind it.
 */
export const defaultWorkerCount = 1;

const workerEntry = new URL('./worker-entry.js', import.meta.url).pathname;
/** How long /metrics waits for the workers' figures (ms). */
const metricsTimeoutMs = 2000;

interface WorkerSlot {
  slot: number;
  child: ChildProcess | null;
  /** The directory's messages, both ways (the IPC channel carries only handed sockets). */
  channel: MessageChannel<ClusterMessage> | null;
  ready: Promise<void>;
  markReady: () => void;
}

export async function startCluster(options: ClusterOptions): Promise<Cluster> {
  const { workers } = options;
  if (!Number.isInteger(workers) || workers < 1 || workers > 64) {
    throw new RangeError(`workers: ${workers} is not an integer in [1, 64]`);
  }
  const log = options.log ?? createLogger();
  const limits = { ...defaultLimits, ...options.server.limits };
  const startedAt = Date.now();
  const ledger = new ClusterLedger(quickRoomPlaces, workerUrl);
  const slots: WorkerSlot[] = [];
  let closing = false;
  let turn = 0;
  let nextMetricsRequest = 1;
  const metricsWaiters = new Map<number, (text: string) => void>();
  const statsWaiters = new Map<number, (stats: WorkerStats) => void>();

  /** A socket and its head on the IPC channel; any other message on the worker's own pipe. */
  const sendTo = (worker: WorkerSlot, message: ClusterMessage, handle?: Socket) => {
    const child = worker.child;
    if (!child?.connected) return false;
    try {
      if (handle) child.send(message, handle);
      else if (!worker.channel?.send(message)) return false;
      return true;
    } catch {
      return false;
    }
  };

  let broadcastTimer: NodeJS.Timeout | null = null;
  /** Every worker's rooms to every worker, at most every 50 ms. */
  const broadcastSoon = () => {
    if (broadcastTimer) return;
    broadcastTimer = setTimeout(() => {
      broadcastTimer = null;
      const rooms = ledger.rooms();
      for (const worker of slots) sendTo(worker, { type: 'directory', rooms });
    }, 50);
  };

  const onMessage = (worker: WorkerSlot, message: ClusterMessage) => {
    const now = performance.now();
    switch (message.type) {
      case 'ready':
        worker.markReady();
        broadcastSoon();
        return;
      case 'publish':
        ledger.publish(worker.slot, message.state);
        broadcastSoon();
        return;
      case 'release':
        ledger.release(message.reservation);
        return;
      case 'metricsText':
        metricsWaiters.get(message.id)?.(message.text);
        return;
      case 'statsReply':
        statsWaiters.get(message.id)?.(message.stats);
        statsWaiters.delete(message.id);
        return;
      case 'request': {
        let value: unknown;
        if (message.what === 'quickJoin') value = ledger.quickJoin(worker.slot, message.candidateRoomId, now);
        else if (message.what === 'offerTransfer') {
          ledger.offerTransfer(message.tokenHex, message.transfer, now);
          value = true;
        } else value = ledger.claimToken(worker.slot, message.tokenHex, now);
        sendTo(worker, { type: 'reply', id: message.id, value });
        return;
      }
    }
  };

  const startWorker = (worker: WorkerSlot) => {
    const highestRoom = ledger.highestRoomId.get(worker.slot);
    const highestPlayer = ledger.highestPlayerId.get(worker.slot);
    const start: WorkerStart = {
      slot: worker.slot,
      workers,
      roomIdFirst: highestRoom ? highestRoom + workers : worker.slot,
      playerIdFirst: highestPlayer ? highestPlayer + workers : worker.slot,
      server: options.server,
    };
    worker.ready = new Promise<void>((resolve) => {
      worker.markReady = resolve;
    });
    const child = fork(workerEntry, [], {
      env: { ...process.env, [workerEnvironmentKey]: JSON.stringify(start) },
      execArgv: ['--max-semi-space-size=64'],
      // fd 3: IPC, for the handed sockets; fd 4: the directory's pipe (MessageChannel).
      stdio: ['ignore', 'inherit', 'inherit', 'ipc', 'pipe'],
    });
    worker.child = child;
    const channel = new MessageChannel<ClusterMessage>(child.stdio[4] as Socket, (message) => {
      if (worker.child === child) onMessage(worker, message);
    });
    worker.channel = channel;
    child.on('error', (error) => log.error('worker.error', { worker: worker.slot, error: error.message }));
    // 'close', not 'exit': after the exit its last messages (a publication) may still be in the
    // pipe, and they are read before the worker counts as lost.
    child.on('close', (code, signal) => {
      if (worker.child === child) {
        worker.child = null;
        worker.channel = null;
      }
      if (closing) return;
      // Its rooms are gone; its players' tokens now say so (they get the lobby on reconnecting).
      log.error('worker.exited', { worker: worker.slot, pid: child.pid, code, signal });
      ledger.workerLost(worker.slot, performance.now(), limits.reconnectGraceMs);
      broadcastSoon();
      setTimeout(() => {
        if (closing) return;
        log.info('worker.restarting', { worker: worker.slot });
        startWorker(worker);
      }, options.restartDelayMs ?? 500).unref();
    });
  };

  for (let slot = 1; slot <= workers; slot++) {
    const worker: WorkerSlot = {
      slot,
      child: null,
      channel: null,
      ready: Promise.resolve(),
      markReady: () => {},
    };
    slots.push(worker);
    startWorker(worker);
  }

  /** /metrics and /healthz, answered here for every worker. */
  const ownHandler = async (request: IncomingMessage, response: ServerResponse) => {
    const path = (request.url ?? '').split('?')[0];
    if (path === '/healthz') {
      response.writeHead(200, { 'content-type': 'application/json' });
      response.end(
        JSON.stringify({
          ok: true,
          uptimeSeconds: Math.round((Date.now() - startedAt) / 1000),
          workers: slots.filter((worker) => worker.child?.connected).length,
          rooms: ledger.rooms().length,
        }),
      );
      return;
    }
    if (path !== '/metrics') {
      response.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' });
      response.end('only /metrics here\n');
      return;
    }
    const pages = await Promise.all(
      slots.map(
        (worker) =>
          new Promise<{ worker: number; text: string } | null>((resolve) => {
            const id = nextMetricsRequest++;
            const timer = setTimeout(() => {
              metricsWaiters.delete(id);
              resolve(null);
            }, metricsTimeoutMs);
            metricsWaiters.set(id, (text) => {
              clearTimeout(timer);
              metricsWaiters.delete(id);
              resolve({ worker: worker.slot, text });
            });
            if (!sendTo(worker, { type: 'metrics', id })) {
              clearTimeout(timer);
              metricsWaiters.delete(id);
              resolve(null);
            }
          }),
      ),
    );
    response.writeHead(200, { 'content-type': 'text/plain; version=0.0.4; charset=utf-8' });
    response.end(mergeMetrics(pages.filter((page) => page !== null)));
  };
  const own = createHttpServer((request, response) => {
    ownHandler(request, response).catch(() => {
      if (!response.headersSent) response.writeHead(500);
      response.end();
    });
  });

  /** Hands a connection (and the bytes read of it) on: to a worker, or to this process's own answers. */
  const route = (socket: Socket, head: Buffer) => {
    const lineEnd = head.indexOf('\r\n');
    const target = routeOf(head.subarray(0, lineEnd).toString('latin1'), workers);
    if (target.kind === 'primary' && !options.metricsAddress) {
      own.emit('connection', socket);
      socket.emit('data', head);
      socket.resume();
      return;
    }
    const candidates =
      target.kind === 'worker' ? [slots[target.slot - 1]] : slots.map((_, i) => slots[(turn + i) % workers]);
    if (target.kind !== 'worker') turn = (turn + 1) % workers;
    for (const worker of candidates) {
      if (sendTo(worker, { type: 'connection', head: head.toString('base64') }, socket)) return;
    }
    // The worker named is restarting (or none is up): the client retries, as after a dropped socket.
    socket.end('HTTP/1.1 503 Service Unavailable\r\nconnection: close\r\ncontent-length: 0\r\n\r\n');
  };

  /** Connections of each address whose head the primary is still reading (a slow-head flood is capped). */
  const readingHeads = new Map<string, number>();
  const listener: Server = createNetServer((socket) => {
    socket.on('error', () => {});
    const address = socket.remoteAddress ?? '';
    const reading = readingHeads.get(address) ?? 0;
    if (reading >= limits.maxConnectionsPerAddress) {
      socket.destroy();
      return;
    }
    readingHeads.set(address, reading + 1);
    let counted = true;
    const doneReading = () => {
      if (!counted) return;
      counted = false;
      const left = (readingHeads.get(address) ?? 1) - 1;
      if (left > 0) readingHeads.set(address, left);
      else readingHeads.delete(address);
    };
    const chunks: Buffer[] = [];
    let length = 0;
    const timer = setTimeout(() => socket.destroy(), limits.firstRequestTimeoutMs);
    const onData = (chunk: Buffer) => {
      chunks.push(chunk);
      length += chunk.length;
      const head = chunks.length === 1 ? chunk : Buffer.concat(chunks);
      if (head.indexOf('\r\n\r\n') < 0) {
        if (length > maxHeadBytes) socket.destroy();
        return;
      }
      socket.off('data', onData);
      socket.pause();
      clearTimeout(timer);
      doneReading();
      route(socket, head);
    };
    socket.on('data', onData);
    socket.on('close', () => {
      clearTimeout(timer);
      doneReading();
    });
  });

  let metricsServer: ReturnType<typeof createHttpServer> | undefined;
  try {
    await Promise.all(slots.map((worker) => worker.ready));
    await new Promise<void>((listening, failed) => {
      listener.once('error', failed);
      listener.listen(options.port ?? 8080, options.host ?? '127.0.0.1', () => {
        listener.off('error', failed);
        listening();
      });
    });
    if (options.metricsAddress) {
      metricsServer = own;
      await new Promise<void>((listening, failed) => {
        own.once('error', failed);
        own.listen(options.metricsAddress!.port, options.metricsAddress!.host ?? '127.0.0.1', () => {
          own.off('error', failed);
          listening();
        });
      });
    }
  } catch (error) {
    closing = true;
    for (const worker of slots) worker.child?.kill('SIGKILL');
    listener.close();
    throw error;
  }
  const port = (listener.address() as AddressInfo).port;
  const host = options.host ?? '127.0.0.1';
  const shownHost = host === '0.0.0.0' || host === '::' || host === '127.0.0.1' ? 'localhost' : host;
  const metricsInfo = metricsServer?.address() as AddressInfo | undefined;
  log.info('cluster.started', { workers, port });

  return {
    url: `http://${shownHost}:${port}/`,
    port,
    metricsUrl: metricsInfo
      ? `http://${options.metricsAddress?.host ?? '127.0.0.1'}:${metricsInfo.port}/metrics`
      : undefined,
    workerPid: (slot) => slots[slot - 1]?.child?.pid,
    workerReady: (slot) => slots[slot - 1].ready,
    stats: async (measure) => {
      const replies = await Promise.all(
        slots.map(
          (worker) =>
            new Promise<WorkerStats | null>((resolve) => {
              const id = nextMetricsRequest++;
              const timer = setTimeout(() => {
                statsWaiters.delete(id);
                resolve(null);
              }, metricsTimeoutMs * 5);
              statsWaiters.set(id, (stats) => {
                clearTimeout(timer);
                resolve(stats);
              });
              if (!sendTo(worker, { type: 'stats', id, measure })) {
                clearTimeout(timer);
                statsWaiters.delete(id);
                resolve(null);
              }
            }),
        ),
      );
      return replies.filter((stats) => stats !== null);
    },
    close: async () => {
      if (closing) return;
      closing = true;
      listener.close();
      if (broadcastTimer) clearTimeout(broadcastTimer);
      await Promise.all(
        slots.map(
          (worker) =>
            new Promise<void>((stopped) => {
              const child = worker.child;
              if (!child || child.exitCode !== null || child.signalCode !== null) {
                stopped();
                return;
              }
              const force = setTimeout(() => child.kill('SIGKILL'), 5000);
              child.once('exit', () => {
                clearTimeout(force);
                stopped();
              });
              if (!sendTo(worker, { type: 'shutdown' })) child.kill('SIGTERM');
            }),
        ),
      );
      if (metricsServer) await new Promise<void>((closed) => metricsServer!.close(() => closed()));
    },
  };
}
