import type { CarInput, CarState, NetStatsFigures, Race, RaceEvent, RaceStatus } from '@nvmc/core';

/** The simulation's fixed rate: 60 ticks a second, as the book's framework and the core World. */
export const ticksPerSecond = 60;

/** Longest real time one `advance` may simulate, seconds: a tab back from the background must not replay minutes. */
export const maxCatchUpSeconds = 0.25;

/** A local race, a server's, or a recorded one played back (replay/replay-session.ts). */
export type SessionKind = 'local' | 'remote' | 'replay';

/** Called with each race event (start, checkpoints, laps, finishes…) as the session's world produces it. */
export type RaceEventListener = (event: RaceEvent) => void;

/**
 * What the app, the HUD and the test hook see of a game, local or on a server: the race, the clock in
 * integer ticks, every car (bots included) and the player's own. The app feeds the player's input with
 * `setInput` and real time with `advance`; the session turns that into fixed ticks.
 */
export interface Session {
  readonly kind: SessionKind;
  readonly race: Race;
  /** Seed of the world's random streams. */
  readonly seed: number;
  /** Laps to finish. */
  readonly laps: number;
  /** The tick the shown state belongs to (for a remote session: the own car's predicted tick). */
  readonly tick: number;
  /** Simulation time, seconds (tick / 60). */
  readonly time: number;
  /** Every car as the player should see it now, in id order; read, don't keep (they change every tick). */
  cars(): readonly CarState[];
  readonly playerCarId: number;
  readonly playerCar: CarState;
  /** Whether a car is driven by the world itself (a bot), not by a player. */
  isBot(carId: number): boolean;
  /** The colour its driver picked for a car (`#rrggbb`, the start screen's), or null: the paint of its id. */
  carColour(carId: number): string | null;
  /** Phase, standings and lap times. */
  raceStatus(): RaceStatus;
  /** The input the player's car drives with from the next tick on. */
  setInput(input: CarInput): void;
  /**
   * Moves time forward by dt seconds of real time in fixed ticks (at most `maxCatchUpSeconds`);
   * returns the ticks run. `frameTimeMs` is the animation frame's timestamp (performance.now's
   * clock): a remote session places the cars for that moment, the one the frame is shown at,
   * rather than whenever the callback happened to run.
   */
  advance(dtSeconds: number, frameTimeMs?: number): number;
  /** Whether the clock stands still (only a local session can pause). */
  readonly paused: boolean;
  setPaused(paused: boolean): void;
  /** Whether `seek` works (a local session only: a server's clock is not ours to move). */
  readonly canSeek: boolean;
  /**
   * Brings the session to the tick of time t (rounded): forward with the input set now, backward by
   * replaying from the start with no input (the reproducible state at that time).
   */
  seek(time: number): void;
  /** Netcode figures for the HUD; null for a local session. */
  stats(): NetStatsFigures | null;
  /** Subscribes to race events; returns the unsubscribe function. */
  onEvent(listener: RaceEventListener): () => void;
  /** Closes sockets and timers. */
  dispose(): void;
}

/** A small list of listeners, shared by both sessions. */
export class RaceEventHub {
  private readonly listeners = new Set<RaceEventListener>();

  add(listener: RaceEventListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  emit(events: readonly RaceEvent[]): void {
    for (const event of events) for (const listener of this.listeners) listener(event);
  }

  clear(): void {
    this.listeners.clear();
  }
}
