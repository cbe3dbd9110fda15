import type { Logger } from '../log';

/**
 * Aggregates the loop's dropped-tick reports into at most one `room.dropped_ticks` line a second
 * (an overloaded loop reports every pass, for every room: one line each would flood the log and
 * cost the loop more time still).
 */
export class DroppedTicksLog {
  private ticks = 0;
  private readonly rooms = new Set<number>();
  private lastLineAt = Number.NEGATIVE_INFINITY;
  private since = 0;

  constructor(
    private readonly log: Logger,
    private readonly clock: () => number = () => performance.now(),
    private readonly intervalMs = 1000,
  ) {}

  /** A room dropped `ticks`; logs the total so far when a line is due. */
  record(roomId: number, ticks: number): void {
    if (this.ticks === 0) this.since = this.clock();
    this.ticks += ticks;
    this.rooms.add(roomId);
    this.flush();
  }

  /** Writes the pending total when the last line is at least `intervalMs` old. */
  flush(): void {
    const now = this.clock();
    if (this.ticks === 0 || now - this.lastLineAt < this.intervalMs) return;
    this.log.warn('room.dropped_ticks', {
      ticks: this.ticks,
      rooms: this.rooms.size,
      roomIds: [...this.rooms].slice(0, 10),
      overMs: Math.round(now - this.since),
    });
    this.lastLineAt = now;
    this.ticks = 0;
    this.rooms.clear();
  }
}
