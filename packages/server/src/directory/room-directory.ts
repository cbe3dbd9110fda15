import type { RoomSummary } from '@nvmc/core';

/**
 * What a server process knows of the rooms it does not hold: those of the other workers of its
 * machine (`nvmc start --workers`, through the primary process) or of the other nodes (`--redis`).
 * A room lives in exactly one process; the directory says where, reserves quick-join places so
 * that two processes never send more players to a room than it has places, and carries a player
 * (id, name, where they were going) over when their socket moves to another process.
 */

/** A player moving to another process: what the process there needs to take them over. */
export interface Transfer {
  playerId: number;
  name: string;
  /** The room to put them in on arrival. */
  roomId: number;
  spectate: boolean;
  /** The quick-join place held for them, released once they are in. */
  reservation?: string;
}

/** What the directory knows of a reconnection token this process has never seen. */
export type TokenClaim =
  /** A player sent here by another process: take them over and put them in the room. */
  | { kind: 'transfer'; transfer: Transfer }
  /** A player of a process that stopped: their room is gone; they get the lobby. */
  | { kind: 'roomGone'; playerId: number; name: string; roomId: number | null }
  /** A player another live process holds (a reconnection that reached the wrong one): send them there. */
  | { kind: 'elsewhere'; url: string; roomId: number }
  | { kind: 'unknown' };

/** Where quick-join puts a player: a room here (`url` null) or on another process. */
export interface QuickJoinPlace {
  roomId: number;
  url: string | null;
  /** True when no room had a place: open a quick room here with `roomId`. */
  create: boolean;
  /** The place held for the player; release it once they are in (or failed to get in). */
  reservation: string;
}

/** What a process publishes about itself: its rooms and who its players are (for reconnections). */
export interface ProcessState {
  rooms: RoomSummary[];
  /** [token hex, player id, name, room id or null] of each player this process holds. */
  players: [string, number, string, number | null][];
}

export interface RoomDirectory {
  /** The rooms of the other processes (as of the last refresh). */
  remoteRooms(): RoomSummary[];
  /** The address to redirect to for a room of another process, if the directory knows it. */
  locate(roomId: number): string | undefined;
  /** Picks the fullest room with a place across every process and holds one place in it. */
  quickJoin(candidateRoomId: number): Promise<QuickJoinPlace>;
  /** Gives a held quick-join place back (the player is in, and published, or did not get in). */
  release(reservation: string): void;
  /** Hands a player to another process; resolves once a hello with `tokenHex` there will find them. */
  offerTransfer(tokenHex: string, transfer: Transfer): Promise<void>;
  claimToken(tokenHex: string): Promise<TokenClaim>;
  /** Publishes this process's state now (after a join, before its reservation is released). */
  publishNow(): void;
  close(): void;
}
