import type { ServerLimits } from '../limits';

/** What the primary process tells a worker it starts (JSON in the `NVMC_WORKER` environment variable). */
export interface WorkerServerOptions {
  clientDir: string;
  racesDir: string;
  /** The book clients' race, as `nvmc start --v1-race` read it (worker 1 opens the "Book race"). */
  v1Race?: { raceId: string; text: string };
  bots: number;
  snapshotHz: number;
  allowedOrigins?: string[];
  limits?: Partial<ServerLimits>;
  sourceMaps: boolean;
  /** Drop the workers' logs (tests). */
  quiet?: boolean;
  /** How long an empty room stays open (ms; default 60 s). */
  idleRoomMs?: number;
  /** Open the book clients' "Book race" on worker 1 at start (default true, as `nvmc start`). */
  openV1Room?: boolean;
  /** The races' countdown in ticks (benchmarks and tests shorten it; default the World's). */
  countdownTicks?: number;
  /**
   * Tests only: worker `slot` busy-waits `msPerConnection` after each socket handed to it, as a
   * worker whose event loop lags under a connection storm on an overloaded machine.
   */
  testLag?: { slot: number; msPerConnection: number };
}

export interface WorkerStart {
  /** 1…workers. */
  slot: number;
  workers: number;
  /** The first room and player ids of this worker's series (step: `workers`). */
  roomIdFirst: number;
  playerIdFirst: number;
  server: WorkerServerOptions;
}

export const workerEnvironmentKey = 'NVMC_WORKER';
