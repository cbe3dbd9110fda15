import { fileURLToPath } from 'node:url';

/**
 * The client build the browser tests open (global-setup.ts builds it): our own git-ignored folder, so
 * the tests never clobber a `packages/client/dist` someone serves.
 */
export const testClientDir = fileURLToPath(new URL('../__output__/client/', import.meta.url));
