import type { RoomSummary } from '@nvmc/core';
import type { ProcessState, QuickJoinPlace, TokenClaim, Transfer } from '../directory/room-directory';

/**
 * The primary process's record of its workers (`nvmc start --workers`): each worker's published
 * rooms and players, the quick-join places held but not yet taken, the players on their way from
 * one worker to another, and the players of a worker that crashed. One event loop owns it, so a
 * quick-join's pick and its reservation are one step: two workers can never be handed the same
 * last place.
 */

/** A held quick-join place lives this long if its player never arrives (ms). */
export const reservationLifetimeMs = 10_000;
/** A transfer (a player told to move) waits this long for the player's hello there (ms). */
export const transferLifetimeMs = 20_000;

interface Placeholder {
  slot: number;
  maxPlayers: number;
  expiresAt: number;
}

export class ClusterLedger {
  private readonly published = new Map<number, ProcessState>();
  /** Room id → its worker slot (from the publications and the placeholders). */
  private readonly roomSlots = new Map<number, number>();
  /** Quick rooms a worker was told to open, until its publication lists them. */
  private readonly placeholders = new Map<number, Placeholder>();
  /** Held places: reservation id → room id and expiry. */
  private readonly reservations = new Map<string, { roomId: number; expiresAt: number }>();
  private readonly transfers = new Map<string, { transfer: Transfer; slot: number; expiresAt: number }>();
  /** Players of crashed workers, by token, for the reconnection grace. */
  private readonly orphans = new Map<
    string,
    { playerId: number; name: string; roomId: number | null; expiresAt: number }
  >();
  private nextReservation = 1;
  /** The highest room and player id each slot has used (a restarted worker goes on above them). */
  readonly highestRoomId = new Map<number, number>();
  readonly highestPlayerId = new Map<number, number>();

  constructor(
    private readonly quickRoomPlaces: number,
    private readonly urlOf: (slot: number) => string,
  ) {}

  publish(slot: number, state: ProcessState): void {
    const previous = this.published.get(slot);
    if (previous) for (const room of previous.rooms) this.roomSlots.delete(room.id);
    this.published.set(slot, state);
    for (const room of state.rooms) {
      this.roomSlots.set(room.id, slot);
      this.placeholders.delete(room.id);
      this.raise(this.highestRoomId, slot, room.id);
    }
    for (const [, playerId] of state.players) this.raise(this.highestPlayerId, slot, playerId);
  }

  /** Every published room with its worker slot. */
  rooms(): { slot: number; room: RoomSummary }[] {
    const all: { slot: number; room: RoomSummary }[] = [];
    for (const [slot, state] of this.published) for (const room of state.rooms) all.push({ slot, room });
    return all;
  }

  slotOf(roomId: number): number | undefined {
    return this.roomSlots.get(roomId) ?? this.placeholders.get(roomId)?.slot;
  }

  /**
   * The fullest room with a free place (published players plus places held), a place held in it;
   * none: a new quick room on the asking worker, with the id it proposed.
   */
  quickJoin(askingSlot: number, candidateRoomId: number, now: number): QuickJoinPlace {
    this.expire(now);
    const held = new Map<number, number>();
    for (const { roomId } of this.reservations.values()) held.set(roomId, (held.get(roomId) ?? 0) + 1);
    let best: { roomId: number; slot: number; taken: number } | undefined;
    for (const { slot, room } of this.rooms()) {
      if (room.phase === 'finished') continue;
      const taken = room.players + (held.get(room.id) ?? 0);
      if (taken >= room.maxPlayers) continue;
      if (!best || taken > best.taken) best = { roomId: room.id, slot, taken };
    }
    for (const [roomId, placeholder] of this.placeholders) {
      const taken = held.get(roomId) ?? 0;
      if (taken >= placeholder.maxPlayers) continue;
      if (!best || taken > best.taken) best = { roomId, slot: placeholder.slot, taken };
    }
    const reservation = `r${this.nextReservation++}`;
    if (!best) {
      this.placeholders.set(candidateRoomId, {
        slot: askingSlot,
        maxPlayers: this.quickRoomPlaces,
        expiresAt: now + reservationLifetimeMs,
      });
      this.raise(this.highestRoomId, askingSlot, candidateRoomId);
      this.reservations.set(reservation, { roomId: candidateRoomId, expiresAt: now + reservationLifetimeMs });
      return { roomId: candidateRoomId, url: null, create: true, reservation };
    }
    this.reservations.set(reservation, { roomId: best.roomId, expiresAt: now + reservationLifetimeMs });
    return {
      roomId: best.roomId,
      url: best.slot === askingSlot ? null : this.urlOf(best.slot),
      create: false,
      reservation,
    };
  }

  release(reservation: string): void {
    this.reservations.delete(reservation);
  }

  offerTransfer(tokenHex: string, transfer: Transfer, now: number): void {
    const slot = this.slotOf(transfer.roomId);
    this.transfers.set(tokenHex, { transfer, slot: slot ?? 0, expiresAt: now + transferLifetimeMs });
  }

  claimToken(askingSlot: number, tokenHex: string, now: number): TokenClaim {
    this.expire(now);
    const moving = this.transfers.get(tokenHex);
    if (moving) {
      this.transfers.delete(tokenHex);
      return { kind: 'transfer', transfer: moving.transfer };
    }
    const orphan = this.orphans.get(tokenHex);
    if (orphan) {
      this.orphans.delete(tokenHex);
      return { kind: 'roomGone', playerId: orphan.playerId, name: orphan.name, roomId: orphan.roomId };
    }
    for (const [slot, state] of this.published) {
      if (slot === askingSlot) continue;
      const held = state.players.find(([token]) => token === tokenHex);
      if (held) return { kind: 'elsewhere', url: this.urlOf(slot), roomId: held[3] ?? 0 };
    }
    return { kind: 'unknown' };
  }

  /** A worker stopped: its rooms leave the lobby, its players' tokens say their room is gone. */
  workerLost(slot: number, now: number, graceMs: number): void {
    const state = this.published.get(slot);
    this.published.delete(slot);
    if (state) {
      for (const room of state.rooms) this.roomSlots.delete(room.id);
      for (const [token, playerId, name, roomId] of state.players) {
        this.orphans.set(token, { playerId, name, roomId, expiresAt: now + graceMs });
      }
    }
    for (const [roomId, placeholder] of this.placeholders) {
      if (placeholder.slot === slot) this.placeholders.delete(roomId);
    }
    for (const [id, held] of this.reservations) {
      if (!this.slotOf(held.roomId)) this.reservations.delete(id);
    }
    for (const [token, moving] of this.transfers) if (moving.slot === slot) this.transfers.delete(token);
  }

  private expire(now: number): void {
    for (const [id, held] of this.reservations) if (held.expiresAt <= now) this.reservations.delete(id);
    for (const [id, placeholder] of this.placeholders) {
      if (placeholder.expiresAt <= now) this.placeholders.delete(id);
    }
    for (const [token, moving] of this.transfers) if (moving.expiresAt <= now) this.transfers.delete(token);
    for (const [token, orphan] of this.orphans) if (orphan.expiresAt <= now) this.orphans.delete(token);
  }

  private raise(highest: Map<number, number>, slot: number, id: number): void {
    if (id > (highest.get(slot) ?? 0)) highest.set(slot, id);
  }
}
