import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { joinAnswer } from './helpers/follow-redirect';
import { startTestCluster, type TestCluster } from './helpers/test-cluster';
import { V2TestClient } from './helpers/v2-test-client';

/**
 * A worker whose event loop lags must not hold back the room directory's answers. Node sends
 * nothing more on a worker's IPC channel until the worker has acknowledged the last socket handed
 * to it, so answers sent on that channel wait behind every socket still queued for it. Worker 1
 * here busy-waits after each handed socket (a test-only hook: a worker under a connection storm on
 * an overloaded machine). The test counts, not times: how many sockets of the storm worker 1 had
 * taken when each player's quick-join answer came. With the answers on the IPC channel, worker 1's
 * came only after the whole storm (STORM of STORM); on their own pipe, within a few sockets.
 */
const STORM = 16;
const LAG_MS = 250;

describe('a lagging worker and the directory channel', () => {
  let cluster: TestCluster;
  let ws: string;
  const clients: V2TestClient[] = [];
  const storm: WebSocket[] = [];

  beforeAll(async () => {
    cluster = await startTestCluster({
      server: { openV1Room: false, testLag: { slot: 1, msPerConnection: LAG_MS } },
    });
    ws = cluster.wsUrl;
  }, 60_000);
  afterAll(async () => {
    for (const client of clients) client.close();
    for (const socket of storm) socket.terminate();
    await cluster?.close();
  });

  it('answers quick-joins on both workers while sockets still queue for the lagging one', async () => {
    const one = (await V2TestClient.hello(`${ws}?worker=1`, 'On one')).client;
    const two = (await V2TestClient.hello(`${ws}?worker=2`, 'On two')).client;
    clients.push(one, two);

    // The storm: STORM connections for worker 1 at once; each costs it LAG_MS once handed over.
    let opened = 0;
    let firstOpened!: () => void;
    const first = new Promise<void>((resolve) => {
      firstOpened = resolve;
    });
    for (let i = 0; i < STORM; i++) {
      const socket = new WebSocket(`${ws}?worker=1`);
      socket.on('error', () => {});
      socket.once('open', () => {
        opened++;
        firstOpened();
      });
      storm.push(socket);
    }
    // Worker 1 is taking the storm's first socket; the primary holds the others for it.
    await first;
    const openedAt = { one: -1, two: -1 };
    // The answer (joined, or redirect to the other worker's room) comes after the directory's.
    const answers = Promise.all([
      joinAnswer(one, 30_000).then((answer) => {
        expect(answer.type).not.toBe('error');
        openedAt.one = opened;
      }),
      joinAnswer(two, 30_000).then((answer) => {
        expect(answer.type).not.toBe('error');
        openedAt.two = opened;
      }),
    ]);
    one.send({ type: 'joinRoom', roomId: 0, spectate: false });
    two.send({ type: 'joinRoom', roomId: 0, spectate: false });
    await answers;
    // Worker 2 never waited for worker 1; worker 1's answer came within a few of its queued sockets
    // (1–3 on a quiet machine, up to 6 under a load average of 30: this test process and the
    // primary wait for a core too, while worker 1 goes on taking sockets).
    expect(openedAt.two, 'storm sockets open before worker 2 answered').toBeLessThanOrEqual(STORM / 2);
    expect(openedAt.one, 'storm sockets open before worker 1 answered').toBeLessThanOrEqual(STORM / 2);
    // The storm itself is served in full.
    await new Promise<void>((resolve) => {
      const check = setInterval(() => {
        if (opened === STORM) {
          clearInterval(check);
          resolve();
        }
      }, 50);
    });
    expect(opened).toBe(STORM);
  }, 60_000);
});
