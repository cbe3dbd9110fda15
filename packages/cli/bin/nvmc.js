#!/usr/bin/env -S node --max-semi-space-size=64
// The `nvmc` command. Our packages are TypeScript sources; tsx compiles them on load so there is
// no separate build step for the Node side.
// --max-semi-space-size=64 (MB; Node 20's default is 16): the server and the bot clients make
// short-lived garbage at a high rate (frames, decoded snapshots, contact clusters). A larger young
// generation lets it die before the scavenger copies it: in bench:server at 904 clients the server
// needed 0.90–0.93 of its event loop with the default and 0.78–0.81 with 64 MB, the load generator
// 80–90 % against 67–71 % of a core, for ≈ 95 MB more RSS. `npm start` passes the same flag.
import { register } from 'tsx/esm/api';

register();
await import('../src/main.ts');
