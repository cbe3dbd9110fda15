import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { requestPath } from './request-path';

const contentTypes: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.wasm': 'application/wasm',
};

/**
 * Serves files below `root` for GET/HEAD requests whose path starts with `prefix`.
 * Resolves to false when the request is not for this root, so handlers can be chained.
 * Paths are normalised and must stay inside `root` (no `..` escapes).
 */
export function staticFiles(options: {
  root: string;
  prefix?: string;
  index?: string;
  cache?: string;
  /** Serve `*.map` files (source maps hold the full sources: off unless asked for). */
  sourceMaps?: boolean;
}) {
  const root = resolve(options.root);
  const prefix = options.prefix ?? '/';
  const index = options.index ?? 'index.html';
  const cache = options.cache ?? 'no-cache';
  return async function serve(request: IncomingMessage, response: ServerResponse): Promise<boolean> {
    if (request.method !== 'GET' && request.method !== 'HEAD') return false;
    const pathname = requestPath(request.url);
    if (pathname === undefined || !pathname.startsWith(prefix)) return false;
    let relative: string;
    try {
      relative = decodeURIComponent(pathname.slice(prefix.length));
    } catch {
      return false;
    }
    if (relative.includes('\0')) return false;
    if (!options.sourceMaps && relative.toLowerCase().endsWith('.map')) return false;
    let path = normalize(join(root, relative));
    if (path !== root && !path.startsWith(root + sep)) return false;
    let info = await stat(path).catch(() => undefined);
    if (info?.isDirectory()) {
      path = join(path, index);
      info = await stat(path).catch(() => undefined);
    }
    if (!info?.isFile()) return false;
    response.writeHead(200, {
      'content-type': contentTypes[extname(path).toLowerCase()] ?? 'application/octet-stream',
      'content-length': info.size,
      'cache-control': cache,
      'x-content-type-options': 'nosniff',
    });
    if (request.method === 'HEAD') {
      response.end();
      return true;
    }
    await new Promise<void>((done) => {
      const stream = createReadStream(path);
      stream.on('error', () => {
        response.destroy();
        done();
      });
      stream.on('end', done);
      stream.pipe(response);
    });
    return true;
  };
}
