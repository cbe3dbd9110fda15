import type { RoomSummary } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { ClusterLedger, reservationLifetimeMs } from '../src/cluster/cluster-ledger';
import { mergeMetrics } from '../src/cluster/merge-metrics';
import { routeOf, workerUrl } from '../src/cluster/request-head';

const room = (
  id: number,
  players: number,
  maxPlayers = 8,
  phase: RoomSummary['phase'] = 'racing',
): RoomSummary => ({
  id,
  name: `Room ${id}`,
  raceId: 'city',
  players,
  maxPlayers,
  bots: 0,
  spectators: 0,
  phase,
  laps: 3,
  carModel: 'arcade',
});

describe('the primary process’s ledger of its workers', () => {
  it('hands out each free place once: held places count until the player is published and released', () => {
    const ledger = new ClusterLedger(8, workerUrl);
    ledger.publish(1, { rooms: [room(1, 6)], players: [] });
    const first = ledger.quickJoin(2, 100, 0);
    const second = ledger.quickJoin(2, 102, 0);
    // Worker 2 asked; the room is on worker 1: both go there.
    expect(first).toMatchObject({ roomId: 1, url: '/ws?worker=1', create: false });
    expect(second).toMatchObject({ roomId: 1, url: '/ws?worker=1', create: false });
    // 6 players + 2 held = 8: the next one gets a new room on the asking worker.
    const third = ledger.quickJoin(2, 102, 0);
    expect(third).toMatchObject({ roomId: 102, url: null, create: true });
    // Until worker 2 publishes it, the new room's places are held in the ledger too.
    expect(ledger.quickJoin(1, 103, 0)).toMatchObject({ roomId: 102, url: '/ws?worker=2', create: false });
    // The first player arrives: published (7), then released — still no place over 8.
    ledger.publish(1, { rooms: [room(1, 7)], players: [] });
    ledger.release(first.reservation);
    expect(ledger.quickJoin(1, 105, 0).roomId).toBe(102);
  });

  it('takes the fullest room with a place, skips finished and full ones, and lets unclaimed places go', () => {
    const ledger = new ClusterLedger(8, workerUrl);
    ledger.publish(1, { rooms: [room(1, 2), room(3, 8), room(5, 7, 8, 'finished')], players: [] });
    ledger.publish(2, { rooms: [room(2, 5)], players: [] });
    const held = ledger.quickJoin(1, 7, 0);
    expect(held).toMatchObject({ roomId: 2, url: '/ws?worker=2' });
    ledger.quickJoin(1, 7, 0);
    ledger.quickJoin(1, 7, 0);
    // Room 2 is now 5 + 3 held = 8: room 1 is next.
    expect(ledger.quickJoin(1, 7, 0)).toMatchObject({ roomId: 1, url: null, create: false });
    // Players that never arrive give their places back after the reservation's lifetime.
    expect(ledger.quickJoin(1, 7, reservationLifetimeMs + 1)).toMatchObject({ roomId: 2 });
  });

  it('carries a moving player, finds a player another worker holds, and says a dead worker’s room is gone', () => {
    const ledger = new ClusterLedger(8, workerUrl);
    ledger.publish(1, { rooms: [room(1, 1)], players: [['aa', 1, 'Ann', 1]] });
    ledger.publish(2, { rooms: [room(2, 1)], players: [['bb', 2, 'Bob', 2]] });
    ledger.offerTransfer('cc', { playerId: 4, name: 'Cid', roomId: 1, spectate: false }, 0);
    expect(ledger.claimToken(1, 'cc', 0)).toEqual({
      kind: 'transfer',
      transfer: { playerId: 4, name: 'Cid', roomId: 1, spectate: false },
    });
    // A transfer is claimed once.
    expect(ledger.claimToken(1, 'cc', 0)).toEqual({ kind: 'unknown' });
    expect(ledger.claimToken(1, 'bb', 0)).toEqual({ kind: 'elsewhere', url: '/ws?worker=2', roomId: 2 });
    ledger.workerLost(2, 0, 20_000);
    expect(ledger.rooms().map(({ room: r }) => r.id)).toEqual([1]);
    expect(ledger.claimToken(1, 'bb', 10)).toEqual({ kind: 'roomGone', playerId: 2, name: 'Bob', roomId: 2 });
    // A restarted worker 2 goes on above the ids its predecessor used.
    expect(ledger.highestRoomId.get(2)).toBe(2);
    expect(ledger.highestPlayerId.get(2)).toBe(2);
  });
});

describe('cluster routing and metrics', () => {
  it('routes by the request line: a named worker, the book endpoints to worker 1, the primary’s own pages', () => {
    expect(routeOf('GET /ws?worker=2 HTTP/1.1', 2)).toEqual({ kind: 'worker', slot: 2 });
    expect(routeOf('GET /ws?worker=3 HTTP/1.1', 2)).toEqual({ kind: 'any' });
    expect(routeOf('GET /ws HTTP/1.1', 2)).toEqual({ kind: 'any' });
    expect(routeOf('GET /nvmc HTTP/1.1', 2)).toEqual({ kind: 'worker', slot: 1 });
    expect(routeOf('GET /metrics HTTP/1.1', 2)).toEqual({ kind: 'primary' });
    expect(routeOf('GET /assets/app.js HTTP/1.1', 2)).toEqual({ kind: 'any' });
  });

  it('merges the workers’ /metrics into one page, one family together, every sample labelled', () => {
    const page = (rooms: number) =>
      `# HELP nvmc_rooms Rooms open.\n# TYPE nvmc_rooms gauge\nnvmc_rooms ${rooms}\n# HELP nvmc_kicks_total Kicks.\n# TYPE nvmc_kicks_total counter\nnvmc_kicks_total{reason="flood"} 1\n`;
    expect(
      mergeMetrics([
        { worker: 1, text: page(3) },
        { worker: 2, text: page(4) },
      ]),
    ).toBe(
      [
        '# HELP nvmc_rooms Rooms open.',
        '# TYPE nvmc_rooms gauge',
        'nvmc_rooms{worker="1"} 3',
        'nvmc_rooms{worker="2"} 4',
        '# HELP nvmc_kicks_total Kicks.',
        '# TYPE nvmc_kicks_total counter',
        'nvmc_kicks_total{worker="1",reason="flood"} 1',
        'nvmc_kicks_total{worker="2",reason="flood"} 1',
        '',
      ].join('\n'),
    );
  });
});
