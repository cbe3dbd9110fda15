import type { Multiplayer } from '../../src/multiplayer';
import type { V2TestClient } from './v2-test-client';

/**
 * Simulated time for server tests: the room loop is stopped and the test runs the rooms' ticks
 * itself, each step as one pass of the loop does it (every room's tick, then every room's flush),
 * yielding to I/O after each so sockets carry what was sent. Counts are then per simulated second
 * (60 ticks), the same on an idle laptop and a loaded CI machine; the loop's own timing is tested
 * with an injected clock in room-loop.test.ts.
 */
export class ManualTicks {
  /** Ticks run so far. */
  ran = 0;

  constructor(private readonly multiplayer: Multiplayer) {
    multiplayer.loop.stop();
  }

  /** Runs `count` ticks of every open room. */
  async run(count: number): Promise<void> {
    for (let i = 0; i < count; i++) {
      const rooms = this.multiplayer.context.lobby.all();
      for (const room of rooms) room.tick();
      for (const room of rooms) room.flush();
      this.ran++;
      await yieldToIo();
    }
  }

  /**
   * Runs ticks until `promise` settles and returns its value; more than `maxTicks` ticks is a
   * failure (a hang guard counted in simulated time, not on the wall clock).
   */
  async until<T>(promise: Promise<T>, maxTicks: number, what = 'the awaited message'): Promise<T> {
    let settled = false;
    const watched = promise.finally(() => {
      settled = true;
    });
    watched.catch(() => {});
    // Let messages already in flight arrive before the first tick.
    for (let i = 0; i < 3 && !settled; i++) await yieldToIo();
    let ticks = 0;
    while (!settled) {
      if (ticks >= maxTicks) throw new Error(`${what} did not come within ${maxTicks} ticks`);
      await this.run(1);
      ticks++;
    }
    return watched;
  }
}

/** One turn of the event loop, so that socket reads and writes pending now are done. */
export function yieldToIo(): Promise<void> {
  return new Promise((done) => setImmediate(done));
}

let nextPing = 1;

/**
 * A ping answered: the server has handled everything the client sent before it (one socket keeps
 * its order), so inputs sent earlier are queued in the room before the test runs the next tick.
 */
export async function roundTrip(client: V2TestClient): Promise<void> {
  const clientTime = nextPing++;
  client.send({ type: 'ping', clientTime });
  await client.next('pong', (pong) => pong.clientTime === clientTime);
}

/**
 * Waits, running no ticks, until `condition` holds (what sockets still carry has arrived). The
 * wall clock bounds only a hang, generously.
 */
export async function settle(condition: () => boolean, what: string, hangMs = 20_000): Promise<void> {
  const deadline = Date.now() + hangMs;
  while (!condition()) {
    if (Date.now() > deadline) throw new Error(`${what}: still not so after ${hangMs} ms`);
    await new Promise((done) => setTimeout(done, 1));
  }
}
