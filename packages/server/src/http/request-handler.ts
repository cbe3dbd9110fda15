import type { IncomingMessage, ServerResponse } from 'node:http';

/**
 * A request handler that answers true when it handled the request. Its own file: the game server
 * chains them and the multiplayer part provides one (metrics), and neither should import the other for it.
 */
export type RequestHandler = (
  request: IncomingMessage,
  response: ServerResponse,
) => Promise<boolean> | boolean;
