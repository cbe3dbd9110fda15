import { installPhysicsEngine, physicsReady } from './physics-engine';

let loading: Promise<void> | null = null;

/**
 * The browser's way in: planck.js as a chunk of its own, fetched once. A world can be built and drawn
 * before it resolves; it cannot step.
 */
export function loadPhysics(): Promise<void> {
  if (physicsReady()) return Promise.resolve();
  loading ??= import('planck').then((planck) => installPhysicsEngine(planck));
  return loading;
}
