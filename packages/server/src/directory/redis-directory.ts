import type { RoomSummary } from '@nvmc/core';
import { createClient } from 'redis';
import { createLogger, type Logger } from '../log';
import { quickRoomPlaces } from '../rooms/lobby';
import { claimTokenScript, quickJoinScript } from './redis-scripts';
import type { ProcessState, QuickJoinPlace, RoomDirectory, TokenClaim, Transfer } from './room-directory';

/**
 * `nvmc start --redis redis://HOST:PORT --public-url ws://THIS-NODE:PORT/ws`: the room directory
 * of many nodes in one Redis. Each node registers its address and rooms with a TTL it keeps
 * refreshing (a node that dies drops out within the TTL), reads every node's rooms for its lobby,
 * picks quick-join places with a Lua script (atomic across nodes), and hands players to another
 * node through a short-lived `transfer:{token}` key. Keys: `redis-scripts.ts`.
 */

export interface RedisDirectoryOptions {
  /** `redis://HOST:PORT`. */
  url: string;
  /** The address other nodes redirect players to (`ws://this-node:8080/ws`). */
  publicUrl: string;
  /** How long a node's registration lives without a refresh (ms); it is refreshed every third of it. */
  ttlMs?: number;
  /** How long a dead node's players' tokens still say their room is gone (ms). */
  graceMs?: number;
  /** How often the other nodes' rooms are read (ms). */
  listEveryMs?: number;
  log?: Logger;
}

/** Room and player ids of node n: n × 10^6 + 1, + 2, … (unique across nodes). */
const idsPerNode = 1_000_000;
/** A held quick-join place (and a quick room told to open) lives this long unclaimed (ms). */
const reservationLifetimeMs = 10_000;
/** A transfer waits this long for the player's hello on the other node (ms). */
const transferLifetimeMs = 20_000;

type Client = ReturnType<typeof createClient>;

export class RedisDirectory implements RoomDirectory {
  private rooms: { node: number; room: RoomSummary }[] = [];
  private urls = new Map<number, string>();
  private state: () => ProcessState = () => ({ rooms: [], players: [] });
  private readonly timers: NodeJS.Timeout[] = [];
  private closed = false;
  private readonly ttlMs: number;
  private readonly graceMs: number;

  private constructor(
    private readonly client: Client,
    /** This node's number (from `INCR nvmc:node-ids`). */
    readonly node: number,
    private readonly options: RedisDirectoryOptions,
    private readonly log: Logger,
  ) {
    this.ttlMs = options.ttlMs ?? 10_000;
    this.graceMs = options.graceMs ?? 20_000;
  }

  static async connect(options: RedisDirectoryOptions): Promise<RedisDirectory> {
    const log = options.log ?? createLogger();
    let url: URL;
    try {
      url = new URL(options.url);
    } catch {
      throw new RangeError(`--redis: "${options.url}" is not an address (redis://HOST:PORT)`);
    }
    if (url.protocol !== 'redis:' && url.protocol !== 'rediss:') {
      throw new RangeError(`--redis: "${options.url}" is not a redis:// address`);
    }
    const client: Client = createClient({
      url: options.url,
      // A node whose Redis stops keeps its own rooms running and retries; the others drop it after the TTL.
      socket: { reconnectStrategy: (retries) => Math.min(100 * 2 ** retries, 2000), connectTimeout: 5000 },
    });
    let lastError = '';
    client.on('error', (error: Error) => {
      if (error.message === lastError) return;
      lastError = error.message;
      log.warn('directory.redis_error', { error: error.message });
    });
    try {
      await client.connect();
    } catch (error) {
      throw new Error(`--redis ${options.url}: cannot connect: ${(error as Error).message}`);
    }
    const node = await client.incr('nvmc:node-ids');
    const directory = new RedisDirectory(client, node, options, log);
    await directory.register();
    log.info('directory.registered', { node, url: options.publicUrl });
    return directory;
  }

  /** This node's series of room and player ids. */
  get ids(): { first: number; step: number } {
    return { first: (this.node % 4000) * idsPerNode + 1, step: 1 };
  }

  /** Starts publishing `state` and reading the other nodes' rooms. */
  start(state: () => ProcessState): void {
    this.state = state;
    this.publishNow();
    const refresh = setInterval(
      () => {
        this.register().catch(() => {});
        this.publishNow();
      },
      Math.max(100, Math.floor(this.ttlMs / 3)),
    );
    const list = setInterval(() => this.readRooms().catch(() => {}), this.options.listEveryMs ?? 250);
    refresh.unref();
    list.unref();
    this.timers.push(refresh, list);
    this.readRooms().catch(() => {});
  }

  remoteRooms(): RoomSummary[] {
    return this.rooms.filter(({ node }) => node !== this.node).map(({ room }) => room);
  }

  locate(roomId: number): string | undefined {
    const found = this.rooms.find(({ room }) => room.id === roomId);
    return found && found.node !== this.node ? this.urls.get(found.node) : undefined;
  }

  async quickJoin(candidateRoomId: number): Promise<QuickJoinPlace> {
    const reply = (await this.client.eval(quickJoinScript, {
      arguments: [
        String(Date.now()),
        String(this.node),
        String(candidateRoomId),
        String(quickRoomPlaces),
        String(reservationLifetimeMs),
      ],
    })) as [string, string, number, string];
    const [roomId, node, created, reservation] = reply;
    const owner = Number(node);
    const url = owner === this.node ? null : await this.urlOf(owner);
    return { roomId: Number(roomId), url, create: created === 1, reservation };
  }

  release(reservation: string): void {
    this.client.hDel('nvmc:held', reservation).catch(() => {});
  }

  async offerTransfer(tokenHex: string, transfer: Transfer): Promise<void> {
    await this.client.set(`nvmc:transfer:${tokenHex}`, JSON.stringify(transfer), { PX: transferLifetimeMs });
  }

  async claimToken(tokenHex: string): Promise<TokenClaim> {
    const reply = (await this.client.eval(claimTokenScript, {
      arguments: [tokenHex, String(this.node)],
    })) as string[];
    switch (reply[0]) {
      case 'transfer':
        return { kind: 'transfer', transfer: JSON.parse(reply[1]) as Transfer };
      case 'elsewhere': {
        const [, , roomId] = JSON.parse(reply[2]) as [number, string, number | null];
        return { kind: 'elsewhere', url: reply[1], roomId: roomId ?? 0 };
      }
      case 'roomGone': {
        const [playerId, name, roomId] = JSON.parse(reply[1]) as [number, string, number | null];
        return { kind: 'roomGone', playerId, name, roomId };
      }
      default:
        return { kind: 'unknown' };
    }
  }

  /**
   * Writes this node's rooms and players. Commands of one connection run in order, so a release
   * sent after this is applied after the rooms that count the player.
   */
  publishNow(): void {
    if (this.closed) return;
    const { rooms, players } = this.state();
    const playersKey = `nvmc:players:${this.node}`;
    const write = this.client
      .multi()
      .set(`nvmc:rooms:${this.node}`, JSON.stringify(rooms), { PX: this.ttlMs })
      .del(playersKey);
    if (players.length > 0) {
      write.hSet(
        playersKey,
        Object.fromEntries(
          players.map(([token, id, name, roomId]) => [token, JSON.stringify([id, name, roomId])]),
        ),
      );
      write.pExpire(playersKey, this.ttlMs + this.graceMs);
    }
    write.exec().catch((error: Error) => this.log.warn('directory.publish_failed', { error: error.message }));
  }

  /** Leaves the directory (a clean shutdown: this node's rooms go from every lobby at once). */
  close(): void {
    if (this.closed) return;
    this.closed = true;
    for (const timer of this.timers) clearInterval(timer);
    const node = String(this.node);
    this.client
      .multi()
      .del([`nvmc:node:${node}`, `nvmc:rooms:${node}`, `nvmc:players:${node}`])
      .sRem('nvmc:nodes', node)
      .exec()
      .catch(() => {})
      .finally(() => this.client.close());
  }

  private async register(): Promise<void> {
    await this.client
      .multi()
      .sAdd('nvmc:nodes', String(this.node))
      .set(`nvmc:node:${this.node}`, this.options.publicUrl, { PX: this.ttlMs })
      .exec();
  }

  private async urlOf(node: number): Promise<string> {
    const known = this.urls.get(node);
    if (known) return known;
    const url = await this.client.get(`nvmc:node:${node}`);
    if (!url) throw new Error(`node ${node} left the directory`);
    this.urls.set(node, url);
    return url;
  }

  /** Every live node's rooms (a node whose registration expired is left out, and removed). */
  private async readRooms(): Promise<void> {
    if (this.closed) return;
    const nodes = (await this.client.sMembers('nvmc:nodes')).map(Number);
    if (nodes.length === 0) {
      this.rooms = [];
      return;
    }
    const [urls, lists] = await Promise.all([
      this.client.mGet(nodes.map((node) => `nvmc:node:${node}`)),
      this.client.mGet(nodes.map((node) => `nvmc:rooms:${node}`)),
    ]);
    const rooms: { node: number; room: RoomSummary }[] = [];
    const live = new Map<number, string>();
    nodes.forEach((node, i) => {
      const url = urls[i];
      if (!url) {
        // Gone (its players' hash outlives it for the grace, then it is forgotten).
        if (node !== this.node)
          this.client.exists(`nvmc:players:${node}`).then(
            (left) => {
              if (left === 0) this.client.sRem('nvmc:nodes', String(node)).catch(() => {});
            },
            () => {},
          );
        return;
      }
      live.set(node, url);
      for (const room of JSON.parse(lists[i] ?? '[]') as RoomSummary[]) rooms.push({ node, room });
    });
    this.rooms = rooms;
    this.urls = live;
  }
}
