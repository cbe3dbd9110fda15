// The entry of a render worker thread. Plain JavaScript, like packages/cli/bin/nvmc.js and for the
// same reason: our sources are TypeScript and tsx compiles them on load. A worker thread does not
// inherit the parent's loader hooks, and with `execArgv: ['--import', 'tsx']` Node 20.20 still refused
// a .ts worker entry ("Unknown file extension"), so the worker registers tsx itself, then imports.
import { register } from 'tsx/esm/api';

register();
await import('./render-worker.ts');
