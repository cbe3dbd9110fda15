import { describe, expect, it } from 'vitest';
import { type LoopRoom, RoomLoop } from '../src/rooms/room-loop';
import { settle } from './helpers/manual-ticks';

/** A fake monotonic clock the test advances by hand. */
function fakeClock() {
  const clock = { now: 0, read: () => clock.now };
  return clock;
}

function room(id: number, log: number[], cost = 0, clock?: { now: number }): LoopRoom {
  return {
    id,
    tick() {
      log.push(id);
      if (clock) clock.now += cost;
    },
  };
}

describe('room loop', () => {
  it('runs exactly 60 ticks per simulated second however late the timer wakes', () => {
    const clock = fakeClock();
    const log: number[] = [];
    const loop = new RoomLoop({ clock: clock.read });
    loop.add(room(1, log));
    // Wake-ups at irregular intervals of 5–40 ms for 10 s.
    let wake = 0;
    for (let i = 0; clock.now < 10_000; i++) {
      loop.runDue();
      wake = [5, 17, 40, 23, 9][i % 5];
      clock.now += wake;
    }
    clock.now = 10_000;
    loop.runDue();
    expect(log.length).toBe(601); // ticks at 0, 1/60 s, …, 10 s inclusive
  });

  it('serves rooms round-robin so a room that owes many ticks cannot starve the others', () => {
    const clock = fakeClock();
    const log: number[] = [];
    const loop = new RoomLoop({ clock: clock.read, maxCatchUpTicks: 5 });
    for (const id of [1, 2, 3]) loop.add(room(id, log));
    clock.now = 50; // each room owes 4 ticks (0, 16.7, 33.3, 50)
    loop.runDue();
    expect(log.slice(0, 3).sort()).toEqual([1, 2, 3]);
    expect(log.slice(3, 6).sort()).toEqual([1, 2, 3]);
    expect(log.length).toBe(12);
  });

  it('drops ticks beyond the catch-up cap instead of spiralling', () => {
    const clock = fakeClock();
    const log: number[] = [];
    const dropped: number[] = [];
    const loop = new RoomLoop({
      clock: clock.read,
      maxCatchUpTicks: 5,
      onDroppedTicks: (_, n) => dropped.push(n),
    });
    loop.add(room(1, log));
    clock.now = 1000; // a one-second stall: 61 ticks owed
    loop.runDue();
    expect(log.length).toBe(5);
    expect(dropped).toEqual([56]);
    clock.now = 1000 + 1000 / 60;
    loop.runDue();
    expect(log.length).toBe(6);
  });

  it('yields when a pass runs longer than a period, leaving the rest owed', () => {
    const clock = fakeClock();
    const log: number[] = [];
    const loop = new RoomLoop({ clock: clock.read });
    loop.add(room(1, log, 10, clock));
    loop.add(room(2, log, 10, clock));
    loop.add(room(3, log, 10, clock));
    expect(loop.runDue()).toBe(2); // 20 ms > 16.7 ms after two rooms
    expect(loop.runDue()).toBeGreaterThan(0);
    expect(new Set(log)).toEqual(new Set([1, 2, 3]));
  });

  it('ticks rooms added at any moment on one grid, so a pass runs them all and then flushes each once', () => {
    const clock = fakeClock();
    const log: string[] = [];
    const loop = new RoomLoop({ clock: clock.read });
    const flushing = (id: number): LoopRoom => ({
      id,
      tick: () => log.push(`tick ${id}`),
      flush: () => log.push(`flush ${id}`),
    });
    loop.add(flushing(1));
    clock.now = 5; // mid-period: room 2 starts on the boundary at 0
    loop.add(flushing(2));
    clock.now = 12;
    loop.add(flushing(3));
    loop.runDue();
    expect(log.slice(0, 3).sort()).toEqual(['tick 1', 'tick 2', 'tick 3']);
    expect(log.slice(3).sort()).toEqual(['flush 1', 'flush 2', 'flush 3']);
    log.length = 0;
    clock.now = 1000 / 60; // the next boundary: all three are due together
    loop.runDue();
    expect(log).toHaveLength(6);
    log.length = 0;
    clock.now = 50; // two ticks owed each (33.3 and 50 ms): still one flush each
    loop.runDue();
    expect(log.filter((l) => l.startsWith('tick'))).toHaveLength(6);
    expect(log.filter((l) => l.startsWith('flush'))).toHaveLength(3);
  });

  it('says how many ticks a room owes', () => {
    const clock = fakeClock();
    const loop = new RoomLoop({ clock: clock.read, maxCatchUpTicks: 5 });
    loop.add(room(1, []));
    expect(loop.owed(1)).toBe(1); // the tick at 0
    loop.runDue();
    expect(loop.owed(1)).toBe(0);
    clock.now = 50;
    expect(loop.owed(1)).toBe(3);
    clock.now = 1000;
    loop.runDue(); // 5 run, the rest dropped
    expect(loop.owed(1)).toBe(0);
    expect(loop.owed(2)).toBeUndefined();
  });

  it('rotates which room ticks first from pass to pass', () => {
    const clock = fakeClock();
    const log: number[] = [];
    const loop = new RoomLoop({ clock: clock.read });
    for (const id of [1, 2, 3]) loop.add(room(id, log));
    const firsts: number[] = [];
    for (let pass = 0; pass < 6; pass++) {
      log.length = 0;
      loop.runDue();
      expect([...log].sort()).toEqual([1, 2, 3]);
      firsts.push(log[0]);
      clock.now += 1000 / 60;
    }
    expect(firsts).toEqual([1, 2, 3, 1, 2, 3]);
  });

  it('reports a tick with its flush for the histogram', () => {
    const clock = fakeClock();
    const durations: number[] = [];
    const loop = new RoomLoop({ clock: clock.read, onTick: (_, ms) => durations.push(ms) });
    loop.add({ id: 1, tick: () => (clock.now += 2), flush: () => (clock.now += 3) });
    clock.now = 50; // four ticks owed
    loop.runDue();
    expect(durations).toEqual([2, 2, 2, 5]);
  });

  it('keeps ticking on a real timer and stops when told', async () => {
    const log: number[] = [];
    const loop = new RoomLoop();
    loop.add(room(1, log));
    loop.start();
    // It ticks by itself (the wait is a hang guard; how fast is the fake-clock tests' business).
    await settle(() => log.length > 5, 'six ticks on the real timer');
    loop.stop();
    const count = log.length;
    // Stopped: three periods later, no tick more.
    await new Promise((resolve) => setTimeout(resolve, 50));
    expect(log.length).toBe(count);
  });
});
