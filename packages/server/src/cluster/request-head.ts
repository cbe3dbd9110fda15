/**
 * What the primary process reads of a new connection before handing it to a worker: the request
 * line of the HTTP head (`GET /ws?worker=2 HTTP/1.1`), which says where it goes.
 */

/** The most bytes of a head the primary waits for (a longer head is refused). */
export const maxHeadBytes = 16 * 1024;

/** Where a connection goes, from its request line. */
export type Route = { kind: 'worker'; slot: number } | { kind: 'any' } | { kind: 'primary' };

/**
 * `/ws?worker=N` goes to worker N (a redirect named it); the book's v1 endpoints (`/nvmc`, `/`)
 * to worker 1, which holds the "Book race" room; `/metrics` and `/healthz` to the primary, which
 * answers for every worker; anything else to any worker.
 */
export function routeOf(requestLine: string, workers: number): Route {
  const target = requestLine.split(' ')[1] ?? '';
  const queryAt = target.indexOf('?');
  const path = queryAt < 0 ? target : target.slice(0, queryAt);
  if (path === '/metrics' || path === '/healthz') return { kind: 'primary' };
  if (path === '/nvmc' || path === '/') return { kind: 'worker', slot: 1 };
  if (path === '/ws' && queryAt >= 0) {
    const named = /(?:^|&)worker=(\d{1,4})(?:&|$)/.exec(target.slice(queryAt + 1));
    const slot = named ? Number(named[1]) : 0;
    if (slot >= 1 && slot <= workers) return { kind: 'worker', slot };
  }
  return { kind: 'any' };
}

/** The redirect address of a worker: the same host and port, the slot in the query. */
export function workerUrl(slot: number): string {
  return `/ws?worker=${slot}`;
}
