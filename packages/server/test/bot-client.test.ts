import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BotClient, BotClientShared } from '../src/bots/bot-client';
import { startTestServer } from './helpers/test-server';
import { V2TestClient } from './helpers/v2-test-client';

describe('bot clients in one process', () => {
  let server: Awaited<ReturnType<typeof startTestServer>>;
  beforeAll(async () => {
    server = await startTestServer();
  });
  afterAll(() => server.close());

  it('decode each snapshot of their room once and still drive their own cars', async () => {
    const shared = new BotClientShared();
    const bots = [1, 2, 3].map((i) => new BotClient({ url: server.wsUrl, name: `Bot client ${i}`, shared }));
    await Promise.all(bots.map((bot) => bot.ready));
    expect(new Set(bots.map((bot) => bot.roomId)).size).toBe(1);
    const { client: watcher } = await V2TestClient.hello(server.wsUrl, 'Watcher');
    watcher.send({ type: 'joinRoom', roomId: bots[0].roomId, spectate: true });
    await watcher.next('joined');
    const first = await watcher.next('snapshot', (s) => s.status.phase === 'racing');
    await new Promise((done) => setTimeout(done, 2000));
    const last = watcher.snapshots().at(-1)!;
    for (const bot of bots) {
      const start = first.cars.find((c) => c.id === bot.carId)!;
      const end = last.cars.find((c) => c.id === bot.carId)!;
      expect(Math.hypot(end.x - start.x, end.z - start.z) / 100, `car ${bot.carId} moved`).toBeGreaterThan(5);
    }
    const snapshots = bots.reduce((sum, bot) => sum + bot.stats.snapshots, 0);
    const reused = bots.reduce((sum, bot) => sum + bot.stats.sharedDecodes, 0);
    expect(snapshots).toBeGreaterThan(3 * 30);
    // Three bots, one decoding per snapshot: about two in three are reused.
    expect(reused / snapshots).toBeGreaterThan(0.5);
    for (const bot of bots) bot.close();
    watcher.close();
  }, 10_000);
});
