import type { IncomingMessage } from 'node:http';

/**
 * Which web pages may open the WebSocket endpoints (browsers send the page's `Origin` with the
 * upgrade; other clients send none and are let through, as they can write any header anyway).
 * Allowed by default: the server's own origin (the `Origin` host equals the `Host` header) and
 * pages on localhost; `allowedOrigins` adds exact origins (`https://example.org`) or `*` for any.
 */
export function originAllowed(request: IncomingMessage, allowedOrigins: readonly string[] = []): boolean {
  const origin = request.headers.origin;
  if (origin === undefined) return true;
  if (allowedOrigins.includes('*') || allowedOrigins.includes(origin)) return true;
  let url: URL;
  try {
    url = new URL(origin);
  } catch {
    return false;
  }
  if (url.host === request.headers.host) return true;
  return url.hostname === 'localhost' || url.hostname === '127.0.0.1' || url.hostname === '[::1]';
}
