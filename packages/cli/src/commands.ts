/** One CLI command: `run(args)` resolves to the exit code (or -1 to keep serving). */
export interface Command {
  run(args: string[]): Promise<number>;
}

/** Every command, loaded lazily so `nvmc validate` does not pay for the server's imports. */
export const commands = {
  start: () => import('./commands/start'),
  validate: () => import('./commands/validate'),
  convert: () => import('./commands/convert'),
  bots: () => import('./commands/bots'),
  sim: () => import('./commands/sim'),
  replay: () => import('./commands/replay'),
  render: () => import('./commands/render'),
  export: () => import('./commands/export'),
} satisfies Record<string, () => Promise<Command>>;

export type CommandName = keyof typeof commands;

export const usage = `Usage: nvmc <command> [options]

Commands:
  start [--port N] [--host H] [--rebuild] [--v1-race FILE] [--snapshot-hz N] [--bots N]
        [--tls-cert FILE --tls-key FILE] [--metrics-port N [--metrics-host H]]
        [--allowed-origins LIST] [--source-maps] [--max-per-address N]
                                       build the client if missing or older than its sources
                                       (--rebuild: always) and serve the game and its rooms
                                       (/ws protocol v2, / and /nvmc the book's v1; PORT also works;
                                       --bots: bots filling each room's empty places, default 3;
                                       --tls-cert/--tls-key: HTTPS and wss://; --metrics-port: /metrics
                                       there (host default 127.0.0.1) instead of the game port;
                                       --allowed-origins: comma-separated origins besides the server's
                                       own and localhost whose pages may connect; --source-maps: serve
                                       the client's *.map files; --max-per-address: WebSocket
                                       connections one IP address may hold, default 32)
  validate FILE…                       check race files (book format or nvmc-race/2): one JSON line per
                                       valid file on stdout, "error: FILE: PATH: REASON" on stderr
  convert IN --to v2|book -o OUT [--style js|json]
                                       convert a race file (OUT "-" for stdout; book style from OUT's extension)
  bots --url ws://HOST:PORT --count N [--room ID] [--seconds S] [--skill K] [--report S]
                                       headless clients driving like the core's bots over protocol v2
  sim --race FILE [--bots N] [--laps L] [--seed S] [--ticks T] [--record FILE] [--model arcade|classic]
      [--skill K]                      run a race of N bots headless (defaults: 8 bots, 3 laps, seed 1,
                                       skill 1): results table and final world hash; --record writes a replay
  replay FILE [--verify] [--race RACE] describe a replay; --verify re-simulates it and exits 1 on the first
                                       tick whose hash differs (race: RACE, else races/<race id>.json)
  render (--race FILE | --scene cornell|FILE.glb) [--camera top|chase|photographer|observer] [--method path|whitted]
      [--spp N] [--width W] [--height H] [--threads N] [--seed S] [--sampler uniform|rejection|cosine|brdf]
      [--accelerator bvh|uniform-grid|brute-force] [--exposure EV] -o OUT.png|OUT.pfm
                                       ray-trace the race (or the Cornell box) on the CPU (defaults: path,
                                       16 spp, 320 wide, 16:9, seed 1, threads = cores, same bytes for any
                                       thread count); JSON line on stdout, progress on stderr
                                       (--scene FILE.glb|FILE.gltf: a glTF scene, its lights and cameras)
  export --race FILE --to gltf -o OUT.glb
                                       the race scene as binary glTF: meshes, PBR materials, the car,
                                       the sun and lamps (KHR_lights_punctual), the cameras
`;
