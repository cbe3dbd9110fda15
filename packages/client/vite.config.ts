import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const clientRoot = fileURLToPath(new URL('.', import.meta.url));

/**
 * What `npm start`'s server answers besides the client itself: race files, the rooms' WebSockets,
 * health and metrics (Vite reads a key starting with ^ as a regular expression on the request's path).
 */
const gameServerPaths = ['^/races/', '^/(ws|nvmc|healthz|metrics)(\\?|$)'];

/**
 * `npm run dev`: our game server (the one `npm start` runs, with its rooms and bots) on a free port of
 * its own, and Vite's dev server passing it every request for the paths above, WebSockets included,
 * so a race loads and `?server=1` plays on it. Vite keeps the client's pages and modules (hot reload).
 * Only while serving: a build does not start a server. The client package does not depend on
 * @nvmc/server: this dev-only import resolves through the workspace root, which runs `npm run dev`.
 */
function gameServerForDev(): Plugin {
  let close: (() => Promise<void>) | null = null;
  return {
    name: 'nvmc-game-server',
    apply: 'serve',
    async config() {
      const { createGameServer, racesDir } = await import('@nvmc/server');
      const server = await createGameServer({
        port: 0,
        host: '127.0.0.1',
        // Vite serves the client; the game server is asked only for the paths it proxies.
        clientDir: clientRoot,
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

// The browser client: bundled from TypeScript sources of @nvmc/client, @nvmc/scene and @nvmc/core.
export default defineConfig({
  root: clientRoot,
  publicDir: 'public',
  base: './',
  plugins: [gameServerForDev()],
  define: {
    // A repository viewer's address (ending in /) the chapter card links the source files to;
    // empty: the card shows the paths. E.g. NVMC_SOURCE_URL=https://example.org/nvmc/blob/main/
    __NVMC_SOURCE_URL__: JSON.stringify(process.env.NVMC_SOURCE_URL ?? ''),
  },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    sourcemap: true,
  },
  server: { port: 5173 },
});
