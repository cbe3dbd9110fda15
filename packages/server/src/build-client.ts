import { existsSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { clientDist, clientRoot, repoRoot } from './paths';

/**
 * What the browser client is built from: a change to any file in these (relative to the repository)
 * makes the build in `packages/client/dist/` out of date.
 */
export const clientSourcePaths = [
  'packages/client/index.html',
  'packages/client/vite.config.ts',
  'packages/client/src',
  'packages/client/public',
  'packages/scene/src',
  'packages/core/src',
  // The built-in car (assets/cars/nvmc-car.glb and the pack the client reads, nvmc-car.carpack) is a file of the build.
  'assets/cars',
];

/** The newest file under `paths` (files or folders; missing ones are skipped), or null when none. */
function newestFile(paths: readonly string[]): { path: string; mtimeMs: number } | null {
  let newest: { path: string; mtimeMs: number } | null = null;
  const visit = (path: string) => {
    if (!existsSync(path)) return;
    const stat = statSync(path);
    if (stat.isDirectory()) {
      for (const entry of readdirSync(path)) visit(join(path, entry));
    } else if (!newest || stat.mtimeMs > newest.mtimeMs) {
      newest = { path, mtimeMs: stat.mtimeMs };
    }
  };
  for (const path of paths) visit(path);
  return newest;
}

/**
 * Why the build in `dist` must be made again, or null when it is up to date: there is none, or a
 * source file (under `sources`) was changed after it (its `index.html`, written last, dates it).
 */
export function clientBuildOutdated(dist: string, sources: readonly string[]): string | null {
  const built = join(dist, 'index.html');
  if (!existsSync(built)) return `no build in ${dist}`;
  const newest = newestFile(sources);
  if (newest && newest.mtimeMs > statSync(built).mtimeMs)
    return `${relative(repoRoot, newest.path) || newest.path} changed since the last build`;
  return null;
}

/**
 * Builds the browser client with Vite when `packages/client/dist/` is missing or older than a client
 * source (`clientSourcePaths`), or always with `force` (`nvmc start --rebuild`).
 */
export async function ensureClientBuilt(options: { force?: boolean; log?: (line: string) => void } = {}) {
  const { force = false, log = () => {} } = options;
  const reason = force
    ? '--rebuild'
    : clientBuildOutdated(
        clientDist,
        clientSourcePaths.map((path) => join(repoRoot, path)),
      );
  if (reason === null) return clientDist;
  log(`building the client (vite): ${reason}…`);
  const { build } = await import('vite');
  // Quiet: `nvmc start` prints the one line with the address; the bundler's errors still show (it throws).
  await build({ configFile: join(clientRoot, 'vite.config.ts'), logLevel: 'error' });
  return clientDist;
}
