import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BotClient, BotClientShared } from '../src/bots/bot-client';
import { ManualTicks, settle } from './helpers/manual-ticks';
import { startTestServer } from './helpers/test-server';
import { V2TestClient } from './helpers/v2-test-client';

describe('bot clients in one process', () => {
  let server: Awaited<ReturnType<typeof startTestServer>>;
  let ticks: ManualTicks;
  beforeAll(async () => {
    server = await startTestServer();
    ticks = new ManualTicks(server.multiplayer!);
  });
  afterAll(() => server.close());

  it('decode each snapshot of their room once and still drive their own cars', async () => {
    const shared = new BotClientShared();
    const bots = [1, 2, 3].map((i) => new BotClient({ url: server.wsUrl, name: `Bot client ${i}`, shared }));
    await ticks.until(Promise.all(bots.map((bot) => bot.ready)), 30, 'the bots driving');
    expect(new Set(bots.map((bot) => bot.roomId)).size).toBe(1);
    const { client: watcher } = await V2TestClient.hello(server.wsUrl, 'Watcher');
    watcher.send({ type: 'joinRoom', roomId: bots[0].roomId, spectate: true });
    await watcher.next('joined');
    const first = await ticks.until(
      watcher.next('snapshot', (s) => s.status.phase === 'racing'),
      60,
    );
    // Two simulated seconds, a snapshot (every 3 ticks) at a time: each pass waits until every bot
    // has it (and so has sent its inputs for the next ticks), as bots on a real clock would.
    const before = bots.map((bot) => bot.stats.snapshots);
    for (let k = 1; k <= 40; k++) {
      await ticks.run(3);
      await settle(() => bots.every((bot, i) => bot.stats.snapshots >= before[i] + k), `snapshot ${k}`);
    }
    await settle(() => watcher.snapshots().at(-1)!.tick >= first.tick + 120, 'the watcher');
    const last = watcher.snapshots().at(-1)!;
    for (const bot of bots) {
      const start = first.cars.find((c) => c.id === bot.carId)!;
      const end = last.cars.find((c) => c.id === bot.carId)!;
      expect(Math.hypot(end.x - start.x, end.z - start.z) / 100, `car ${bot.carId} moved`).toBeGreaterThan(5);
    }
    const snapshots = bots.reduce((sum, bot) => sum + bot.stats.snapshots, 0);
    const reused = bots.reduce((sum, bot) => sum + bot.stats.sharedDecodes, 0);
    // Exactly one snapshot each 3 ticks per bot: 40 each in the 120 ticks.
    expect(bots.map((bot, i) => bot.stats.snapshots - before[i])).toEqual([40, 40, 40]);
    // Three bots, one decoding per snapshot: about two in three are reused.
    expect(reused / snapshots).toBeGreaterThan(0.5);
    for (const bot of bots) bot.close();
    watcher.close();
  });

  it('share decodings when the server sends them snapshots two at a time (catching up)', async () => {
    const shared = new BotClientShared();
    const bots = [1, 2, 3].map((i) => new BotClient({ url: server.wsUrl, name: `Paired ${i}`, shared }));
    await ticks.until(Promise.all(bots.map((bot) => bot.ready)), 30, 'the bots driving');
    const before = bots.map((bot) => bot.stats.snapshots);
    const reusedBefore = bots.reduce((sum, bot) => sum + bot.stats.sharedDecodes, 0);
    // A pass of a loop that owes two snapshots' ticks: six ticks of every room, then one flush, so
    // each bot's socket carries two snapshots back to back.
    const rooms = server.multiplayer!.context.lobby.all();
    for (let k = 1; k <= 10; k++) {
      for (let t = 0; t < 6; t++) for (const room of rooms) room.tick();
      for (const room of rooms) room.flush();
      await settle(() => bots.every((bot, i) => bot.stats.snapshots >= before[i] + 2 * k), `pair ${k}`);
    }
    const snapshots = bots.reduce((sum, bot, i) => sum + bot.stats.snapshots - before[i], 0);
    const reused = bots.reduce((sum, bot) => sum + bot.stats.sharedDecodes, 0) - reusedBefore;
    expect(snapshots).toBe(60);
    // Three bots, one decoding per snapshot: two in three reused (keeping only the newest decoding,
    // each bot's second snapshot pushed out the first before the next bot read it: none).
    expect(reused / snapshots).toBeGreaterThan(0.5);
    for (const bot of bots) bot.close();
  });
});
