/**
 * `npm run bench:bundle`: the size of what the browser downloads (issue 11, item 9). Builds the client
 * into a temporary folder and prints one JSON line:
 *
 *   {"bench":"bundle","startChunkGzipBytes":…,"startChunkBytes":…,"totalGzipBytes":…,"totalBytes":…,"chunks":…}
 *
 * The start chunk is what `index.html` loads before the client runs: its entry script, every chunk
 * that script imports statically (Vite lists them as `modulepreload` links) and its style sheets.
 * Chunks loaded with `import()` (the GL self-test) count only in the total. Sizes are gzip level 9 of
 * each file, as a server compressing on the fly would send them.
 */
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const outDir = mkdtempSync(join(tmpdir(), 'nvmc-bench-bundle-'));
try {
  const { build } = await import('vite');
  await build({
    configFile: fileURLToPath(new URL('../packages/client/vite.config.ts', import.meta.url)),
    logLevel: 'error',
    build: { outDir, emptyOutDir: true, sourcemap: false },
  });
  const html = readFileSync(join(outDir, 'index.html'), 'utf8');
  const started = [...html.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.(?:js|css))"/g)].map((m) => m[1]);
  const assets = readdirSync(join(outDir, 'assets')).map((name) => `assets/${name}`);
  const size = (file: string) => {
    const bytes = readFileSync(join(outDir, file));
    return { bytes: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length };
  };
  const sum = (files: string[]) =>
    files
      .map(size)
      .reduce((a, b) => ({ bytes: a.bytes + b.bytes, gzip: a.gzip + b.gzip }), { bytes: 0, gzip: 0 });
  const start = sum(started);
  const total = sum(assets);
  console.log(
    JSON.stringify({
      bench: 'bundle',
      startChunkGzipBytes: start.gzip,
      startChunkBytes: start.bytes,
      totalGzipBytes: total.gzip,
      totalBytes: total.bytes,
      chunks: assets.length,
    }),
  );
} finally {
  rmSync(outDir, { recursive: true, force: true });
}
