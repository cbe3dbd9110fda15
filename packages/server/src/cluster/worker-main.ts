import { Socket } from 'node:net';
import { performance } from 'node:perf_hooks';
import { World } from '@nvmc/core';
import { createGameServer } from '../game-server';
import { createLogger, silentLogger } from '../log';
import { loadRaceText } from '../rooms/lobby';
import { MessageChannel } from './message-channel';
import { workerUrl } from './request-head';
import { type ClusterMessage, WorkerDirectory } from './worker-directory';
import { type WorkerStart, workerEnvironmentKey } from './worker-start';

/**
 * A server worker process (`nvmc start --workers N`): the game server without a port of its own.
 * The primary process hands it the connections for its rooms (socket and the bytes of the HTTP
 * head it read); its rooms, their tick grid, snapshots and every limit of the hardening are this
 * worker's alone, and the other workers' rooms come from the primary's directory. The sockets come
 * on the IPC channel; every other message, both ways, on the directory's pipe (fd 4, MessageChannel).
 */

const start = JSON.parse(process.env[workerEnvironmentKey] ?? 'null') as WorkerStart | null;
if (!start || !process.send)
  throw new Error('worker-main: start me through the primary process (nvmc start --workers)');
// Messages that come before the server is up wait for it (a room broadcast of the other workers).
const early: ClusterMessage[] = [];
let onChannelMessage: (message: ClusterMessage) => void = (message) => early.push(message);
const channel = new MessageChannel<ClusterMessage>(
  new Socket({ fd: 4, readable: true, writable: true }),
  (message) => onChannelMessage(message),
);
const send = (message: ClusterMessage) => {
  channel.send(message);
};
const { slot, workers, server: options } = start;
const log = options.quiet
  ? silentLogger
  : createLogger({ sink: (line) => process.stdout.write(`{"worker":${slot},${line.slice(1)}\n`) });
const directory = new WorkerDirectory(slot, send, workerUrl);
const v1Race = options.v1Race
  ? (({ warnings: _warnings, ...race }) => race)(loadRaceText(options.v1Race.raceId, options.v1Race.text))
  : undefined;
let measuring = false;
let tickMs: number[] = [];
const { countdownTicks } = options;
const server = await createGameServer({
  listen: false,
  clientDir: options.clientDir,
  racesDir: options.racesDir,
  sourceMaps: options.sourceMaps,
  multiplayer: {
    racesDir: options.racesDir,
    v1Race,
    bots: options.bots,
    rates: { snapshotHz: options.snapshotHz },
    // Worker 1 holds the book clients' room (the primary sends it /nvmc and /).
    openV1Room: slot === 1 && (options.openV1Room ?? true),
    idleRoomMs: options.idleRoomMs,
    allowedOrigins: options.allowedOrigins,
    limits: options.limits,
    log,
    directory,
    roomIds: { first: start.roomIdFirst, step: workers },
    playerIds: { first: start.playerIdFirst, step: workers },
    createWorld:
      countdownTicks === undefined
        ? undefined
        : ({ race, seed, laps, carModel }) => new World({ race, seed, laps, carModel, countdownTicks }),
    onRoomTick: (_room, milliseconds) => {
      if (measuring) tickMs.push(milliseconds);
    },
  },
});
const multiplayer = server.multiplayer!;
directory.start(() => multiplayer.processState());

let closing = false;
const shutDown = () => {
  if (closing) return;
  closing = true;
  server.close(1001).then(
    () => process.exit(0),
    () => process.exit(1),
  );
};
/** Tests only: a busy wait after each handed socket, as a worker whose event loop lags. */
const lagOnConnectionMs = options.testLag?.slot === slot ? options.testLag.msPerConnection : 0;
// The IPC channel: the handed sockets, nothing else.
process.on('message', (message: ClusterMessage, handle: unknown) => {
  if (message.type !== 'connection') return;
  const socket = handle as Socket | undefined;
  if (!socket) return;
  // As if the socket had connected here: the HTTP server parses the head the primary read.
  server.http.emit('connection', socket);
  socket.emit('data', Buffer.from(message.head, 'base64'));
  socket.resume();
  if (lagOnConnectionMs > 0) {
    const until = performance.now() + lagOnConnectionMs;
    while (performance.now() < until) {
      // the lag: nothing else runs on this event loop meanwhile
    }
  }
});
// The directory's pipe: every other message of the primary.
const onDirectoryMessage = (message: ClusterMessage) => {
  switch (message.type) {
    case 'metrics':
      send({ type: 'metricsText', id: message.id, text: multiplayer.context.metrics.render() });
      return;
    case 'stats': {
      const { lobby, metrics } = multiplayer.context;
      const { loop } = multiplayer;
      const cpu = process.cpuUsage();
      const eventLoop = performance.eventLoopUtilization();
      send({
        type: 'statsReply',
        id: message.id,
        stats: {
          slot,
          pid: process.pid,
          rooms: lobby.all().map((room) => {
            const progress = loop.progress(room.id) ?? { ticks: 0, dropped: 0 };
            return {
              id: room.id,
              phase: room.phase(),
              ticks: progress.ticks,
              dropped: progress.dropped,
              owed: loop.owed(room.id) ?? 0,
            };
          }),
          cpuMicros: cpu.user + cpu.system,
          eventLoop: { idle: eventLoop.idle, active: eventLoop.active },
          bytesIn: metrics.bytesIn,
          bytesOut: metrics.bytesOut,
          rssBytes: process.memoryUsage().rss,
          tickMs,
        },
      });
      tickMs = [];
      measuring = message.measure;
      return;
    }
    case 'shutdown':
      shutDown();
      return;
    default:
      directory.receive(message);
  }
};
onChannelMessage = onDirectoryMessage;
for (const message of early.splice(0)) onDirectoryMessage(message);
// The primary decides when workers stop (Ctrl-C reaches the whole process group).
process.on('SIGINT', () => {});
process.on('SIGTERM', shutDown);
process.on('disconnect', shutDown);
channel.onClose(shutDown);
send({ type: 'ready' });
