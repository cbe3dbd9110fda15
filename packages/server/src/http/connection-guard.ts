import type { Server } from 'node:http';
import { Server as HttpsServer } from 'node:https';
import type { Socket } from 'node:net';
import type { ServerLimits } from '../limits';
import type { Logger } from '../log';

/**
 * Limits on the HTTP server's TCP connections, so idle or hoarded sockets cannot exhaust the
 * process's file descriptors: at most `maxHttpConnections` at once (Node closes the rest), at most
 * `maxConnectionsPerAddress` from one address (the rest are answered 429 and closed), a connection
 * that sends no complete request (or upgrade) within `firstRequestTimeoutMs` is destroyed, and
 * keep-alive ends after `keepAliveTimeoutMs` idle or `maxRequestsPerSocket` requests.
 */
export function guardConnections(http: Server, limits: ServerLimits, log: Logger): void {
  http.maxConnections = limits.maxHttpConnections;
  http.keepAliveTimeout = limits.keepAliveTimeoutMs;
  http.headersTimeout = limits.firstRequestTimeoutMs;
  http.requestTimeout = Math.max(limits.firstRequestTimeoutMs, 30_000);
  http.maxRequestsPerSocket = limits.maxRequestsPerSocket;
  const perAddress = new Map<string, number>();
  const waitingForRequest = new WeakMap<Socket, ReturnType<typeof setTimeout>>();
  const requestArrived = (socket: Socket) => {
    const timer = waitingForRequest.get(socket);
    if (timer === undefined) return;
    clearTimeout(timer);
    waitingForRequest.delete(socket);
  };

  // Over TLS the requests come on the TLS socket, not the TCP one 'connection' gives: the
  // first-request timer goes on that (the handshake has its own timeout, `handshakeTimeout`).
  const tls = http instanceof HttpsServer;
  const startTimer = (socket: Socket) => {
    const timer = setTimeout(() => {
      waitingForRequest.delete(socket);
      socket.destroy();
    }, limits.firstRequestTimeoutMs);
    timer.unref();
    waitingForRequest.set(socket, timer);
    socket.once('close', () => requestArrived(socket));
  };
  if (tls) http.on('secureConnection', startTimer);

  http.on('connection', (socket: Socket) => {
    socket.on('error', () => {}); // a reset is the peer's business; Node's own handling still runs
    const address = socket.remoteAddress ?? '';
    const count = perAddress.get(address) ?? 0;
    if (count >= limits.maxConnectionsPerAddress) {
      log.warn('http.address_limit', { address, connections: count });
      socket.end('HTTP/1.1 429 Too Many Requests\r\nconnection: close\r\ncontent-length: 0\r\n\r\n');
      socket.destroySoon();
      return;
    }
    perAddress.set(address, count + 1);
    socket.once('close', () => {
      const left = (perAddress.get(address) ?? 1) - 1;
      if (left > 0) perAddress.set(address, left);
      else perAddress.delete(address);
    });
    if (!tls) startTimer(socket);
  });
  http.on('request', (request) => requestArrived(request.socket));
  http.on('upgrade', (request) => requestArrived(request.socket));
}
