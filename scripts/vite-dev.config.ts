import { fileURLToPath } from 'node:url';
import { mergeConfig } from 'vite';
import clientConfig from '../packages/client/vite.config';
import { gameServerForDev } from './dev-game-server';

const clientRoot = fileURLToPath(new URL('../packages/client/', import.meta.url));

/** `npm run dev`: the client's own Vite configuration, with our game server behind Vite's dev server. */
export default mergeConfig(clientConfig, { plugins: [gameServerForDev(clientRoot)] });
