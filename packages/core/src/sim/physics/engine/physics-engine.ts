import type * as Planck from 'planck';

/** The planck.js module, as the contact step uses it. */
export type PlanckModule = typeof Planck;

let installed: PlanckModule | null = null;

/**
 * Where the contact step finds planck.js. In Node it is installed when `@nvmc/core` is imported
 * (`load-eagerly.ts`); in the browser it is a chunk of its own, loaded by `loadPhysics()`
 * (`load-lazily.ts`), so the page can draw the starting grid before the physics library has arrived
 * (issue 11, the start bundle: planck.js is a third of the start's bytes). `package.json`'s
 * `imports` picks one by the `browser` condition.
 */
export function installPhysicsEngine(module: PlanckModule): void {
  installed = module;
}

/** True once planck.js is there: a world can step. */
export function physicsReady(): boolean {
  return installed !== null;
}

/** planck.js, or a clear error when a world steps before it has loaded. */
export function physicsEngine(): PlanckModule {
  if (!installed) {
    throw new Error(
      'sim: the physics library (planck.js) is not loaded yet: await loadPhysics() before stepping a world',
    );
  }
  return installed;
}
