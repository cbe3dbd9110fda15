import { createServer, type IncomingMessage, type Server, type ServerResponse } from 'node:http';
import { createServer as createHttpsServer } from 'node:https';
import type { AddressInfo } from 'node:net';
import { guardConnections } from './http/connection-guard';
import type { RequestHandler } from './http/request-handler';
import { requestPath } from './http/request-path';
import { staticFiles } from './http/static-files';
import { defaultLimits } from './limits';
import { createLogger } from './log';
import { attachMultiplayer, type Multiplayer, type MultiplayerOptions } from './multiplayer';

export interface GameServerOptions {
  /** TCP port; 0 picks a free one. */
  port?: number;
  host?: string;
  /** The built client (Vite's output). */
  clientDir: string;
  /** The folder of race files served under /races/. */
  racesDir?: string;
  /** Extra handlers tried before the static files. */
  handlers?: RequestHandler[];
  /** Rooms and the WebSocket endpoints /ws (v2), /nvmc and / (v1) on the same port; omitted: HTTP only. */
  multiplayer?: MultiplayerOptions;
  /**
   * PEM certificate chain and private key: the server speaks HTTPS and `wss://` (Node's https
   * server), so reconnection tokens never travel in clear. Omitted: plain HTTP (put a TLS reverse
   * proxy in front, README "Deploying behind TLS").
   */
  tls?: { cert: string | Buffer; key: string | Buffer };
  /**
   * Serve `/metrics` on this other address (e.g. loopback, for a local Prometheus) instead of the
   * public port. Omitted: `/metrics` is on the game's port.
   */
  metricsAddress?: { port: number; host?: string };
  /** Serve the client's source maps (`*.map`); off by default, as they hold the full sources. */
  sourceMaps?: boolean;
  /**
   * False: take no port; connections come in through `http.emit('connection', socket)` (a worker
   * process of `nvmc start --workers`, handed its sockets by the primary). Default true.
   */
  listen?: boolean;
}

export interface GameServer {
  /** The http://host:port/ address players open. */
  url: string;
  port: number;
  http: Server;
  /** The rooms and endpoints, when the server was created with `multiplayer`. */
  multiplayer?: Multiplayer;
  /** The http://host:port/metrics address when `/metrics` is served on its own address. */
  metricsUrl?: string;
  /** Closes rooms and sockets (WebSocket close `code`, 1001 "going away" by default), then the port. */
  close(code?: number): Promise<void>;
}

/** One HTTP server on one port: health check, race files and the built client. */
export async function createGameServer({
  port = 8080,
  host = '127.0.0.1',
  clientDir,
  racesDir,
  handlers = [],
  multiplayer: multiplayerOptions,
  tls,
  metricsAddress,
  sourceMaps = false,
  listen: takePort = true,
}: GameServerOptions): Promise<GameServer> {
  const startedAt = Date.now();
  let multiplayer: Multiplayer | undefined;
  const metricsHandler: RequestHandler = (request, response) =>
    multiplayer ? multiplayer.metricsHandler(request, response) : false;
  const chain: RequestHandler[] = [
    ...(metricsAddress ? [] : [metricsHandler]),
    (request, response) => {
      if (requestPath(request.url) !== '/healthz') return false;
      response.writeHead(200, { 'content-type': 'application/json' });
      response.end(
        JSON.stringify({
          ok: true,
          uptimeSeconds: Math.round((Date.now() - startedAt) / 1000),
          ...(multiplayer
            ? { rooms: multiplayer.context.lobby.size, clients: multiplayer.connectionCount }
            : {}),
        }),
      );
      return true;
    },
    ...handlers,
    ...(racesDir ? [staticFiles({ root: racesDir, prefix: '/races/' })] : []),
    staticFiles({ root: clientDir, prefix: '/', sourceMaps }),
  ];

  const serve = async (request: IncomingMessage, response: ServerResponse) => {
    try {
      for (const handle of chain) if (await handle(request, response)) return;
      response.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' });
      response.end(`not found: ${request.url}\n`);
    } catch (error) {
      if (!response.headersSent) response.writeHead(500, { 'content-type': 'text/plain; charset=utf-8' });
      response.end(`server error: ${(error as Error).message}\n`);
    }
  };
  const limits = { ...defaultLimits, ...multiplayerOptions?.limits };
  const http: Server = tls
    ? createHttpsServer(
        { cert: tls.cert, key: tls.key, handshakeTimeout: limits.firstRequestTimeoutMs },
        serve,
      )
    : createServer(serve);
  guardConnections(http, limits, multiplayerOptions?.log ?? createLogger());

  // Rooms first (bad options throw before the port is taken), then the port (a failure closes the rooms).
  if (multiplayerOptions) multiplayer = attachMultiplayer(http, multiplayerOptions);
  // The connection guard listens to 'upgrade', which stops Node from closing upgrades itself; with
  // no WebSocket endpoints, do what Node would.
  else http.on('upgrade', (_request, socket) => socket.destroy());
  let metricsServer: Server | undefined;
  try {
    if (takePort) await listen(http, port, host);
    if (metricsAddress) {
      metricsServer = createServer(async (request, response) => {
        try {
          if (await metricsHandler(request, response)) return;
          response.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' });
          response.end('only /metrics here\n');
        } catch {
          if (!response.headersSent) response.writeHead(500);
          response.end();
        }
      });
      await listen(metricsServer, metricsAddress.port, metricsAddress.host ?? '127.0.0.1');
    }
  } catch (error) {
    multiplayer?.close();
    if (http.listening) http.close();
    throw error;
  }
  const actualPort = takePort ? (http.address() as AddressInfo).port : 0;
  const shownHost =
    host === '0.0.0.0' || host === '::' ? 'localhost' : host === '127.0.0.1' ? 'localhost' : host;
  const metricsInfo = metricsServer?.address() as AddressInfo | undefined;
  return {
    url: `${tls ? 'https' : 'http'}://${shownHost}:${actualPort}/`,
    port: actualPort,
    http,
    multiplayer,
    metricsUrl: metricsInfo
      ? `http://${metricsAddress?.host ?? '127.0.0.1'}:${metricsInfo.port}/metrics`
      : undefined,
    close: async (code = 1001) => {
      if (multiplayer) {
        multiplayer.close(code);
        // Let the close frames go out before the sockets are cut.
        await new Promise((done) => setTimeout(done, 50));
        multiplayer.terminate();
      }
      await new Promise<void>((closed) => {
        if (!http.listening) {
          http.closeAllConnections();
          closed();
          return;
        }
        http.close(() => closed());
        http.closeAllConnections();
      });
      if (metricsServer) {
        const server = metricsServer;
        await new Promise<void>((closed) => {
          server.close(() => closed());
          server.closeAllConnections();
        });
      }
    },
  };
}

function listen(server: Server, port: number, host: string): Promise<void> {
  return new Promise<void>((listening, failed) => {
    server.once('error', failed);
    server.listen(port, host, () => {
      server.off('error', failed);
      listening();
    });
  });
}
