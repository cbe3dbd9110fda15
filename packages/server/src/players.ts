import { randomBytes } from 'node:crypto';

/**
 * Who is playing: a player id, a name, the reconnection token given in `welcome`, and where their
 * car is. A dropped player keeps the entry (and the room keeps the car) for the reconnection grace;
 * a hello with the token within it takes the same player, room and car back.
 */
export interface Player {
  id: number;
  name: string;
  token: Uint8Array;
  tokenHex: string;
  roomId: number | null;
  /** The car in that room; null when spectating or in the lobby. */
  carId: number | null;
  /** The live connection, or null while the player may reconnect. */
  connection: object | null;
  dropTimer: ReturnType<typeof setTimeout> | null;
}

export class PlayerRegistry {
  private readonly byId = new Map<number, Player>();
  private readonly byToken = new Map<string, Player>();
  private nextId: number;
  private readonly idStep: number;

  /** Player ids `first`, `first + step`, … (each worker or node its own series, as for room ids). */
  constructor(ids: { first: number; step: number } = { first: 1, step: 1 }) {
    this.nextId = ids.first;
    this.idStep = ids.step;
  }

  get size(): number {
    return this.byId.size;
  }

  create(name: string, connection: object): Player {
    const id = this.nextId;
    this.nextId += this.idStep;
    return this.adopt(id, name, connection);
  }

  /**
   * Takes over a player another process had (moved here, or their worker stopped): the same id and
   * name, a fresh token.
   */
  adopt(id: number, name: string, connection: object): Player {
    const existing = this.byId.get(id);
    if (existing) this.forget(existing);
    const token = new Uint8Array(randomBytes(16));
    const tokenHex = Buffer.from(token).toString('hex');
    const player: Player = {
      id,
      name,
      token,
      tokenHex,
      roomId: null,
      carId: null,
      connection,
      dropTimer: null,
    };
    this.byId.set(player.id, player);
    this.byToken.set(tokenHex, player);
    return player;
  }

  /**
   * A new token for a player resuming with its old one (sent in the `welcome` of the resume), so a
   * token seen once — on a shared machine, in a log — stops working as soon as its owner comes back.
   */
  rotateToken(player: Player): void {
    this.byToken.delete(player.tokenHex);
    player.token = new Uint8Array(randomBytes(16));
    player.tokenHex = Buffer.from(player.token).toString('hex');
    this.byToken.set(player.tokenHex, player);
  }

  byTokenBytes(token: Uint8Array): Player | undefined {
    return this.byToken.get(Buffer.from(token).toString('hex'));
  }

  forget(player: Player): void {
    if (player.dropTimer) clearTimeout(player.dropTimer);
    this.byId.delete(player.id);
    this.byToken.delete(player.tokenHex);
  }

  /** Forgets everyone (shutdown): no reconnection grace outlives the server. */
  forgetAll(): void {
    for (const player of this.all()) this.forget(player);
  }

  all(): Player[] {
    return [...this.byId.values()];
  }
}
