import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { type Cluster, type ClusterOptions, startCluster } from '../../src/cluster/primary';
import type { WorkerServerOptions } from '../../src/cluster/worker-start';
import { silentLogger } from '../../src/log';
import { racesDir } from '../../src/paths';

/** A started cluster and its protocol v2 address (`?worker=N` picks the worker). */
export type TestCluster = Cluster & { wsUrl: string };

/**
 * `nvmc start --workers 2` as the cluster tests start it: two workers on a free port, the
 * repository's races, no client files, no bots, quiet. `server` adds or overrides the workers'
 * options (a shorter countdown, a lagging worker), `restartDelayMs` the wait before a dead worker
 * is started again.
 */
export async function startTestCluster(
  options: { server?: Partial<WorkerServerOptions>; restartDelayMs?: ClusterOptions['restartDelayMs'] } = {},
): Promise<TestCluster> {
  const cluster = await startCluster({
    workers: 2,
    port: 0,
    log: silentLogger,
    restartDelayMs: options.restartDelayMs,
    server: {
      clientDir: mkdtempSync(join(tmpdir(), 'nvmc-client-')),
      racesDir,
      bots: 0,
      snapshotHz: 20,
      sourceMaps: false,
      quiet: true,
      ...options.server,
    },
  });
  return Object.assign(cluster, { wsUrl: `ws://127.0.0.1:${cluster.port}/ws` });
}
