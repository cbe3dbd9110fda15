// Entry of a bench:trace ray-casting thread: registers tsx (a worker does not inherit the parent's
// loader hooks), then runs the TypeScript, as packages/cli/src/render/render-worker.js does.
import { register } from 'tsx/esm/api';

register();
await import('./trace-rays.worker.ts');
