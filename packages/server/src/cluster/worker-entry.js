// The entry of a server worker process (`nvmc start --workers`). Plain JavaScript, like
// packages/cli/bin/nvmc.js: our sources are TypeScript and tsx compiles them on load.
import { register } from 'tsx/esm/api';

register();
await import('./worker-main.ts');
