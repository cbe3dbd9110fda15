import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { RemoteSession, type SocketLike } from '../../packages/client/src/session/remote-session';
import { startTestCluster, type TestCluster } from '../../packages/server/test/helpers/test-cluster';

// The client's RemoteSession against `nvmc start --workers 2`: a room of the other worker is reached
// through the server's redirect, with the reconnection token.
let cluster: TestCluster;
let wsUrl: string;

beforeAll(async () => {
  cluster = await startTestCluster({ server: { countdownTicks: 30 } });
  wsUrl = cluster.wsUrl;
}, 60_000);

afterAll(async () => {
  await cluster?.close();
});

describe('remote session and a redirect', () => {
  it("follows the server's redirect to the worker of the room it asked for and drives there", async () => {
    const opened: string[] = [];
    const createSocket = (url: string) => {
      opened.push(url);
      return new WebSocket(url) as unknown as SocketLike;
    };
    const first = await RemoteSession.connect({ url: `${wsUrl}?worker=1`, name: 'Ann', createSocket });
    try {
      opened.length = 0;
      const second = await RemoteSession.connect({
        url: `${wsUrl}?worker=2`,
        name: 'Bob',
        roomId: first.roomId,
        createSocket,
      });
      try {
        expect(second.roomId).toBe(first.roomId);
        expect(second.playerCarId).not.toBe(first.playerCarId);
        // One socket to worker 2, then the one the redirect named.
        expect(opened).toEqual([`${wsUrl}?worker=2`, `${wsUrl}?worker=1`]);
      } finally {
        second.dispose();
      }
    } finally {
      first.dispose();
    }
  }, 60_000);
});
