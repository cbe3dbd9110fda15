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

/** Room ticks per second of server time between two pongs `spanMs` apart (the room loop's rate). */
export async function ticksPerServerSecond(client: V2TestClient, spanMs: number): Promise<number> {
  client.send({ type: 'ping', clientTime: 1 });
  const first = await client.nextNew('pong');
  await new Promise((resolve) => setTimeout(resolve, spanMs));
  client.send({ type: 'ping', clientTime: 2 });
  const second = await client.nextNew('pong');
  return ((second.serverTick - first.serverTick) * 1000) / (second.serverTime - first.serverTime);
}
