import type { GameServer } from './game-server';

/**
 * SIGTERM (and SIGINT) close a running server cleanly: every room closes, every WebSocket gets close
 * code 1001 ("going away"), the port is released, then `exit(0)`. A second signal while closing
 * exits at once with 1. Returns a function that removes the handlers.
 */
export function closeOnSignals(
  server: Pick<GameServer, 'close'>,
  {
    signals = ['SIGTERM', 'SIGINT'],
    exit = (code: number) => process.exit(code),
    log = (line: string) => console.log(line),
  }: {
    signals?: NodeJS.Signals[];
    exit?: (code: number) => void;
    log?: (line: string) => void;
  } = {},
): () => void {
  let closing = false;
  const onSignal = (signal: NodeJS.Signals) => {
    if (closing) {
      exit(1);
      return;
    }
    closing = true;
    log(`${signal}: closing rooms and sockets`);
    server.close(1001).then(
      () => exit(0),
      (error: Error) => {
        log(`${signal}: close failed: ${error.message}`);
        exit(1);
      },
    );
  };
  for (const signal of signals) process.on(signal, onSignal);
  return () => {
    for (const signal of signals) process.off(signal, onSignal);
  };
}
