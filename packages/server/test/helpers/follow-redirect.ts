import type { ServerMessage } from '@nvmc/core';
import { V2TestClient } from './v2-test-client';

type Redirect = Extract<ServerMessage, { type: 'redirect' }>;

/**
 * Does what the client does with a `redirect`: closes its socket, opens one at the address (resolved
 * against the one it had) and says hello there with its reconnection token.
 */
export async function followRedirect(
  client: V2TestClient,
  redirect: Redirect,
  from: string,
  token: Uint8Array,
  name = 'Tester',
) {
  client.close();
  return V2TestClient.hello(new URL(redirect.url, from).href, name, token);
}

/** The first of `joined`, `redirect` or `error` after a join request. */
export function joinAnswer(client: V2TestClient, timeoutMs = 8000) {
  return new Promise<Extract<ServerMessage, { type: 'joined' | 'redirect' | 'error' }>>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('no answer to the join')), timeoutMs);
    const done = (message: Extract<ServerMessage, { type: 'joined' | 'redirect' | 'error' }>) => {
      clearTimeout(timer);
      resolve(message);
    };
    client.nextNew('joined', () => true, timeoutMs).then(done, () => {});
    client.nextNew('redirect', () => true, timeoutMs).then(done, () => {});
    client.nextNew('error', () => true, timeoutMs).then(done, () => {});
  });
}

/**
 * The room loop's rate: room ticks per second of server time, between pongs `windowMs` apart, in
 * `windows` windows that overlap by half (pongs every windowMs / 2). The loop drops ticks when its
 * process waits longer than its catch-up allows (rooms/room-loop.ts: the game slows for a moment),
 * which a loaded machine makes happen now and then; a window without such a wait shows the rate the
 * loop keeps, and a loop that runs slow or fast does so in every window.
 */
export async function ticksPerServerSecond(
  client: V2TestClient,
  { windowMs, windows }: { windowMs: number; windows: number },
): Promise<number[]> {
  const pongs: { serverTick: number; serverTime: number }[] = [];
  for (let k = 0; k < windows + 2; k++) {
    if (k > 0) await new Promise((resolve) => setTimeout(resolve, windowMs / 2));
    client.send({ type: 'ping', clientTime: k + 1 });
    pongs.push(await client.nextNew('pong'));
  }
  return Array.from({ length: windows }, (_, i) => {
    const [first, second] = [pongs[i], pongs[i + 2]];
    return ((second.serverTick - first.serverTick) * 1000) / (second.serverTime - first.serverTime);
  });
}
