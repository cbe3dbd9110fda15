// One node of the two-node Redis tests, in its own process (so a test can kill it): the game
// server with a Redis room directory, as `nvmc start --redis URL --public-url URL` runs it.
// Environment: NVMC_REDIS, NVMC_PORT, NVMC_TTL_MS. Prints `node N ready` when it serves.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { RedisDirectory } from '../../src/directory/redis-directory';
import { createGameServer } from '../../src/game-server';
import { silentLogger } from '../../src/log';
import { racesDir } from '../../src/paths';
import { quickStartWorld } from './test-server';

const port = Number(process.env.NVMC_PORT);
const directory = await RedisDirectory.connect({
  url: process.env.NVMC_REDIS ?? '',
  publicUrl: `ws://127.0.0.1:${port}/ws`,
  ttlMs: Number(process.env.NVMC_TTL_MS ?? 10_000),
  log: silentLogger,
});
const server = await createGameServer({
  port,
  host: '127.0.0.1',
  clientDir: mkdtempSync(join(tmpdir(), 'nvmc-client-')),
  multiplayer: {
    racesDir,
    log: silentLogger,
    createWorld: quickStartWorld,
    directory,
    roomIds: directory.ids,
    playerIds: directory.ids,
  },
});
const multiplayer = server.multiplayer!;
directory.start(() => multiplayer.processState());
process.on('SIGTERM', () => server.close().then(() => process.exit(0)));
console.log(`node ${directory.node} ready`);
