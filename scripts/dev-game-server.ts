import { createGameServer, racesDir } from '@nvmc/server';
import type { Plugin } from 'vite';

/**
 * What `npm start`'s server answers besides the client itself: race files, the rooms' WebSockets,
 * health and metrics (Vite reads a key starting with ^ as a regular expression on the request's path).
 */
const gameServerPaths = ['^/races/', '^/(ws|nvmc|healthz|metrics)(\\?|$)'];

/**
 * `npm run dev`: our game server (the one `npm start` runs, with its rooms and bots) on a free port of
 * its own, and Vite's dev server passing it every request for the paths above, WebSockets included,
 * so a race loads and `?server=1` plays on it. Vite keeps the client's pages and modules (hot reload).
 * Only while serving: a build does not start a server. It lives here, in the workspace root, which
 * holds every package, because @nvmc/client does not depend on @nvmc/server (nor should it).
 */
export function gameServerForDev(clientDir: string): Plugin {
  let close: (() => Promise<void>) | null = null;
  return {
    name: 'nvmc-game-server',
    apply: 'serve',
    async config() {
      const server = await createGameServer({
        port: 0,
        host: '127.0.0.1',
        // Vite serves the client; the game server is asked only for the paths it proxies.
        clientDir,
        racesDir,
        multiplayer: { racesDir, openV1Room: true },
      });
      close = () => server.close();
      const target = `http://127.0.0.1:${server.port}`;
      return {
        server: {
          proxy: Object.fromEntries(gameServerPaths.map((path) => [path, { target, ws: true }])),
        },
      };
    },
    configureServer(devServer) {
      devServer.httpServer?.once('close', () => {
        void close?.();
      });
    },
  };
}
