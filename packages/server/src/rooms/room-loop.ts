/**
 * Runs every room's simulation at a fixed rate on one timer, without drift and without one room
 * starving the others:
 * - each room owes ticks by the absolute clock (ticks done vs. elapsed time / period), so late timer
 *   wake-ups never accumulate into a slower game;
 * - rooms are served round-robin, one tick per room per round, so a room that owes several ticks
 *   cannot take its second before every other room had its first;
 * - a room more than `maxCatchUpTicks` behind drops the excess (the game slows for a moment instead of
 *   spiralling), and a pass that runs past a period yields to I/O before continuing;
 * - every room ticks on one shared grid of period boundaries (a room added mid-period starts on the
 *   last boundary), so one pass runs every room's tick back to back and then flushes what they
 *   queued (snapshots). Simulating rooms in between their socket writes and the event loop's input
 *   reads cost a World step 2–3× its time in a quiet process (its code and data left the cache);
 *   stepping all rooms together, then writing, keeps the simulation's working set warm.
 */

export interface LoopRoom {
  readonly id: number;
  /** One simulation tick; what it has to send (snapshots) it may queue for `flush`. */
  tick(): void;
  /** Sends what this pass's ticks queued; called once per pass, after every room's ticks. */
  flush?(): void;
}

export interface RoomLoopOptions {
  tickHz?: number;
  maxCatchUpTicks?: number;
  /** Milliseconds, monotonic. */
  clock?: () => number;
  /**
   * Called for each room tick with its duration (ms), e.g. for the tick-time histogram: the tick
   * itself and, for a room's last tick of a pass, its flush.
   */
  onTick?: (room: LoopRoom, milliseconds: number) => void;
  /** Called when a room drops ticks it could not catch up. */
  onDroppedTicks?: (room: LoopRoom, ticks: number) => void;
  /**
   * Called when a room's tick or flush threw (the server closes that room); without it the error
   * goes on out of the loop. Either way the other rooms of the pass still tick.
   */
  onRoomError?: (room: LoopRoom, error: unknown) => void;
}

interface Scheduled {
  room: LoopRoom;
  startedAt: number;
  ticksDone: number;
  ticksDropped: number;
}

export class RoomLoop {
  private readonly periodMs: number;
  private readonly tickHz: number;
  private readonly maxCatchUpTicks: number;
  private readonly clock: () => number;
  private readonly onTick?: (room: LoopRoom, milliseconds: number) => void;
  private readonly onDroppedTicks?: (room: LoopRoom, ticks: number) => void;
  private readonly onRoomError?: (room: LoopRoom, error: unknown) => void;
  private readonly rooms = new Map<number, Scheduled>();
  private timer: ReturnType<typeof setTimeout> | undefined;
  private running = false;
  private nextFirst = 0;
  /** The origin of the shared grid of tick boundaries. */
  private readonly epoch: number;

  constructor({
    tickHz = 60,
    maxCatchUpTicks = 5,
    clock = () => performance.now(),
    onTick,
    onDroppedTicks,
    onRoomError,
  }: RoomLoopOptions = {}) {
    this.tickHz = tickHz;
    this.periodMs = 1000 / tickHz;
    this.maxCatchUpTicks = maxCatchUpTicks;
    this.clock = clock;
    this.onTick = onTick;
    this.onDroppedTicks = onDroppedTicks;
    this.onRoomError = onRoomError;
    this.epoch = this.clock();
  }

  add(room: LoopRoom): void {
    const now = this.clock();
    const startedAt = this.epoch + Math.floor((now - this.epoch) / this.periodMs) * this.periodMs;
    this.rooms.set(room.id, { room, startedAt, ticksDone: 0, ticksDropped: 0 });
    if (this.running && this.rooms.size === 1) this.schedule();
  }

  remove(room: LoopRoom): void {
    this.rooms.delete(room.id);
  }

  get size(): number {
    return this.rooms.size;
  }

  /** Ticks a room has run and dropped since it was added. */
  progress(roomId: number): { ticks: number; dropped: number } | undefined {
    const entry = this.rooms.get(roomId);
    return entry && { ticks: entry.ticksDone, dropped: entry.ticksDropped };
  }

  /** Ticks a room owes now (due by the clock and neither run nor dropped); 0 when it is on time. */
  owed(roomId: number): number | undefined {
    const entry = this.rooms.get(roomId);
    return entry && Math.max(0, this.dueBy(entry, this.clock()) - entry.ticksDone - entry.ticksDropped);
  }

  /** Ticks a room should have run by `now` since it started on the grid. */
  private dueBy(entry: Scheduled, now: number): number {
    // Multiply before dividing so tick n is due at exactly n / tickHz seconds.
    return Math.floor(((now - entry.startedAt) * this.tickHz) / 1000) + 1;
  }

  start(): void {
    if (this.running) return;
    this.running = true;
    this.schedule();
  }

  stop(): void {
    this.running = false;
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
  }

  /** Runs every tick that is due now; returns how many ran (the timer calls this; tests may too). */
  runDue(): number {
    const passStart = this.clock();
    const due: Scheduled[] = [];
    let catchingUp = false;
    for (const entry of this.rooms.values()) {
      let owed = this.dueBy(entry, passStart) - entry.ticksDone - entry.ticksDropped;
      if (owed > this.maxCatchUpTicks) {
        const dropped = owed - this.maxCatchUpTicks;
        entry.ticksDropped += dropped;
        owed = this.maxCatchUpTicks;
        this.onDroppedTicks?.(entry.room, dropped);
      }
      for (let i = 0; i < owed; i++) due.push(entry);
      if (owed > 1) catchingUp = true;
    }
    if (due.length === 0) return 0;
    // Round-robin: first tick of every room, then second ticks, …, starting at a rotating room (the
    // usual pass, every room owing one tick, is just the rooms rotated).
    const order = catchingUp ? roundRobin(due, this.nextFirst++) : rotated(due, this.nextFirst++);
    let ran = 0;
    // Per room ticked in this pass, the duration of its last tick (reported once its flush is added).
    const ticked = new Map<Scheduled, number>();
    for (const entry of order) {
      if (!this.rooms.has(entry.room.id)) continue;
      if (ran > 0 && this.clock() - passStart > this.periodMs) break; // yield; the rest stays owed
      const started = this.clock();
      try {
        entry.room.tick();
      } catch (error) {
        if (!this.onRoomError) throw error;
        this.onRoomError(entry.room, error);
      } finally {
        entry.ticksDone++;
        ran++;
        const milliseconds = this.clock() - started;
        const previous = ticked.get(entry);
        if (previous !== undefined) this.onTick?.(entry.room, previous);
        ticked.set(entry, milliseconds);
      }
    }
    for (const [entry, tickMilliseconds] of ticked) {
      const started = this.clock();
      try {
        if (this.rooms.has(entry.room.id)) entry.room.flush?.();
      } catch (error) {
        if (!this.onRoomError) throw error;
        this.onRoomError(entry.room, error);
      } finally {
        this.onTick?.(entry.room, tickMilliseconds + this.clock() - started);
      }
    }
    return ran;
  }

  private schedule(): void {
    if (!this.running) return;
    const now = this.clock();
    let earliest = Number.POSITIVE_INFINITY;
    for (const entry of this.rooms.values()) {
      const nextAt = entry.startedAt + (entry.ticksDone + entry.ticksDropped) * this.periodMs;
      earliest = Math.min(earliest, nextAt);
    }
    if (earliest === Number.POSITIVE_INFINITY) return; // no rooms: add() restarts the timer
    const wait = Math.max(0, earliest - now);
    this.timer = setTimeout(() => {
      this.timer = undefined;
      this.runDue();
      this.schedule();
    }, wait);
  }
}

/** The rooms of a pass in which each owes one tick, starting at `rotation` (what roundRobin gives then). */
function rotated(due: Scheduled[], rotation: number): Scheduled[] {
  const start = rotation % due.length;
  return start === 0 ? due : [...due.slice(start), ...due.slice(0, start)];
}

function roundRobin(due: Scheduled[], rotation: number): Scheduled[] {
  const rounds = new Map<Scheduled, number>();
  const tagged = due.map((entry) => {
    const round = rounds.get(entry) ?? 0;
    rounds.set(entry, round + 1);
    return { entry, round };
  });
  const distinct = [...rounds.keys()];
  const position = new Map(
    distinct.map((entry, i) => [
      entry,
      (i - (rotation % distinct.length) + distinct.length) % distinct.length,
    ]),
  );
  tagged.sort((a, b) => a.round - b.round || position.get(a.entry)! - position.get(b.entry)!);
  return tagged.map((t) => t.entry);
}
