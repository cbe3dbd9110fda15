import type { ServerLimits } from './limits';
import { TokenBucket } from './token-bucket';

/**
 * What one IP address holds and may still do: WebSocket connections, book (v1) logins, and a token
 * bucket of room creations. One client opening many connections is still one address, so these
 * caps hold where per-connection and per-player limits do not.
 */
export class AddressLimits {
  private readonly sockets = new Map<string, number>();
  private readonly v1Logins = new Map<string, number>();
  private readonly roomCreations = new Map<string, TokenBucket>();

  constructor(
    private readonly limits: ServerLimits,
    private readonly clock: () => number = () => performance.now(),
  ) {}

  /** Takes a WebSocket place for `address`; false when it has `maxSocketsPerAddress` already. */
  openSocket(address: string): boolean {
    return take(this.sockets, address, this.limits.maxSocketsPerAddress);
  }

  closeSocket(address: string): void {
    give(this.sockets, address);
  }

  /** Takes a v1 login for `address`; false when it has `maxV1LoginsPerAddress` already. */
  loginV1(address: string): boolean {
    return take(this.v1Logins, address, this.limits.maxV1LoginsPerAddress);
  }

  logoutV1(address: string): void {
    give(this.v1Logins, address);
  }

  /** One room creation from `address`, within `roomCreationsPerMinute` (burst `roomCreationBurst`). */
  allowRoomCreation(address: string): boolean {
    let bucket = this.roomCreations.get(address);
    if (!bucket) {
      bucket = new TokenBucket(
        this.limits.roomCreationsPerMinute / 60,
        this.limits.roomCreationBurst,
        this.clock(),
      );
      this.roomCreations.set(address, bucket);
    }
    return bucket.take(this.clock());
  }

  /** Forgets room-creation buckets that are full again (so the map does not grow with every address seen). */
  sweep(): void {
    for (const [address, bucket] of this.roomCreations) {
      bucket.take(this.clock(), 0);
      if (bucket.available >= this.limits.roomCreationBurst) this.roomCreations.delete(address);
    }
  }

  /** WebSocket connections `address` holds now. */
  socketsOf(address: string): number {
    return this.sockets.get(address) ?? 0;
  }
}

function take(counts: Map<string, number>, address: string, max: number): boolean {
  const count = counts.get(address) ?? 0;
  if (count >= max) return false;
  counts.set(address, count + 1);
  return true;
}

function give(counts: Map<string, number>, address: string): void {
  const count = (counts.get(address) ?? 0) - 1;
  if (count > 0) counts.set(address, count);
  else counts.delete(address);
}
