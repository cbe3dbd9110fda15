import { spawnSync } from 'node:child_process';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { ManualTicks, roundTrip, settle } from '../../server/test/helpers/manual-ticks';
import { startTestServer } from '../../server/test/helpers/test-server';
import { V2TestClient } from '../../server/test/helpers/v2-test-client';
import { run } from '../src/commands/bots';

const nvmc = new URL('../bin/nvmc.js', import.meta.url).pathname;

describe('nvmc bots', () => {
  let server: Awaited<ReturnType<typeof startTestServer>>;
  // Simulated time: the test runs the server's ticks; the bots run in this process.
  let ticks: ManualTicks;
  beforeAll(async () => {
    server = await startTestServer();
    ticks = new ManualTicks(server.multiplayer!);
  });
  afterAll(() => server.close());

  it('connects N clients through protocol v2 that drive the room like the core bots', async () => {
    const { client: maker } = await V2TestClient.hello(server.wsUrl, 'Maker');
    maker.send({
      type: 'createRoom',
      name: 'Bots',
      raceId: 'city',
      laps: 3,
      carModel: 'arcade',
      maxPlayers: 8,
      bots: 0,
    });
    const room = await maker.next('joined');
    maker.send({ type: 'joinRoom', roomId: room.roomId, spectate: true });
    await maker.next('joined', (j) => j.carId === 0);
    const lines: string[] = [];
    const log = vi.spyOn(console, 'log').mockImplementation((line: string) => void lines.push(line));
    // No --seconds: the command runs until a signal. Its SIGINT listener is taken here, so the test
    // ends the command when it has run three simulated seconds (no signal reaches the test runner).
    const signalHandlers: (() => void)[] = [];
    const originalOnce = process.once.bind(process);
    const once = vi.spyOn(process, 'once').mockImplementation(((event: string, listener: () => void) => {
      if (event === 'SIGINT') signalHandlers.push(listener);
      else if (event !== 'SIGTERM') originalOnce(event, listener);
      return process;
    }) as typeof process.once);
    let code: number | undefined;
    const running = run([
      '--url',
      `ws://127.0.0.1:${server.port}`,
      '--count',
      '3',
      '--room',
      String(room.roomId),
      '--report',
      '3600',
    ]).then((c) => (code = c));
    await ticks.until(
      settle(() => lines.length > 0, 'the bots driving'),
      30,
    );
    once.mockRestore();
    const driving = JSON.parse(lines[0]);
    expect(driving).toMatchObject({ event: 'bots.driving', bots: 3, failed: 0, rooms: [room.roomId] });
    // Three simulated seconds (180 ticks), one snapshot (3 ticks) at a time, each until the
    // spectator has it: the bots, in this process, read theirs alongside.
    const from = maker.snapshots().at(-1)?.tick ?? 0;
    for (let k = 1; k <= 60; k++) {
      await ticks.run(3);
      await settle(() => (maker.snapshots().at(-1)?.tick ?? 0) >= from + 3 * k, `snapshot ${k}`);
    }
    await roundTrip(maker);
    expect(signalHandlers).toHaveLength(1);
    signalHandlers[0]();
    await running;
    log.mockRestore();
    expect(code).toBe(0);
    const stats = JSON.parse(lines.at(-1)!);
    expect(stats).toMatchObject({ event: 'bots.stats' });
    // Each of the three bots got the 60 snapshots of those 180 ticks (and those since it joined).
    expect(stats.snapshots).toBeGreaterThanOrEqual(3 * 60);
    // The spectator saw three player cars (not server bots) drive away from the grid.
    const snapshots = maker.snapshots().filter((s) => s.cars.length === 3);
    const first = snapshots.find((s) => s.status.phase === 'racing')!;
    const last = snapshots.at(-1)!;
    for (const car of last.cars) {
      const start = first.cars.find((c) => c.id === car.id)!;
      expect(car.flags & 4, 'driven by a client, not a server bot').toBe(0);
      expect(Math.hypot(car.x - start.x, car.z - start.z) / 100, `car ${car.id} distance`).toBeGreaterThan(8);
    }
    maker.close();
  });

  it('refuses a URL that is not ws://', () => {
    const result = spawnSync(process.execPath, [nvmc, 'bots', '--url', 'http://x', '--count', '1'], {
      encoding: 'utf8',
    });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('is not a ws:// URL');
  });
});
