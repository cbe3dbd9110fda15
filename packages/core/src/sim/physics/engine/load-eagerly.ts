// planck.js reads Math.sin/cos/atan2 once, as its module is evaluated: it gets the core's engine-exact
// functions (planck-trig.ts). These three imports stay in this order.
import './trig-lent';
import * as planck from 'planck';
import './trig-taken-back';
import { installPhysicsEngine } from './physics-engine';

// Node (server, CLI, tests): planck.js is there from the start, so every world steps at once.
installPhysicsEngine(planck);

/** Nothing to wait for here; the browser's version loads the chunk (load-lazily.ts). */
export async function loadPhysics(): Promise<void> {}
