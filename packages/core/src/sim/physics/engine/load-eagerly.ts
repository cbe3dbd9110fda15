import * as planck from 'planck';
import { installPhysicsEngine } from './physics-engine';

// Node (server, CLI, tests): planck.js is there from the start, so every world steps at once.
installPhysicsEngine(planck);

/** Nothing to wait for here; the browser's version loads the chunk (load-lazily.ts). */
export async function loadPhysics(): Promise<void> {}
