// @nvmc/server: HTTP (static client, health, metrics) and the WebSocket rooms (/ws v2, /nvmc v1).
export { BotClient, type BotClientOptions, BotClientShared, type BotClientStats } from './bots/bot-client';
export { ensureClientBuilt } from './build-client';
export { type Cluster, type ClusterOptions, defaultWorkerCount, startCluster } from './cluster/primary';
export type { WorkerStats } from './cluster/worker-directory';
export { RedisDirectory, type RedisDirectoryOptions } from './directory/redis-directory';
export type { RoomDirectory } from './directory/room-directory';
export { v1StateFrame } from './endpoints/v1-endpoint';
export { createGameServer, type GameServer, type GameServerOptions } from './game-server';
export type { RequestHandler } from './http/request-handler';
export { staticFiles } from './http/static-files';
export { defaultLimits, defaultRates, type ServerLimits, type ServerRates } from './limits';
export { createLogger, type Logger, silentLogger } from './log';
export { attachMultiplayer, type Multiplayer, type MultiplayerOptions } from './multiplayer';
export { clientDist, racesDir, repoRoot } from './paths';
export { type LoadedRace, loadRaceText } from './rooms/lobby';
export { closeOnSignals } from './shutdown';
