import { fileURLToPath } from 'node:url';
import { createGameServer, racesDir } from '@nvmc/server';
import type { TestProject } from 'vitest/node';
import { testClientDir } from './helpers/client-build';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The http://…/ address of the game server the browser tests open. */
    clientUrl: string;
  }
}

const clientConfig = fileURLToPath(new URL('../../packages/client/vite.config.ts', import.meta.url));

/** Builds the client once with Vite and serves it with our game server on a free port for every test file. */
export default async function setup(project: TestProject) {
  const { build } = await import('vite');
  await build({
    configFile: clientConfig,
    logLevel: 'warn',
    build: { outDir: testClientDir, emptyOutDir: true, sourcemap: false },
  });
  const server = await createGameServer({ port: 0, clientDir: testClientDir, racesDir });
  project.provide('clientUrl', server.url);
  return () => server.close();
}
