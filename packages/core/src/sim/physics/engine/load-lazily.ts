import { installPhysicsEngine, physicsReady } from './physics-engine';
import { lendTrig, takeTrigBack } from './planck-trig';

let loading: Promise<void> | null = null;

/**
 * The browser's way in: planck.js as a chunk of its own, fetched once. A world can be built and drawn
 * before it resolves; it cannot step.
 */
export function loadPhysics(): Promise<void> {
  if (physicsReady()) return Promise.resolve();
  if (!loading) {
    // planck.js reads Math.sin/cos/atan2 as its chunk is evaluated: it gets the core's (planck-trig.ts).
    lendTrig();
    loading = import('planck').then((planck) => installPhysicsEngine(planck)).finally(takeTrigBack);
  }
  return loading;
}
