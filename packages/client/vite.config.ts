import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { glslWithoutComments } from './build/glsl-comments';

const clientRoot = fileURLToPath(new URL('.', import.meta.url));

// The browser client: bundled from TypeScript sources of @nvmc/client, @nvmc/scene and @nvmc/core.
// `npm run dev` adds our game server behind Vite's (scripts/vite-dev.config.ts).
export default defineConfig({
  root: clientRoot,
  publicDir: 'public',
  plugins: [glslWithoutComments()],
  base: './',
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
    // The race's textures stay files: inlined as base64 into the start chunk they would grow it by a third
    // again and come before the first frame's code; fetched, they load beside it.
    assetsInlineLimit: (file: string) => (file.endsWith('.png') ? false : undefined),
  },
  server: { port: 5173 },
});
